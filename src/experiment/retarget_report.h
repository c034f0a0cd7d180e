// retarget.json: what the raw retargeted motion is (source rate, frames,
// dialect) and how far it is outside the robot, per joint (peak velocity
// against the limit, range excess, share of samples outside the range).
#pragma once

#include <string>

#include "motion/retarget.h"

namespace odori {

// The JSON text (2-space indent, trailing newline); `clip` names the source.
std::string RetargetJson(const RetargetResult& motion, const std::string& clip);

}  // namespace odori
