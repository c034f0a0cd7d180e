#include "sim/stop_rule.h"

#include <cassert>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace odori {

double StopThreshold(const JointInfo& joint, const ReplayOptions& options) {
  // an absolute threshold (hrpsys's 0.2 rad) overrides the range fraction
  if (options.stop_rad.has_value()) {
    const double rad = *options.stop_rad;
    if (!(rad > 0.0) || !std::isfinite(rad)) {
      std::ostringstream message;
      message << "replay.stop_threshold.rad = " << rad << " must be a finite number > 0";
      throw std::invalid_argument(message.str());
    }
    return rad;
  }
  const double fraction = options.stop_fraction_of_range;
  if (!(fraction > 0.0) || !std::isfinite(fraction)) {
    std::ostringstream message;
    message << "replay.stop_threshold.fraction_of_range = " << fraction << " must be a finite number > 0";
    throw std::invalid_argument(message.str());
  }
  // thesis ch. 1.2: a percentage of the joint's moving range
  return fraction * joint.range();
}

std::optional<StopEvent> CheckStop(double time_s, const std::vector<std::string>& joint_names,
                                   const Eigen::VectorXd& commanded, const Eigen::VectorXd& actual,
                                   const Eigen::VectorXd& threshold, const std::vector<bool>& monitored) {
  const int n = static_cast<int>(joint_names.size());
  assert(commanded.size() == n && actual.size() == n && threshold.size() == n);
  assert(static_cast<int>(monitored.size()) == n);

  // the joint furthest over its threshold, strictly greater than it
  std::optional<StopEvent> stop;
  double worst_ratio = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!monitored[i]) continue;
    const double error = std::abs(commanded[i] - actual[i]);
    const bool over = !std::isfinite(error) || error > threshold[i];
    if (!over) continue;
    const double ratio = std::isfinite(error) ? error / threshold[i] : INFINITY;
    if (stop.has_value() && !(ratio > worst_ratio)) continue;
    worst_ratio = ratio;
    stop = StopEvent{time_s, joint_names[i], error, threshold[i], kStopReasonTrackingError};
  }
  return stop;
}

StopEvent SelfContactStop(const ContactEvent& contact) {
  StopEvent stop;
  stop.time_s = contact.time_s;
  stop.reason = kStopReasonSelfContact;
  stop.body1 = contact.body1;
  stop.body2 = contact.body2;
  stop.geom1 = contact.geom1;
  stop.geom2 = contact.geom2;
  return stop;
}

}  // namespace odori
