// Progress: what the pipeline is doing, on stderr. On a terminal one line
// "stage  NN%  elapsed" redrawn in place (also while a stage runs); otherwise
// one plain line per stage, so logs stay readable.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace odori {

class Progress {
 public:
  // `stages`: names with relative weights (their share of the 100%).
  // `tty`: redraw one line (isatty(2)) or print plain lines.
  Progress(std::ostream& out, bool tty, std::vector<std::pair<std::string, double>> stages);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Starts `stage` (one of the names given); earlier stages count as done.
  void Begin(const std::string& stage);
  // Ends the display with a final line naming `outcome`.
  void Finish(const std::string& outcome);

  // The text of the progress line (tests).
  std::string Line() const;

 private:
  void Draw();
  double ElapsedS() const;

  std::ostream& out_;
  bool tty_;
  std::vector<std::pair<std::string, double>> stages_;
  std::chrono::steady_clock::time_point start_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::string stage_;
  double percent_ = 0.0;
  bool finished_ = false;
  std::thread ticker_;
};

}  // namespace odori
