#include "experiment/retarget_report.h"

#include <nlohmann/json.hpp>

namespace odori {

std::string RetargetJson(const RetargetResult& motion, const std::string& clip) {
  using Json = nlohmann::ordered_json;
  Json j;
  j["format"] = "odori-retarget/1";
  j["clip"] = clip;
  j["dialect"] = motion.dialect;
  j["source_rate_hz"] = motion.source_rate_hz;
  j["source_frames"] = motion.source_frames;
  j["rate_hz"] = motion.trajectory.rate_hz;
  j["samples"] = motion.trajectory.num_samples();
  j["duration_s"] = motion.trajectory.duration_s();
  j["joints"] = motion.trajectory.joint_names;
  Json excess = Json::object();
  for (const JointExcess& e : motion.excess)
    excess[e.joint] = {{"peak_velocity_rad_s", e.peak_velocity},
                       {"velocity_limit_rad_s", e.velocity_limit},
                       {"velocity_ratio", e.velocity_limit > 0 ? Json(e.peak_velocity / e.velocity_limit) : Json(nullptr)},
                       {"range_excess_rad", e.range_excess_rad},
                       {"fraction_outside_range", e.fraction_outside_range}};
  j["excess"] = excess;
  return j.dump(2) + "\n";
}

}  // namespace odori
