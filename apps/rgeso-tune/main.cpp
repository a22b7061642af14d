// rgeso-tune: command line -> options -> library -> exit code (docs/architecture.md;
// the commands and exit codes in docs/report.md).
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

Command simple_command(std::string name, std::string help, int (*run)(const CommonOptions&)) {
  return {std::move(name), std::move(help),
          [run](CLI::App&, const CommonOptions& common) -> Body { return [run, &common] { return run(common); }; }};
}

namespace {

std::vector<Command> all_commands() {
#define RGESO_LIST_COMMAND(name) name##_command(),
  return {RGESO_COMMANDS(RGESO_LIST_COMMAND)};
#undef RGESO_LIST_COMMAND
}

}  // namespace

}  // namespace rgeso::app

int main(int argc, char** argv) {
  using namespace rgeso::app;
  CLI::App app{"rgeso-tune: design and tuning of RGESO-based rejection of narrow-band disturbances", "rgeso-tune"};
  app.set_version_flag("--version", std::string("rgeso-tune ") + RGESO_VERSION);
  app.require_subcommand(1);
  CommonOptions common;
  int rc = kOk;
  for (const Command& c : all_commands()) {
    CLI::App* sub = app.add_subcommand(c.name, c.help);
    if (c.takes_config) add_common_options(sub, common);
    Body body = c.setup(*sub, common);
    sub->callback([&rc, body] { rc = guarded(body); });
  }

  // `rgeso-tune CONFIG.json` is `rgeso-tune tune CONFIG.json`: a first argument that is
  // neither an option nor a registered subcommand is the config.
  std::set<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names.insert(sub->get_name());
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0].rfind("-", 0) != 0 && !names.count(args[0])) args.insert(args.begin(), "tune");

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
