#include "experiment/results_dir.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace odori {

namespace fs = std::filesystem;

namespace {

// Removes `<final>.tmp-<pid>` siblings whose process is gone: a run killed
// by a signal (Ctrl-C) never reaches the destructor that removes its own.
void RemoveStaleTemporaries(const fs::path& final_path) {
  const std::string prefix = final_path.filename().string() + ".tmp-";
  const fs::path parent = final_path.has_parent_path() ? final_path.parent_path() : fs::path(".");
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid > 0 && kill(pid, 0) != 0 && errno == ESRCH) fs::remove_all(entry.path(), ec);
  }
}

}  // namespace

ResultsDir::ResultsDir(const std::string& final_dir) {
  fs::path final_path = fs::path(final_dir).lexically_normal();
  if (final_path.filename().empty()) final_path = final_path.parent_path();  // "results/x/" -> "results/x"
  final_ = final_path.string();
  temp_ = final_ + ".tmp-" + std::to_string(static_cast<long>(getpid()));
  RemoveStaleTemporaries(final_path);
  std::error_code ec;
  fs::remove_all(temp_, ec);  // a stale directory of a recycled pid
  fs::create_directories(temp_, ec);
  if (ec || !fs::is_directory(temp_))
    throw std::runtime_error(temp_ + ": cannot create the results directory: " + ec.message());
}

ResultsDir::~ResultsDir() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temp_, ec);
}

std::string ResultsDir::File(const std::string& name) const { return (fs::path(temp_) / name).string(); }

void ResultsDir::Commit() {
  // replace an older finished run of the same name
  std::error_code ec;
  fs::remove_all(final_, ec);
  if (ec) throw std::runtime_error(final_ + ": cannot remove the previous results: " + ec.message());
  fs::rename(temp_, final_, ec);
  if (ec) throw std::runtime_error(temp_ + ": cannot rename to " + final_ + ": " + ec.message());
  committed_ = true;
}

}  // namespace odori
