// The corpus replay (ctest fuzz.replay, every build): each file of the directories (or
// the files) given goes through run_input, the fuzz target's function, without libFuzzer.
//   fuzz_replay [--max-seconds S] [--every-stage] PATH...
// Prints one line per file (the outcome of each stage) and fails (exit 1) when an input
// throws anything but the library's bad-input and numerical exceptions, when one takes
// longer than S seconds (the fuzzer's -timeout), or, with --every-stage, when some
// stage has no answer on the whole corpus (the seeds no longer reach it).
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_input.h"

namespace {

namespace fs = std::filesystem;
using rgeso::fuzz::Outcome;
using rgeso::fuzz::Stage;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<fs::path> inputs(const std::vector<std::string>& paths) {
  std::vector<fs::path> files;
  for (const std::string& p : paths) {
    if (!fs::is_directory(p)) {
      files.emplace_back(p);
      continue;
    }
    std::vector<fs::path> here;
    for (const auto& e : fs::directory_iterator(p))
      if (e.is_regular_file()) here.push_back(e.path());
    std::sort(here.begin(), here.end());
    files.insert(files.end(), here.begin(), here.end());
  }
  return files;
}

// One file: its line, and whether it passed; answers[s] counts the stages answered.
bool replay(const fs::path& p, double max_seconds, std::vector<int>& answers) {
  const auto t0 = std::chrono::steady_clock::now();
  std::cout << p.filename().string() << ":";
  try {
    const rgeso::fuzz::Outcomes o = rgeso::fuzz::run_input(slurp(p));
    for (int s = 0; s < rgeso::fuzz::kStages; ++s) {
      if (o[s] == Outcome::not_run) continue;
      std::cout << " " << to_string(static_cast<Stage>(s)) << "=" << to_string(o[s]);
      if (o[s] == Outcome::answer) ++answers[s];
    }
  } catch (const std::exception& e) {
    std::cout << " FAILED: unexpected exception: " << e.what() << "\n";
    return false;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << " (" << seconds << " s)\n";
  if (max_seconds > 0 && seconds > max_seconds) {
    std::cout << "FAILED: " << p << " took " << seconds << " s, more than " << max_seconds << " s\n";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  double max_seconds = 0.0;
  bool every_stage = false;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--max-seconds" && i + 1 < argc) max_seconds = std::stod(argv[++i]);
    else if (a == "--every-stage") every_stage = true;
    else paths.push_back(a);
  }
  const std::vector<fs::path> files = inputs(paths);
  if (files.empty()) {
    std::cerr << "usage: fuzz_replay [--max-seconds S] [--every-stage] PATH... (no input files found)\n";
    return 2;
  }
  std::vector<int> answers(rgeso::fuzz::kStages, 0);
  int failed = 0;
  for (const fs::path& p : files)
    if (!replay(p, max_seconds, answers)) ++failed;
  for (int s = 0; s < rgeso::fuzz::kStages; ++s) {
    std::cout << to_string(static_cast<Stage>(s)) << ": " << answers[s] << " answers\n";
    if (every_stage && answers[s] == 0) {
      std::cout << "FAILED: no input of the corpus reaches an answer of stage " << to_string(static_cast<Stage>(s))
                << "\n";
      ++failed;
    }
  }
  std::cout << files.size() << " inputs, " << failed << " failures\n";
  return failed ? 1 : 0;
}
