#include "experiment/human_skeleton.h"

#include <algorithm>
#include <cmath>

namespace odori {

std::vector<std::vector<SkeletonSegment>> HumanSkeleton(const RetargetResult& motion, const RobotModel& robot,
                                                        const Eigen::VectorXd& time_s) {
  std::vector<std::vector<SkeletonSegment>> skeleton;
  const JointTrajectory& ref = motion.trajectory;
  const int n = ref.num_samples();
  const Eigen::MatrixXd* elbows[2] = {&motion.elbows.right, &motion.elbows.left};
  const Eigen::MatrixXd* wrists[2] = {&motion.hands.right, &motion.hands.left};
  for (int s = 0; s < 2; ++s) {
    if (n == 0 || elbows[s]->rows() != n || wrists[s]->rows() != n) return skeleton;
  }
  const JointTrajectory pose = ReorderJoints(ref, robot.JointNames());
  const ArmGeometry arms = ArmGeometryFromModel(robot);
  const Eigen::Vector3d shoulders[2] = {arms.right_shoulder, arms.left_shoulder};
  const Eigen::Vector3d mid = 0.5 * (shoulders[0] + shoulders[1]);
  skeleton.reserve(time_s.size());
  for (Eigen::Index k = 0; k < time_s.size(); ++k) {
    const double at = std::round((time_s[k] - ref.t0_s) * ref.rate_hz);
    const int i = static_cast<int>(std::clamp(at, 0.0, static_cast<double>(n - 1)));
    Eigen::Isometry3d chest = robot.ChestToWorld(pose.angles.row(i).transpose());
    chest.pretranslate(Eigen::Vector3d(0.0, kSkeletonBesideM, 0.0));
    std::vector<SkeletonSegment> segments = {{chest * shoulders[0], chest * shoulders[1]},
                                             {chest * mid, chest * Eigen::Vector3d(mid.x(), 0.0, -kSpineM)},
                                             {chest * mid, chest * Eigen::Vector3d(mid.x(), 0.0, mid.z() + kNeckM)}};
    for (int s = 0; s < 2; ++s) {
      const Eigen::Vector3d elbow = chest * Eigen::Vector3d(elbows[s]->row(i).transpose());
      segments.emplace_back(chest * shoulders[s], elbow);
      segments.emplace_back(elbow, chest * Eigen::Vector3d(wrists[s]->row(i).transpose()));
    }
    skeleton.push_back(std::move(segments));
  }
  return skeleton;
}

}  // namespace odori
