// rgeso-tune: command line -> options -> library -> exit code (README.md, "Use").
#include <CLI/CLI.hpp>
#include <set>
#include <string>
#include <vector>

#include "app.h"
#include "commands.h"

namespace rgeso::app {

void add_common_options(CLI::App* sub, CommonOptions& o) {
  sub->add_option("config", o.config_path, "config file (JSON)")->required();
  sub->add_option("-o,--output", o.output_dir, "output directory (default out/<config stem>/)");
  sub->add_flag("--json", o.json, "print the report JSON, and nothing else, on stdout");
  sub->add_flag("--quiet", o.quiet, "no human-readable output");
}

}  // namespace rgeso::app

int main(int argc, char** argv) {
  using namespace rgeso::app;
  // `rgeso-tune CONFIG.json` is `rgeso-tune tune CONFIG.json`.
  static const std::set<std::string> commands = {"tune", "margins", "robust-check", "compare", "anf", "validate", "schema"};
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0].rfind("-", 0) != 0 && !commands.count(args[0])) args.insert(args.begin(), "tune");

  CLI::App app{"rgeso-tune: design and tuning of RGESO-based rejection of narrow-band disturbances", "rgeso-tune"};
  app.set_version_flag("--version", std::string("rgeso-tune ") + RGESO_VERSION);
  app.require_subcommand(1);
  CommonOptions common;
  int rc = kOk;
  register_tune_compare(app, common, rc);
  register_margins_validate(app, common, rc);
  register_robust_check(app, common, rc);
  register_anf(app, common, rc);
  register_schema(app, rc);

  std::vector<std::string> rev(args.rbegin(), args.rend());
  try {
    app.parse(rev);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }
  return rc;
}
