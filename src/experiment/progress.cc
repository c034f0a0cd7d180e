#include "experiment/progress.h"

#include <cstdio>

namespace odori {

Progress::Progress(std::ostream& out, bool tty, std::vector<std::pair<std::string, double>> stages)
    : out_(out), tty_(tty), stages_(std::move(stages)), start_(std::chrono::steady_clock::now()) {
  // on a terminal, redraw the elapsed time while a long stage runs
  if (tty_) {
    ticker_ = std::thread([this] {
      std::unique_lock<std::mutex> lock(mutex_);
      while (!finished_) {
        wake_.wait_for(lock, std::chrono::milliseconds(500));
        if (!finished_ && !stage_.empty()) {
          out_ << '\r' << Line() << "\x1b[K" << std::flush;
        }
      }
    });
  }
}

Progress::~Progress() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // an aborted run: end the redrawn line so the error starts on its own
    if (tty_ && !finished_ && !stage_.empty()) out_ << '\n' << std::flush;
    finished_ = true;
  }
  wake_.notify_all();
  if (ticker_.joinable()) ticker_.join();
}

double Progress::ElapsedS() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string Progress::Line() const {
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), "%-8s %3.0f%%  %6.1f s", stage_.c_str(), percent_, ElapsedS());
  return buffer;
}

void Progress::Begin(const std::string& stage) {
  std::lock_guard<std::mutex> lock(mutex_);
  // percent done = weights of the stages before this one
  double total = 0.0, before = 0.0;
  bool found = false;
  for (const auto& [name, weight] : stages_) {
    if (name == stage) found = true;
    if (!found) before += weight;
    total += weight;
  }
  stage_ = stage;
  percent_ = total > 0.0 && found ? 100.0 * before / total : percent_;
  if (tty_)
    out_ << '\r' << Line() << "\x1b[K" << std::flush;
  else
    out_ << "odori: " << Line() << '\n' << std::flush;
}

void Progress::Finish(const std::string& outcome) {
  std::lock_guard<std::mutex> lock(mutex_);
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.1f", ElapsedS());
  if (tty_) out_ << '\r' << "\x1b[K";
  out_ << "odori: " << outcome << " in " << buffer << " s\n" << std::flush;
  finished_ = true;
  wake_.notify_all();
}

}  // namespace odori
