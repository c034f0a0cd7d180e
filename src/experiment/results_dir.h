// ResultsDir: a results directory written under a temporary name
// (`<out>.tmp-<pid>`) and renamed to <out> only when complete, so a failed
// or interrupted run never leaves a directory that looks finished.
#pragma once

#include <string>

namespace odori {

class ResultsDir {
 public:
  // Creates `<final_dir>.tmp-<pid>` (and the parents of final_dir), after
  // removing the `<final_dir>.tmp-<pid>` of runs whose process is gone.
  // @throws std::runtime_error naming the directory when it cannot.
  explicit ResultsDir(const std::string& final_dir);
  // Removes the temporary directory unless Commit() succeeded.
  ~ResultsDir();
  ResultsDir(const ResultsDir&) = delete;
  ResultsDir& operator=(const ResultsDir&) = delete;

  const std::string& temp_path() const { return temp_; }
  const std::string& final_path() const { return final_; }
  // temp_path()/name
  std::string File(const std::string& name) const;
  // Removes an old <final_dir> and renames the temporary directory to it.
  void Commit();
  bool committed() const { return committed_; }

 private:
  std::string final_;
  std::string temp_;
  bool committed_ = false;
};

}  // namespace odori
