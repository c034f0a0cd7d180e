#include "experiment/performed_level.h"

#include "experiment/result_files.h"
#include "experiment/summary.h"

namespace odori {

PerformedLevel FinestPerformed(const std::vector<const FitResult*>& candidates, const JointTrajectory& motion,
                               const RobotModel& robot, const ReplayOptions& options) {
  PerformedLevel chosen;
  chosen.index = -1;
  for (size_t k = 0; k < candidates.size(); ++k) {
    ReplayResult replay = Replay(robot, SampleSpline(candidates[k]->spline, motion), options);
    std::vector<std::string> reasons;
    const bool pass = Verdict(*candidates[k], replay, &reasons);
    if (k == 0 || pass) {
      chosen.replay = std::move(replay);
      chosen.reasons = reasons;
    }
    if (pass) {
      chosen.index = static_cast<int>(k);
      return chosen;
    }
    chosen.failed.push_back(std::move(reasons));
  }
  return chosen;
}

}  // namespace odori
