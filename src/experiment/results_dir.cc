#include "experiment/results_dir.h"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace odori {

namespace fs = std::filesystem;

ResultsDir::ResultsDir(const std::string& final_dir) {
  fs::path final_path = fs::path(final_dir).lexically_normal();
  if (final_path.filename().empty()) final_path = final_path.parent_path();  // "results/x/" -> "results/x"
  final_ = final_path.string();
  temp_ = final_ + ".tmp-" + std::to_string(static_cast<long>(getpid()));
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
