#include "fit/infeasible_report.h"

#include "fit/problem.h"

namespace odori::fit_internal {

void AppendInfeasible(const CubicSpline& start, const LimitWorstMap& worst, const CollisionFamily* collision,
                      const std::map<int, CollisionFamily::Worst>& collision_worst, const std::string& after,
                      std::vector<std::string>* lines) {
  static const char* kKinds[] = {"angle", "velocity", "acceleration", "torque"};
  static const char* kUnits[] = {"rad", "rad/s", "rad/s^2", "N m"};
  for (const auto& [key, w] : worst) {
    const std::string& name = start.joint_names()[key.first];
    if (key.second == 0) {
      lines->push_back("infeasible: " + name + " at t=" + FormatValue("%.3f", w.time_s) + " s: angle control point " +
                       FormatValue("%.6g", w.peak) + " rad outside the buffered bound " + FormatValue("%.6g", w.limit) +
                       " by " + FormatValue("%.3g", w.ratio) + " rad" + after);
      continue;
    }
    lines->push_back("infeasible: " + name + " at t=" + FormatValue("%.3f", w.time_s) + " s: " + kKinds[key.second] +
                     " " + FormatValue("%.6g", w.peak) + " " + kUnits[key.second] + " exceeds the limit " +
                     FormatValue("%.6g", w.limit) + " by " + FormatValue("%.3g", w.peak - w.limit) + " (" +
                     FormatValue("%.9g", w.ratio) + "x)" + after);
  }
  for (const auto& [pair, w] : collision_worst)
    lines->push_back("infeasible: self-collision " + collision->PairName(pair) + " at t=" +
                     FormatValue("%.3f", w.time_s) + " s: distance " + FormatValue("%.6g", w.distance_m) +
                     " m below the margin " + FormatValue("%.6g", collision->margin_m()) + " m" + after);
}

}  // namespace odori::fit_internal
