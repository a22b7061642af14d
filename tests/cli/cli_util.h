// Runs the rgeso-tune binary for end-to-end tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace rgeso::test {

struct CliResult {
  int code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string source_path(const std::string& rel) { return std::string(RGESO_SOURCE_DIR) + "/" + rel; }

// Per-process scratch space, removed when the test program ends.
inline std::filesystem::path scratch_root() {
  return std::filesystem::temp_directory_path() / ("rgeso_cli_" + std::to_string(::getpid()));
}
struct ScratchCleanup {
  ~ScratchCleanup() {
    std::error_code ec;
    std::filesystem::remove_all(scratch_root(), ec);
  }
};
inline ScratchCleanup scratch_cleanup;

// scratch_root()/name, created if missing.
inline std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path d = scratch_root() / name;
  std::filesystem::create_directories(d);
  return d;
}

// A fresh, empty scratch directory.
inline std::string temp_dir(const std::string& name) {
  const std::filesystem::path d = scratch_root() / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

inline std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Runs `rgeso-tune ARGS` with stdout and stderr captured in files under `dir`.
inline CliResult run_cli(const std::string& args, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::string out = dir + "/stdout.txt", err = dir + "/stderr.txt";
  const std::string cmd = std::string("'") + RGESO_CLI + "' " + args + " > '" + out + "' 2> '" + err + "' < /dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

inline CliResult run_cli(const std::string& args) { return run_cli(args, temp_dir("run")); }

inline nlohmann::json read_json(const std::string& path) {
  std::ifstream f(path);
  return nlohmann::json::parse(f);
}

inline std::string write_temp_config(const std::string& name, const std::string& text) {
  const std::string p = temp_dir("cfg_" + name) + "/" + name + ".json";
  std::ofstream(p) << text;
  return p;
}

// The exit code `code` with one line on stderr, prefixed `rgeso-tune: `, containing `needle`.
inline void expect_one_line(const CliResult& r, int code, const std::string& needle) {
  EXPECT_EQ(r.code, code) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("rgeso-tune: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}
inline void expect_one_line_exit_2(const CliResult& r, const std::string& needle) { expect_one_line(r, 2, needle); }

}  // namespace rgeso::test
