#include "experiment/results_dir.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace odori {

namespace fs = std::filesystem;

namespace {

std::string Quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// True when `a` is `b` or one of b's ancestors (both absolute, normal).
bool IsSameOrAncestor(const fs::path& a, const fs::path& b) {
  auto ai = a.begin(), bi = b.begin();
  for (; ai != a.end() && bi != b.end(); ++ai, ++bi)
    if (*ai != *bi) return false;
  return ai == a.end();
}

bool HoldsMarker(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / kResultsMarker, ec);
}

bool IsEmptyDirectory(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(fs::symlink_status(dir, ec)) && fs::is_empty(dir, ec) && !ec;
}

// The rule of results_dir.h: <out> may be replaced only when it is missing,
// an empty directory, or a directory odori wrote.
void CheckReplaceable(const fs::path& final_path) {
  std::error_code ec;
  const fs::path absolute = fs::weakly_canonical(fs::absolute(final_path, ec), ec);
  const fs::path cwd = fs::current_path(ec);
  if (!cwd.empty() && IsSameOrAncestor(absolute, cwd))
    throw OutputDirError(Quoted(final_path) + ": is the current directory or contains it; --out must name a results " +
                         "directory of its own, which odori replaces whole");
  const fs::file_status status = fs::symlink_status(final_path, ec);
  if (status.type() == fs::file_type::not_found) return;
  if (fs::is_symlink(status))
    throw OutputDirError(Quoted(final_path) + ": is a symbolic link; odori replaces only a results directory it wrote");
  if (!fs::is_directory(status))
    throw OutputDirError(Quoted(final_path) + ": exists and is not a directory; odori replaces only a results " +
                         "directory it wrote (remove it or choose another --out)");
  if (IsEmptyDirectory(final_path)) return;
  if (!HoldsMarker(final_path) || !fs::is_regular_file(final_path / "summary.json", ec))
    throw OutputDirError(Quoted(final_path) + ": exists and is not a results directory odori wrote (it lacks " +
                         kResultsMarker + " or summary.json); odori replaces only its own results (remove it or " +
                         "choose another --out)");
}

// The pid in `<prefix><pid>`, or 0 when `name` is not of that form.
pid_t PidSuffix(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return 0;
  const std::string digits = name.substr(prefix.size());
  if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) return 0;
  return static_cast<pid_t>(std::stol(digits));
}

bool ProcessIsGone(pid_t pid) { return pid > 0 && kill(pid, 0) != 0 && errno == ESRCH; }

// Cleans up after runs of <out> that died (Ctrl-C, kill, a crash): their
// `.tmp-<pid>` are removed, and the old results a run moved aside to
// `.old-<pid>` go back to <out> when the new ones never arrived. Only
// directories odori made (marker or empty) are touched.
void RecoverDeadRuns(const fs::path& final_path) {
  const std::string name = final_path.filename().string();
  const fs::path parent = final_path.has_parent_path() ? final_path.parent_path() : fs::path(".");
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(parent, ec)) {
    const std::string entry_name = entry.path().filename().string();
    const pid_t tmp_pid = PidSuffix(entry_name, name + ".tmp-");
    const pid_t old_pid = PidSuffix(entry_name, name + ".old-");
    const pid_t pid = tmp_pid ? tmp_pid : old_pid;
    if (!ProcessIsGone(pid) || entry.is_symlink(ec)) continue;
    if (!HoldsMarker(entry.path()) && !IsEmptyDirectory(entry.path())) continue;
    std::error_code rename_ec;
    if (old_pid && !fs::exists(fs::symlink_status(final_path, rename_ec))) {
      fs::rename(entry.path(), final_path, rename_ec);
      if (!rename_ec) continue;
    }
    std::error_code remove_ec;
    fs::remove_all(entry.path(), remove_ec);
  }
}

// Opens and flock()s `path`, writing our pid into it. Returns the fd.
int TakeLock(const std::string& path, const std::string& final_dir) {
  for (int attempt = 0; attempt < 10; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw OutputDirError("'" + path + "': cannot create the lock file of '" + final_dir + "': " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      char text[32] = {};
      const ssize_t n = ::pread(fd, text, sizeof(text) - 1, 0);
      ::close(fd);
      const std::string pid = n > 0 ? std::string(text, static_cast<size_t>(n)) : std::string("?");
      throw OutputDirError("'" + final_dir + "': another odori run (pid " + pid.substr(0, pid.find('\n')) +
                           ") is writing it; wait for it, or choose another --out (lock '" + path + "')");
    }
    // the holder before us may have unlinked the file we opened: lock the path's file
    struct stat opened, named;
    if (::fstat(fd, &opened) == 0 && ::stat(path.c_str(), &named) == 0 && opened.st_ino == named.st_ino &&
        opened.st_dev == named.st_dev) {
      const std::string pid = std::to_string(static_cast<long>(::getpid())) + "\n";
      if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
        ::close(fd);
        throw OutputDirError("'" + path + "': cannot write the lock file: " + std::strerror(errno));
      }
      return fd;
    }
    ::close(fd);
  }
  throw OutputDirError("'" + path + "': the lock file keeps changing under another run");
}

}  // namespace

DirLock::DirLock(const std::string& dir) {
  fs::path path = fs::path(dir).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();
  path_ = path.string() + ".lock";
  fd_ = TakeLock(path_, path.string());
}

DirLock::~DirLock() {
  ::unlink(path_.c_str());  // while still holding it: see TakeLock's inode check
  ::close(fd_);
}

ResultsDir::ResultsDir(const std::string& final_dir) {
  fs::path final_path = fs::path(final_dir).lexically_normal();
  if (final_path.filename().empty()) final_path = final_path.parent_path();  // "results/x/" -> "results/x"
  final_ = final_path.string();
  temp_ = final_ + ".tmp-" + std::to_string(static_cast<long>(getpid()));
  CheckReplaceable(final_path);  // before touching anything, also the parents

  std::error_code ec;
  if (final_path.has_parent_path()) {
    fs::create_directories(final_path.parent_path(), ec);
    if (!fs::is_directory(final_path.parent_path()))
      throw OutputDirError(Quoted(final_path) + ": cannot create its parent directory " +
                           Quoted(final_path.parent_path()) + ": " +
                           (ec ? ec.message() : std::string("a path component is not a directory")));
  }
  lock_.emplace(final_);
  RecoverDeadRuns(final_path);
  CheckReplaceable(final_path);  // what a recovered run put back is odori's, but check under the lock

  fs::remove_all(temp_, ec);  // a stale directory of a recycled pid
  fs::create_directory(temp_, ec);
  std::ofstream marker(fs::path(temp_) / kResultsMarker, std::ios::binary);
  marker << "odori results directory: odori run replaces it whole on the next run with the same --out\n";
  if (ec || !marker)
    throw OutputDirError("'" + temp_ + "': cannot create the results directory: " +
                         (ec ? ec.message() : std::string("cannot write ") + kResultsMarker));
}

ResultsDir::~ResultsDir() {
  std::error_code ec;
  if (!committed_) fs::remove_all(temp_, ec);
}

std::string ResultsDir::File(const std::string& name) const { return (fs::path(temp_) / name).string(); }

void ResultsDir::Commit(const std::function<void()>& between_renames) {
  if (!fs::is_regular_file(File("summary.json")))
    throw std::logic_error(temp_ + ": Commit before summary.json was written");
  CheckReplaceable(final_);  // the user may have put something there meanwhile
  const std::string aside = final_ + ".old-" + std::to_string(static_cast<long>(getpid()));
  std::error_code ec;
  const bool replacing = fs::exists(fs::symlink_status(final_, ec));
  if (replacing) {
    fs::remove_all(aside, ec);
    fs::rename(final_, aside, ec);
    if (ec) throw OutputDirError("'" + final_ + "': cannot move the previous results aside: " + ec.message());
  }
  if (between_renames) between_renames();
  fs::rename(temp_, final_, ec);
  if (ec) {
    std::error_code restore_ec;
    if (replacing) fs::rename(aside, final_, restore_ec);
    throw OutputDirError("'" + temp_ + "': cannot rename to '" + final_ + "': " + ec.message());
  }
  committed_ = true;
  if (replacing) fs::remove_all(aside, ec);
}

}  // namespace odori
