// StopRule: HRP-2's tracking-error stop (thesis ch. 1.2: "1 or 2 percent of
// joint moving range"; hrpsys SoftErrorLimiter: 0.2 rad) and the self-contact
// stop (a link touching another link is the damage the stop exists to
// prevent), as pure functions so the rules are testable without a simulation.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "robot/robot_model.h"
#include "sim/replay.h"

namespace odori {

inline constexpr char kStopReasonTrackingError[] = "tracking error";
inline constexpr char kStopReasonSelfContact[] = "self-contact";

// The stop threshold of one joint [rad]: options.stop_rad when set, else
// options.stop_fraction_of_range * joint.range().
// @throws std::invalid_argument when the chosen setting is not > 0 (names
// the field and its value).
double StopThreshold(const JointInfo& joint, const ReplayOptions& options);

// Checks one control sample. `commanded`, `actual` [rad] and `threshold` [rad]
// have one entry per name in `joint_names`; joints with monitored[i] == false
// (no servo: kp == 0) are ignored. A joint stops the replay when
// |commanded - actual| > threshold (strictly). When several joints pass their
// threshold at the same sample, the one with the largest error / threshold
// is reported. Returns nullopt when no monitored joint is over its threshold.
// A non-finite error counts as over the threshold.
// @pre all vectors have joint_names.size() entries.
std::optional<StopEvent> CheckStop(double time_s, const std::vector<std::string>& joint_names,
                                   const Eigen::VectorXd& commanded, const Eigen::VectorXd& actual,
                                   const Eigen::VectorXd& threshold, const std::vector<bool>& monitored);

// The stop for a link-against-link contact: its time, bodies and geoms,
// reason kStopReasonSelfContact, no joint (error and threshold 0).
StopEvent SelfContactStop(const ContactEvent& contact);

}  // namespace odori
