// `rgeso-tune merge OUT DIR...`: joins the output directories of the shards of one
// table (docs/batch.md). Every DIR must hold a shard.json of the same config (hash) and
// together they must hold every point exactly once; OUT gets the table files of an
// unsharded run (table.csv byte-identical) and report.json. Exit as `table`.
#include <filesystem>
#include <fstream>
#include <memory>

#include "app.h"
#include "commands.h"
#include "io/report.h"
#include "io/table_config.h"
#include "io/table_report.h"
#include "table_points.h"

namespace rgeso::app {

namespace fs = std::filesystem;

namespace {

struct MergeArgs {
  std::string out;
  std::vector<std::string> dirs;
  bool json = false, quiet = false;
};

io::json read_manifest(const std::string& dir) {
  const fs::path p = fs::path(dir) / "shard.json";
  std::ifstream f(p);
  if (!f) throw BadTableDirectory("'" + dir + "' holds no shard.json (not the output of rgeso-tune table)");
  try {
    io::json j = io::json::parse(f);
    if (!j.contains("config_hash") || !j.contains("config_json") || !j.contains("config"))
      throw BadTableDirectory("'" + p.string() + "' is not a shard manifest");
    return j;
  } catch (const io::json::exception&) {
    throw BadTableDirectory("'" + p.string() + "' is truncated or not JSON");
  }
}

int run_merge(const MergeArgs& a) {
  const io::json first = read_manifest(a.dirs.at(0));
  const std::string hash = first["config_hash"];
  for (std::size_t d = 1; d < a.dirs.size(); ++d) {
    const io::json m = read_manifest(a.dirs[d]);
    if (m["config_hash"] != hash)
      throw BadTableDirectory("'" + a.dirs[d] + "' is a shard of another config (hash " + m["config_hash"].get<std::string>() +
                              ", config " + m["config"].dump() + ") than '" + a.dirs[0] + "' (hash " + hash +
                              ", config " + first["config"].dump() + "): shards of different configs");
  }
  const io::TablePlan plan = io::plan_table(first["config_json"]);
  if (plan.hash != hash) throw BadTableDirectory("'" + a.dirs[0] + "/shard.json': its config does not have its hash " + hash);
  (void)io::check_points(plan);
  const std::vector<io::json> points = collect_table_points(plan, a.dirs);
  CommonOptions o;
  o.config_path = first["config"];
  o.output_dir = a.out;
  o.json = a.json;
  o.quiet = a.quiet;
  const io::TableOutputs t = io::table_outputs(plan, o.config_path, points);
  Outputs out;
  out.report = report_header(o, "merge");
  out.report["table"] = t.summary;
  out.report["table"]["shards"] = a.dirs;
  out.files = t.files;
  out.files["shard.json"] = io::shard_manifest(plan, o.config_path, 1, 1).dump(2) + "\n";
  say(o, io::table_summary(t));
  emit(o, out);
  return !t.errors.empty() ? kInternal : (t.ok() ? kOk : kRequirement);
}

}  // namespace

Command merge_command() {
  Command c;
  c.name = "merge";
  c.help = "join the output directories of table shards into OUT (docs/batch.md)";
  c.takes_config = false;
  c.setup = [](CLI::App& sub, const CommonOptions&) -> Body {
    auto a = std::make_shared<MergeArgs>();
    sub.add_option("out", a->out, "output directory of the merged table")->required();
    sub.add_option("dirs", a->dirs, "output directories of the shards (rgeso-tune table --shard K/N -o DIR)")->required();
    sub.add_flag("--json", a->json, "print the report JSON, and nothing else, on stdout");
    sub.add_flag("--quiet", a->quiet, "no human-readable output");
    return [a] { return guarded_directories([a] { return run_merge(*a); }); };
  };
  return c;
}

}  // namespace rgeso::app
