// ResultsDir: a results directory written under a temporary name
// (`<out>.tmp-<pid>`) and swapped into <out> only when complete, so a failed
// or interrupted run never leaves a directory that looks finished, and never
// destroys anything odori did not write.
//
// The promises (README "Reliability"):
//  - <out> is replaced only when it is a directory odori wrote (it holds the
//    marker file kResultsMarker and a summary.json) or an empty directory.
//    Anything else, the current directory or one containing it, a file or a
//    symbolic link, is refused with OutputDirError before any work.
//  - Only one run writes <out> at a time: `<out>.lock` holds the writer's pid
//    under an flock(2) lock, which the kernel releases when the process dies.
//  - The swap renames the old <out> aside (`<out>.old-<pid>`), the new one
//    into place, then deletes the old. A crash between the renames leaves the
//    old results complete aside; the next run of <out> puts them back.
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "base/error.h"

namespace odori {

// The file every results directory holds, so that odori can tell its own.
inline constexpr const char* kResultsMarker = ".odori-results";

// A results path that odori must not or cannot write: the user's input is
// at fault (exit 2). The message names the path and the rule.
class OutputDirError : public InputError {
 public:
  explicit OutputDirError(const std::string& message) : InputError("output error", message) {}
};

// `<dir>.lock` held under flock(2) for this object's life, as ResultsDir
// holds it: a second writer of `dir` fails at once naming the first's pid.
class DirLock {
 public:
  // @throws OutputDirError when another process holds the lock.
  explicit DirLock(const std::string& dir);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

class ResultsDir {
 public:
  // Takes `<final_dir>.lock`, checks that final_dir may be replaced, puts
  // back the old results of a run killed mid-swap, removes the temporaries
  // of runs whose process is gone, and creates `<final_dir>.tmp-<pid>` (and
  // the parents of final_dir) holding the marker file.
  // @throws OutputDirError naming the path when final_dir may not be written,
  // is locked by another run, or cannot be created.
  explicit ResultsDir(const std::string& final_dir);
  // Removes the temporary directory unless Commit() succeeded; drops the lock.
  ~ResultsDir();
  ResultsDir(const ResultsDir&) = delete;
  ResultsDir& operator=(const ResultsDir&) = delete;

  const std::string& temp_path() const { return temp_; }
  const std::string& final_path() const { return final_; }
  // temp_path()/name
  std::string File(const std::string& name) const;
  // Swaps the finished temporary directory (which must hold summary.json)
  // into final_path(). `between_renames` runs after the old results moved
  // aside and before the new move in: the crash tests kill the process there.
  // @throws OutputDirError when final_path() may no longer be replaced or a
  // rename fails; std::logic_error when summary.json was not written.
  void Commit(const std::function<void()>& between_renames = {});
  bool committed() const { return committed_; }

 private:
  std::string final_;
  std::string temp_;
  std::optional<DirLock> lock_;  // released after the destructor removed temp_
  bool committed_ = false;
};

}  // namespace odori
