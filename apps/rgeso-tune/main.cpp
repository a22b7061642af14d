// rgeso-tune: command line -> options -> library -> exit code (docs/architecture.md;
// the commands and exit codes in docs/report.md).
#include <CLI/CLI.hpp>
#include <set>
#include <string>
#include <vector>

#include "app.h"
#include "commands.h"
#include "output_dir.h"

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

const std::vector<Command>& registered_commands() {
  static const std::vector<Command> commands = [] {
#define RGESO_LIST_COMMAND(name) name##_command(),
    std::vector<Command> c{RGESO_COMMANDS(RGESO_LIST_COMMAND)};
#undef RGESO_LIST_COMMAND
    for (Command& x : c)
      if (!x.requirements) x.requirements = builtin_requirements(x.name);
    return c;
  }();
  return commands;
}

namespace {

// Adds every registered command to `app`; the command that runs stores its exit code in rc.
void add_commands(CLI::App& app, CommonOptions& common, int& rc) {
  for (const Command& c : registered_commands()) {
    CLI::App* sub = app.add_subcommand(c.name, c.help);
    if (c.takes_config) add_common_options(sub, common);
    Body body = c.setup(*sub, common);
    const bool writes = c.takes_config && c.writes_outputs;
    sub->callback([&rc, &common, body, writes, name = c.name, req = c.requirements] {
      rc = guarded([&] {
        set_config_requirements(req);
        if (writes) check_output_dir(common);
        return body();
      });
      if (writes && (rc == kBadInput || rc == kInternal)) mark_failed(common, name, rc, last_error());
    });
  }
}

// The arguments in CLI11's order (reversed). `rgeso-tune CONFIG.json`: a first argument
// that is neither an option nor a registered subcommand is the config of the one command
// its form allows (dob for a dob config, else tune; default_command).
std::vector<std::string> arguments(CLI::App& app, int argc, char** argv) {
  std::set<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names.insert(sub->get_name());
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0].rfind('-', 0) != 0 && !names.count(args[0]))
    args.insert(args.begin(), default_command(args[0]));
  return {args.rbegin(), args.rend()};
}

// The whole command line: parse, run the subcommand (its errors go through guarded()).
int run(int argc, char** argv) {
  install_signal_handling();  // before any thread starts: SIGINT/SIGTERM exit 130/143
  CLI::App app{"rgeso-tune: design and tuning of RGESO-based rejection of narrow-band disturbances", "rgeso-tune"};
  app.set_version_flag("--version", std::string("rgeso-tune ") + RGESO_VERSION);
  app.require_subcommand(1);
  CommonOptions common;
  int rc = kOk;
  add_commands(app, common, rc);
  std::vector<std::string> rev = arguments(app, argc, argv);
  try {
    app.parse(rev);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line with the prefix, as every other error (CLI11's exit() prints two).
    return fail(kBadInput, std::string("command line: ") + e.what() + " (see rgeso-tune --help)");
  }
  return rc;
}

}  // namespace

}  // namespace rgeso::app

int main(int argc, char** argv) {
  using namespace rgeso::app;
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // outside any subcommand (setting up the command line)
    return fail(kInternal, std::string("internal error: ") + e.what());
  } catch (...) {
    return fail(kInternal, "internal error");
  }
}
