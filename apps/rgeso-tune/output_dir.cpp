#include "output_dir.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <mutex>
#include <pthread.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace rgeso::app {

namespace fs = std::filesystem;

namespace {

// ---- signals --------------------------------------------------------------------------

// Held by a swap from the creation of its temporary directory to its end; the signal
// thread takes it before it exits, so it never exits in the middle of a swap.
std::mutex g_swap_mutex;
std::atomic<int> g_swap_counter{0};  // numbers the temporary directories of this process
std::atomic<int> g_stop{0};  // the signal received (0: none)
fs::path g_temporary;        // the temporary directory of the swap in progress (under g_swap_mutex)

void remove_quietly(const fs::path& p) {
  std::error_code ec;
  fs::remove_all(p, ec);
}

[[noreturn]] void exit_on_signal(int sig) {
  std::fflush(stdout);
  std::fflush(stderr);
  std::_Exit(128 + sig);  // 130 for SIGINT, 143 for SIGTERM
}

// ---- test hooks -----------------------------------------------------------------------

// RGESO_TEST_HOOK="step=action[,step=action]": at `step` ("written": the temporary
// directory is complete; "locked": the lock is held, before the swap; "between-renames":
// after the first of two renames) do `action` ("kill": SIGKILL, as a power cut would;
// "term": SIGTERM to itself, then wait for the signal thread; "sleep": wait 1 s).
// RGESO_TEST_NO_EXCHANGE=1 forces the two-rename swap. For the tests of tests/cli only.
void test_hook(const char* step) {
  const char* env = std::getenv("RGESO_TEST_HOOK");
  if (!env) return;
  const std::string spec = std::string(",") + env + ",";
  auto has = [&](const char* action) { return spec.find(std::string(",") + step + "=" + action + ",") != std::string::npos; };
  if (has("kill")) ::raise(SIGKILL);
  if (has("term")) {
    ::kill(::getpid(), SIGTERM);
    for (int i = 0; i < 200 && !g_stop.load(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (has("sleep")) std::this_thread::sleep_for(std::chrono::seconds(1));
}

// ---- files ----------------------------------------------------------------------------

[[noreturn]] void fail_io(const std::string& what, const fs::path& p) {
  throw std::runtime_error(what + " '" + p.string() + "': " + std::strerror(errno));
}

void write_file(const fs::path& p, const std::string& contents) {
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) fail_io("cannot create", p);
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      fail_io("cannot write", p);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) fail_io("cannot write", p);
}

void sync_directory(const fs::path& d) {
  const int fd = ::open(d.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

// The target as parent + name, with "out/x/" read as "out/x".
void split(const std::string& dir, fs::path& parent, std::string& name) {
  fs::path t = fs::path(dir).lexically_normal();
  if (t.filename().empty()) t = t.parent_path();
  name = t.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw UsageError("output directory '" + dir + "': give a directory by name (not '.', '..' or '/')");
  parent = t.parent_path().empty() ? fs::path(".") : t.parent_path();
}

// Temporaries of runs that died (SIGKILL, a power cut) beside the target:
// ".<name>.tmp-<pid>-<n>" and ".<name>.old-<pid>-<n>" of a pid that no longer runs.
void remove_stale_temporaries(const fs::path& parent, const std::string& name) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string f = e.path().filename().string();
    for (const char* kind : {".tmp-", ".old-"}) {
      const std::string prefix = "." + name + kind;
      if (f.rfind(prefix, 0) != 0) continue;
      const long pid = std::strtol(f.c_str() + prefix.size(), nullptr, 10);
      if (pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
        remove_quietly(e.path());
    }
  }
}

// An exclusive lock on the parent directory, released when the object goes (or the
// process ends): swaps into one parent never interleave.
class DirectoryLock {
 public:
  explicit DirectoryLock(const fs::path& parent) : fd_(::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
    if (fd_ < 0) fail_io("cannot open", parent);
    while (::flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR) fail_io("cannot lock", parent);
  }
  ~DirectoryLock() { ::close(fd_); }
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_;
};

bool exchange_supported() {
  const char* env = std::getenv("RGESO_TEST_NO_EXCHANGE");
  return !(env && std::string(env) == "1");
}

std::string why_not_replaceable(const fs::path& d) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(d, ec);
  if (ec || !fs::exists(st)) return "";
  if (fs::is_symlink(st)) return "is a symbolic link (give the directory it names)";
  if (!fs::is_directory(st)) return "exists and is not a directory";
  bool any = false, report = false, other = false;
  for (const auto& e : fs::directory_iterator(d, ec)) {
    const std::string f = e.path().filename().string();
    // The point reports a `table` run writes as it goes (kept for --resume after a
    // killed run; docs/batch.md): rgeso-tune's own, so they do not block a re-run.
    if (f == kPointsDirectory && e.is_directory(ec) && !e.is_symlink(ec)) continue;
    any = true;
    if (f == "files.json") return "";
    if (f == "report.json") report = true;
    if (!e.is_regular_file(ec) || e.is_symlink(ec)) other = true;
  }
  if (ec) return std::string("cannot be read: ") + ec.message();
  if (!any || (report && !other)) return "";
  return "holds files rgeso-tune did not write (no files.json): give a new or empty directory";
}

}  // namespace

void install_signal_handling() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set] {
    int sig = 0;
    while (sigwait(&set, &sig) != 0) {
    }
    g_stop.store(sig);
    // A swap not yet begun sees g_stop and removes its temporary directory; one begun
    // completes. Either way the output directory is whole when the process ends here.
    std::lock_guard<std::mutex> lock(g_swap_mutex);
    if (!g_temporary.empty()) remove_quietly(g_temporary);
    exit_on_signal(sig);
  }).detach();
}

void check_replaceable(const std::string& dir) {
  const std::string why = why_not_replaceable(dir);
  if (!why.empty()) throw UsageError("output directory '" + dir + "' " + why);
}

bool is_replaceable_output(const std::string& dir) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(dir, ec)) && why_not_replaceable(dir).empty();
}

namespace {

// Lists the file names in manifest["files"]; true when some go into points/. Each name
// is plain, or points/<plain name> (a table's point reports).
bool list_files(const std::map<std::string, std::string>& files, nlohmann::json& manifest) {
  manifest["files"] = nlohmann::json::array();
  bool points = false;
  for (const auto& [f, text] : files) {
    const std::string prefix = std::string(kPointsDirectory) + "/";
    const bool in_points = f.rfind(prefix, 0) == 0;
    const std::string base = in_points ? f.substr(prefix.size()) : f;
    if (base.empty() || base[0] == '.' || base.find('/') != std::string::npos || f == "files.json")
      throw std::logic_error("output file name '" + f + "' is not a plain name");
    points = points || in_points;
    manifest["files"].push_back(f);
  }
  return points;
}

// Puts the complete set `tmp` in place of `target` (absent: one rename; present: an
// atomic exchange, or two renames where the file system has none).
void swap_into(const fs::path& tmp, const fs::path& target, const fs::path& parent, const std::string& name,
               const std::string& tag) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target, ec))) {
    if (::rename(tmp.c_str(), target.c_str()) != 0) fail_io("cannot rename into", target);
  } else if (exchange_supported() &&
             ::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
    remove_quietly(tmp);  // now the previous contents
  } else {
    if (exchange_supported() && errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
      fail_io("cannot exchange with", target);
    // Two renames: in between, the target does not exist (never a mix).
    const fs::path old = parent / ("." + name + ".old-" + tag);
    if (::rename(target.c_str(), old.c_str()) != 0) fail_io("cannot rename", target);
    test_hook("between-renames");
    if (::rename(tmp.c_str(), target.c_str()) != 0) fail_io("cannot rename into", target);
    remove_quietly(old);
  }
}

}  // namespace

void replace_directory(const std::string& dir, const std::map<std::string, std::string>& files, nlohmann::json manifest) {
  fs::path parent;
  std::string name;
  split(dir, parent, name);
  check_replaceable(dir);
  fs::create_directories(parent);
  const bool points = list_files(files, manifest);

  std::lock_guard<std::mutex> swap(g_swap_mutex);
  if (g_stop.load()) exit_on_signal(g_stop.load());
  const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(g_swap_counter++);
  const fs::path tmp = parent / ("." + name + ".tmp-" + tag);
  if (::mkdir(tmp.c_str(), 0777) != 0) fail_io("cannot create", tmp);
  g_temporary = tmp;
  try {
    if (points && ::mkdir((tmp / kPointsDirectory).c_str(), 0777) != 0) fail_io("cannot create", tmp / kPointsDirectory);
    for (const auto& [f, text] : files) write_file(tmp / f, text);
    write_file(tmp / "files.json", manifest.dump(2) + "\n");  // last: the set is complete
    sync_directory(tmp);
    test_hook("written");
    DirectoryLock lock(parent);
    remove_stale_temporaries(parent, name);
    test_hook("locked");
    // The last point at which a signal leaves the previous contents in place.
    if (g_stop.load()) {
      remove_quietly(tmp);
      g_temporary.clear();
      exit_on_signal(g_stop.load());
    }
    const fs::path target = parent / name;
    check_replaceable(target.string());  // again, under the lock
    swap_into(tmp, target, parent, name, tag);
    g_temporary.clear();
    sync_directory(parent);
  } catch (...) {
    remove_quietly(tmp);
    g_temporary.clear();
    throw;
  }
}

namespace {

std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

// FIPS 180-4, 6.2.2: one 64-byte block into the hash state h.
void sha256_block(std::uint32_t h[8], const unsigned char* block) {
  static const std::uint32_t k[64] = {
      0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5, 0xd807aa98,
      0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786,
      0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8,
      0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13,
      0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819,
      0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a,
      0x5b9cca4f, 0x682e6ff3, 0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
      0xc67178f2};
  std::uint32_t w[64];
  for (int i = 0; i < 16; ++i) {
    w[i] = 0;
    for (int b = 0; b < 4; ++b) w[i] = (w[i] << 8) | block[4 * i + b];
  }
  for (int i = 16; i < 64; ++i) {
    const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
    const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
    w[i] = w[i - 16] + s0 + w[i - 7] + s1;
  }
  std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
  for (int i = 0; i < 64; ++i) {
    const std::uint32_t t1 = hh + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + k[i] + w[i];
    const std::uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
    hh = g;
    g = f;
    f = e;
    e = d + t1;
    d = c;
    c = b;
    b = a;
    a = t1 + t2;
  }
  h[0] += a, h[1] += b, h[2] += c, h[3] += d, h[4] += e, h[5] += f, h[6] += g, h[7] += hh;
}

}  // namespace

// FIPS 180-4.
std::string sha256_hex(const std::string& bytes) {
  std::uint32_t h[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::string m = bytes;
  const std::uint64_t bits = static_cast<std::uint64_t>(bytes.size()) * 8;
  m += static_cast<char>(0x80);
  while (m.size() % 64 != 56) m += '\0';
  for (int i = 7; i >= 0; --i) m += static_cast<char>((bits >> (8 * i)) & 0xff);
  for (std::size_t off = 0; off < m.size(); off += 64)
    sha256_block(h, reinterpret_cast<const unsigned char*>(m.data() + off));
  char out[65];
  for (int i = 0; i < 8; ++i) std::snprintf(out + 8 * i, 9, "%08x", h[i]);
  return std::string(out, 64);
}

}  // namespace rgeso::app
