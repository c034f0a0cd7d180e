// The retargeted human drawn beside the replay (config render.skeleton): its
// arms as thin segments in the model's world, robot-scaled as the hand
// targets of thesis eq. (5.2) are and carried by the chest of the reference
// pose, so the picture shows what the fit was asked to follow. Drawn in
// place it would sit inside the robot's arms wherever the fit follows the
// dancer; it stands kSkeletonBesideM to the robot's left instead.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

#include "motion/retarget.h"
#include "robot/robot_model.h"

namespace odori {

using SkeletonSegment = std::pair<Eigen::Vector3d, Eigen::Vector3d>;

inline constexpr double kSkeletonBesideM = 0.8;  // world +y shift (the robot's left) [m]
inline constexpr double kSpineM = 0.35;          // chest origin down to the waist, chest frame [m]
inline constexpr double kNeckM = 0.2;            // shoulder bar up to the head [m]

// Per time of `time_s` (the reference sample nearest it): the shoulder bar,
// spine and neck, and per arm shoulder -> elbow and elbow -> wrist, where the
// shoulders are the robot's and the elbows and wrists are motion.elbows and
// motion.hands, all in the chest frame of the reference pose
// (RobotModel::ChestToWorld), then shifted by kSkeletonBesideM.
// Empty when the motion has no elbows (the built-in demo is the robot's own
// motion: the ghost of the commanded pose shows it).
std::vector<std::vector<SkeletonSegment>> HumanSkeleton(const RetargetResult& motion, const RobotModel& robot,
                                                        const Eigen::VectorXd& time_s);

}  // namespace odori
