// Output directories written as a whole (docs/report.md, "Output directory"): every
// file of a run goes into a fresh temporary directory beside the target, the manifest
// files.json last, then one rename swaps it in (renameat2 RENAME_EXCHANGE; two renames
// where the file system lacks it). Swaps into one parent directory are serialised by a
// lock on that directory. SIGINT and SIGTERM are taken by one thread that removes the
// temporary directory of a swap not yet begun and exits 130 / 143.
#pragma once

#include <map>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace rgeso::app {

// A usage error that is neither a config key nor a flag value (exit 2), e.g. an output
// directory that holds files rgeso-tune did not write.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Blocks SIGINT and SIGTERM in the calling thread (and so in every thread it starts)
// and starts the thread that handles them. Call first in main().
void install_signal_handling();

// The subdirectory of a `table` output that holds the point reports (points/<i>.json).
inline constexpr const char* kPointsDirectory = "points";

// Throws UsageError unless `dir` may be replaced by an output set: it does not exist, is
// an empty directory, holds a files.json (an earlier run's output), or holds a
// report.json and regular files only (the output of a version before files.json). A
// points/ subdirectory (a table run's point reports, kept for --resume) is rgeso-tune's.
void check_replaceable(const std::string& dir);

// Whether `dir` exists and check_replaceable accepts it.
bool is_replaceable_output(const std::string& dir);

// Makes `dir` hold exactly `files` (name -> contents; plain names, or points/<plain name>
// for a table's point reports) and the
// manifest files.json: `manifest` with "files" (the sorted names) added, written last.
// On any failure, or a signal before the swap, `dir` keeps its previous contents.
void replace_directory(const std::string& dir, const std::map<std::string, std::string>& files,
                       nlohmann::json manifest);

// The SHA-256 of `bytes` as 64 lowercase hex digits (the manifest's config hash).
std::string sha256_hex(const std::string& bytes);

}  // namespace rgeso::app
