// libFuzzer harness: ParseBvhString then Retarget onto the HRP-2 model
// (models/hrp2_upper.xml, loaded once). An optional first line "#trim <s>"
// sets RetargetOptions::trim_start_s (motion.trim_start_s of a config; the
// line is removed before parsing). MotionInputError is the expected
// rejection; any other exception, a sanitizer report or a result that breaks
// RetargetResult's shape (every joint of the model, finite 200 Hz samples) is
// a finding.
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "motion/bvh.h"
#include "motion/retarget.h"
#include "robot/robot_model.h"

namespace {

const odori::RobotModel& Robot() {
  // a load failure escapes: the harness cannot run without the model
  static const odori::RobotModel robot = odori::RobotModel::Load(std::string(ODORI_SOURCE_DIR) + "/models/hrp2_upper.xml");
  return robot;
}

// Splits off an optional "#trim <seconds>" first line into options->trim_start_s.
std::string TakeTrimLine(std::string text, odori::RetargetOptions* options) {
  constexpr char kPrefix[] = "#trim ";
  if (text.rfind(kPrefix, 0) != 0) return text;
  const size_t end = text.find('\n');
  const std::string value = text.substr(sizeof(kPrefix) - 1, end == std::string::npos ? std::string::npos
                                                                                       : end - (sizeof(kPrefix) - 1));
  options->trim_start_s = std::strtod(value.c_str(), nullptr);  // any double, nan and inf included
  return end == std::string::npos ? std::string() : text.substr(end + 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const odori::RobotModel& robot = Robot();
  odori::RetargetOptions options;
  const std::string text = TakeTrimLine(std::string(reinterpret_cast<const char*>(data), size), &options);
  odori::RetargetResult result;
  try {
    const odori::BvhClip clip = odori::ParseBvhString(text, "fuzz.bvh");
    result = odori::Retarget(clip, robot, options);
  } catch (const odori::MotionInputError& e) {
    return FuzzRejected(e.what());  // the expected outcome for bad input
  }
  // the shape retarget.h promises
  const odori::JointTrajectory& t = result.trajectory;
  FUZZ_CHECK(t.num_samples() >= 1, "no samples");
  FUZZ_CHECK(t.num_joints() == robot.num_joints(), "%d columns for %d joints", t.num_joints(), robot.num_joints());
  FUZZ_CHECK(t.joint_names == robot.JointNames(), "joints not in model order");
  FUZZ_CHECK(t.t0_s == 0.0 && t.rate_hz == odori::kControlRateHz, "t0 %g rate %g", t.t0_s, t.rate_hz);
  FUZZ_CHECK(result.excess.size() == robot.joints().size(), "%zu excess entries", result.excess.size());
  FUZZ_CHECK(result.hands.right.rows() == t.num_samples() && result.hands.left.rows() == t.num_samples(),
             "hand targets not sampled like the trajectory");
  FUZZ_CHECK(t.angles.allFinite(), "non-finite joint angle");
  FUZZ_CHECK(result.hands.right.allFinite() && result.hands.left.allFinite(), "non-finite hand target");
  for (const odori::JointExcess& e : result.excess) FUZZ_CHECK(e.turn_steps == 0, "%s: %d turn steps", e.joint.c_str(), e.turn_steps);
  return 0;
}
