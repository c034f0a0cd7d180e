// MujocoErrorScope: turns MuJoCo's fatal mju_error into a C++ exception for
// the code that runs inside the scope, so a bad model never exits the process.
//
// MuJoCo reports fatal errors through the global hook mju_user_error and exits
// if the hook returns. While a scope is alive on a thread, an mju_error raised
// on that thread throws MujocoError (the C frames in between are unwound; the
// amd64 MuJoCo build has unwind tables, and MuJoCo may leak the allocation it
// was making). mju_error on any other thread goes to the hook that was
// installed before the first scope (e.g. a test fixture's), or, if there was
// none, is printed to stderr before std::abort(). Scopes nest and may be used
// from several threads at once; the previous hook is restored when the last
// scope ends. Catch MujocoError at the boundary (RobotModel::Load does).
#pragma once

#include <stdexcept>

namespace odori {

class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class MujocoErrorScope {
 public:
  MujocoErrorScope();
  ~MujocoErrorScope();
  MujocoErrorScope(const MujocoErrorScope&) = delete;
  MujocoErrorScope& operator=(const MujocoErrorScope&) = delete;
};

}  // namespace odori
