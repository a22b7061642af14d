// `rgeso-tune table CONFIG [--shard K/N] [--jobs J] [--resume]`: a gain table over the
// operating grid of the config's `table` section (docs/batch.md). Every point config is
// checked before any work (exit 2 naming the point); each point runs the whole `tune`
// (or `margins`) and its report is written to DIR/points/<index>.json as soon as it is
// done. An unsharded run then writes the table files from the point reports (the same
// code as `merge`); a shard writes its points and DIR/shard.json for `merge`.
//
// --jobs J runs the points on J worker processes forked from this one: Ipopt's linear
// solver MUMPS keeps global state and must not run on two threads of one process at
// once, so threads would have to take turns in the solver. A point's result depends
// only on the config and its index, so J changes nothing but the time.
// Exit: 0 every point (and every cell) meets its requirements, 1 some do not (listed),
// 2 bad input, 3 a point's evaluation failed (its report says why).
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "app.h"
#include "commands.h"
#include "output_dir.h"
#include "io/commands.h"
#include "io/report.h"
#include "io/result_fields.h"
#include "io/table_config.h"
#include "io/table_report.h"
#include "table/grid.h"
#include "table/point.h"
#include "table_points.h"

namespace rgeso::app {

namespace fs = std::filesystem;

namespace {

struct TableFlags {
  std::string shard;  // "K/N"
  int jobs = 1;
  bool resume = false;
};

std::string point_path(const fs::path& dir, std::size_t i) { return (dir / kPointsDirectory / (std::to_string(i) + ".json")).string(); }

// The point report in `path` when it is a complete report of point i of this plan.
bool trusted_point(const std::string& path, const io::TablePlan& plan, std::size_t i) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  try {
    return io::is_point_of(io::json::parse(f), plan, i);
  } catch (const io::json::exception&) {
    return false;  // truncated or not JSON
  }
}

// The progress line on stderr: points done, failures, elapsed, ETA.
class Progress {
 public:
  Progress(bool on, std::size_t total, std::size_t resumed) : on_(on), total_(total), resumed_(resumed) { show(); }
  void point(bool ok) {
    ++done_;
    failures_ += ok ? 0 : 1;
    show();
  }
  void finish() {
    if (on_) std::fprintf(stderr, "\n");
  }

 private:
  void show() const {
    if (!on_) return;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "\rtable: %zu/%zu points done", done_, total_);
    if (resumed_) std::fprintf(stderr, " (%zu resumed)", resumed_);
    std::fprintf(stderr, ", %zu failing, %.1f s elapsed", failures_, t);
    if (done_ > 0 && done_ < total_) std::fprintf(stderr, ", ETA %.0f s", t / static_cast<double>(done_) * static_cast<double>(total_ - done_));
    std::fprintf(stderr, "   ");
    std::fflush(stderr);
  }
  bool on_;
  std::size_t total_, resumed_, done_ = 0, failures_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// Evaluates point i and writes its report; true when its status is ok.
bool compute_point(const io::TablePlan& plan, const std::vector<io::PointConfig>& configs, const std::string& config_path,
                   const fs::path& dir, std::size_t i, bool single_threaded_robust) {
  const io::json rep = io::table_point_output(plan, configs, i, config_path, single_threaded_robust);
  write_atomic(point_path(dir, i), rep.dump(2) + "\n");
  return rep["point"]["status"] == "ok";
}

// One forked worker: computes todo[w], todo[w + J], ... and reports "<index> <ok>\n" on
// `out` after each point; never returns.
[[noreturn]] void worker_main(const std::vector<std::size_t>& todo, std::size_t w, std::size_t J,
                              const std::function<bool(std::size_t)>& compute, int out) {
  int code = 0;
  try {
    for (std::size_t k = w; k < todo.size(); k += J) {
      const std::string line = std::to_string(todo[k]) + " " + (compute(todo[k]) ? "1" : "0") + "\n";
      if (::write(out, line.data(), line.size()) < 0) code = 3;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rgeso-tune: table worker %zu: %s\n", w, e.what());
    code = 3;
  }
  ::close(out);
  ::_exit(code);
}

// Reads the workers' lines until every pipe is closed, counting each point in `progress`.
void collect_lines(std::vector<pollfd>& fds, Progress& progress) {
  std::vector<std::string> pending(fds.size());
  std::size_t open = fds.size();
  while (open > 0) {
    if (::poll(fds.data(), fds.size(), -1) < 0) continue;
    for (std::size_t w = 0; w < fds.size(); ++w) {
      if (fds[w].fd < 0 || !(fds[w].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[256];
      const ssize_t n = ::read(fds[w].fd, buf, sizeof buf);
      if (n <= 0) {
        ::close(fds[w].fd);
        fds[w].fd = -1;
        --open;
        continue;
      }
      pending[w].append(buf, static_cast<std::size_t>(n));
      for (std::size_t nl; (nl = pending[w].find('\n')) != std::string::npos; pending[w].erase(0, nl + 1))
        progress.point(pending[w][nl - 1] == '1');
    }
  }
}

// Waits for every worker; throws when one ended abnormally.
void reap_workers(const std::vector<pid_t>& pids) {
  std::string died;
  for (std::size_t w = 0; w < pids.size(); ++w) {
    int status = 0;
    ::waitpid(pids[w], &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      died += " worker " + std::to_string(w) +
              (WIFSIGNALED(status) ? " (signal " + std::to_string(WTERMSIG(status)) + ")"
                                   : " (exit " + std::to_string(WEXITSTATUS(status)) + ")");
  }
  if (!died.empty())
    throw std::runtime_error("table:" + died + " ended abnormally; the points it finished are kept (rerun with --resume)");
}

// Runs compute(i) for every index on `jobs` forked workers (worker w takes positions
// w, w + J, ...); each reports "<index> <ok>\n" on its pipe after writing a point.
void run_workers(const std::vector<std::size_t>& todo, int jobs, const std::function<bool(std::size_t)>& compute,
                 Progress& progress) {
  const std::size_t J = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, jobs)), todo.size());
  if (J <= 1) {
    for (std::size_t i : todo) progress.point(compute(i));
    return;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  std::vector<pid_t> pids;
  std::vector<pollfd> fds;
  for (std::size_t w = 0; w < J; ++w) {
    int p[2];
    if (::pipe(p) != 0) throw std::runtime_error("table: cannot create a pipe for worker " + std::to_string(w));
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("table: cannot fork worker " + std::to_string(w));
    if (pid == 0) {
      ::close(p[0]);
      for (const pollfd& f : fds) ::close(f.fd);
      worker_main(todo, w, J, compute, p[1]);
    }
    ::close(p[1]);
    pids.push_back(pid);
    fds.push_back({p[0], POLLIN, 0});
  }
  collect_lines(fds, progress);
  reap_workers(pids);
}

// What a run of `table` works on: the plan, its point configs, this shard (k of n), and
// the shard's indices with those still to compute.
struct TableRun {
  io::TablePlan plan;
  std::vector<io::PointConfig> configs;
  int k = 1, n = 1;
  fs::path dir;
  std::vector<std::size_t> mine, todo;
  std::size_t resumed() const { return mine.size() - todo.size(); }
};

TableRun plan_run(const CommonOptions& o, const TableFlags& f) {
  const io::Config base = load_config(o.config_path);  // the base config itself must be valid
  TableRun r{base.table_plan(), {}, 1, 1, {}, {}, {}};
  if (!f.shard.empty()) table::parse_shard(f.shard, r.k, r.n);
  if (f.jobs < 1 || f.jobs > 1024)
    throw InvalidArgument("table.jobs", "must be an integer in [1, 1024], got " + std::to_string(f.jobs));
  r.configs = io::check_points(r.plan);
  r.dir = o.output_dir.empty() ? fs::path(default_output_dir(o.config_path)) : fs::path(o.output_dir);
  fs::create_directories(r.dir / kPointsDirectory);
  r.mine = table::shard_indices(r.plan.grid.size(), r.k, r.n);
  for (std::size_t i : r.mine)
    if (!(f.resume && trusted_point(point_path(r.dir, i), r.plan, i))) r.todo.push_back(i);
  return r;
}

// A shard's outputs: its own points' verdicts; the table files come from `merge`.
int emit_shard(const CommonOptions& o, const TableRun& r, Outputs& out) {
  io::ShardReportResult s{r.k, r.n, r.plan.hash, r.mine.size(), r.todo.size(), r.resumed(), {}, {}};
  for (std::size_t i : r.mine) {
    io::PointKeyResult p;
    io::read_result(io::json::parse(std::ifstream(point_path(r.dir, i))).at("point"), "/point", p);
    if (p.status == "error" || p.status == "failed") s.errors.push_back(i);
    else if (p.status != "ok") s.not_ok.push_back(i);
  }
  out.report["shard"] = io::write_result(s);
  const std::vector<std::size_t>& errors = s.errors;
  const std::vector<std::size_t>& not_ok = s.not_ok;
  say(o, "table shard " + std::to_string(r.k) + "/" + std::to_string(r.n) + ": " + std::to_string(r.mine.size()) +
             " points (" + std::to_string(r.resumed()) + " resumed), " + std::to_string(errors.size()) + " failed, " +
             std::to_string(not_ok.size()) + " missing requirements; join the shards with rgeso-tune merge\n");
  emit(o, out);
  return !errors.empty() ? kInternal : (not_ok.empty() ? kOk : kRequirement);
}

int run_table(const CommonOptions& o, const TableFlags& f) {
  const TableRun r = plan_run(o, f);
  Progress progress(!o.quiet && ::isatty(STDERR_FILENO), r.todo.size(), r.resumed());
  run_workers(
      r.todo, f.jobs,
      [&](std::size_t i) { return compute_point(r.plan, r.configs, o.config_path, r.dir, i, f.jobs > 1); }, progress);
  progress.finish();

  Outputs out;
  out.report = report_header(o, "table");
  // The point reports go into the new output set with the table files, so the swap
  // keeps them (and --resume finds them in the next run).
  for (std::size_t i : r.mine) {
    std::ifstream in(point_path(r.dir, i), std::ios::binary);
    std::ostringstream point_text;
    point_text << in.rdbuf();
    out.files[std::string(kPointsDirectory) + "/" + std::to_string(i) + ".json"] = point_text.str();
  }
  out.files["shard.json"] = io::shard_manifest(r.plan, o.config_path, r.k, r.n).dump(2) + "\n";
  if (r.n > 1) return emit_shard(o, r, out);
  const io::TableOutputs t = io::table_outputs(r.plan, o.config_path, collect_table_points(r.plan, {r.dir.string()}));
  out.report["table"] = t.summary;
  out.report["table"]["computed"] = r.todo.size();
  out.report["table"]["resumed"] = r.resumed();
  for (const auto& [name, body] : t.files) out.files[name] = body;
  say(o, io::table_summary(t));
  emit(o, out);
  return !t.errors.empty() ? kInternal : (t.ok() ? kOk : kRequirement);
}

}  // namespace

int guarded_directories(const std::function<int()>& body) {
  try {
    return body();
  } catch (const BadTableDirectory& e) {
    std::fprintf(stderr, "rgeso-tune: %s\n", e.what());
    return kBadInput;
  }
}

std::vector<io::json> collect_table_points(const io::TablePlan& plan, const std::vector<std::string>& dirs) {
  std::vector<io::json> points(plan.grid.size());
  std::vector<std::string> owner(plan.grid.size());
  for (const std::string& d : dirs) {
    const fs::path pd = fs::path(d) / kPointsDirectory;
    if (!fs::is_directory(pd)) throw BadTableDirectory("'" + d + "' holds no points/ directory (not a table output)");
    for (const auto& e : fs::directory_iterator(pd)) {
      const std::string name = e.path().filename().string();
      if (name.empty() || name[0] == '.' || e.path().extension() != ".json") continue;  // temporaries of a running write
      const std::string stem = e.path().stem().string();
      if (stem.find_first_not_of("0123456789") != std::string::npos || stem.size() > 12)
        throw BadTableDirectory("'" + e.path().string() + "' is not a point file (<index>.json)");
      const std::size_t i = std::stoull(stem);
      if (i >= plan.grid.size())
        throw BadTableDirectory("'" + e.path().string() + "' is foreign: index " + stem + " is outside the table's " +
                                std::to_string(plan.grid.size()) + " points");
      io::json j;
      try {
        j = io::json::parse(std::ifstream(e.path()));
      } catch (const io::json::exception&) {
        throw BadTableDirectory("'" + e.path().string() + "' is truncated or not JSON (rerun its shard with --resume)");
      }
      if (!io::is_point_of(j, plan, i))
        throw BadTableDirectory("'" + e.path().string() + "' is foreign: not point " + stem + " of config hash " + plan.hash);
      if (!owner[i].empty())
        throw BadTableDirectory("point " + stem + " is duplicated: in '" + owner[i] + "' and in '" + d + "'");
      owner[i] = d;
      points[i] = std::move(j);
    }
  }
  std::string missing;
  std::size_t count = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (owner[i].empty()) {
      if (++count <= 20) missing += " " + std::to_string(i);
    }
  if (count)
    throw BadTableDirectory(std::to_string(count) + " point(s) missing from every directory:" + missing + (count > 20 ? " ..." : ""));
  return points;
}

Command table_command() {
  Command c;
  c.name = "table";
  c.help = "gain table over the operating grid of the config's table section (docs/batch.md)";
  c.setup = [](CLI::App& sub, const CommonOptions& common) -> Body {
    auto f = std::make_shared<TableFlags>();
    sub.add_option("--shard", f->shard, "K/N: compute only the indices i with i mod N = K - 1");
    sub.add_option("--jobs", f->jobs, "worker processes (default 1)");
    sub.add_flag("--resume", f->resume, "skip points whose point file is complete and of this config");
    return [f, &common] {
      return guarded([&] { return guarded_directories([&] { return run_table(common, *f); }); }, {{"table.shard", "--shard"}, {"table.jobs", "--jobs"}});
    };
  };
  return c;
}

}  // namespace rgeso::app
