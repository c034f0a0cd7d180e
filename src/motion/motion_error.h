// MotionInputError: the one exception type for bad motion input (BVH clips,
// dialect files, trajectory CSV, retarget options). Its message names the
// file, the line where known, and the rule broken; callers map it to exit 2.
#pragma once

#include <stdexcept>

namespace odori {

class MotionInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace odori
