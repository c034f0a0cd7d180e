// MotionInputError: the one exception type for bad motion input (BVH clips,
// dialect files, trajectory CSV, retarget options). Its message names the
// file, the line where known, and the rule broken; callers map it to exit 2.
#pragma once

#include <string>

#include "base/error.h"

namespace odori {

class MotionInputError : public InputError {
 public:
  explicit MotionInputError(const std::string& message) : InputError("motion input error", message) {}
};

}  // namespace odori
