// The "infeasible: ..." lines a solver leaves for the limits it could not
// meet, private to fit/; alm and ipopt word them alike.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "fit/collision_family.h"
#include "spline/cubic_spline.h"

namespace odori::fit_internal {

// Worst violation of one kind of limit on one joint, for the report.
// Angle (kind 0): ratio is how far outside the bound [rad]; else peak / limit.
struct LimitWorst {
  double ratio = 0.0, peak = 0.0, limit = 0.0, time_s = 0.0;
};

// Keyed by (spline joint, kind): 0 angle, 1 velocity, 2 acceleration, 3 torque.
using LimitWorstMap = std::map<std::pair<int, int>, LimitWorst>;

// Appends one line per (joint, kind) of `worst`, then one per pair of
// `collision_worst` (@pre `collision` non-null when that is non-empty), each
// ending in `after` (" after 7 augmented Lagrangian rounds").
void AppendInfeasible(const CubicSpline& start, const LimitWorstMap& worst, const CollisionFamily* collision,
                      const std::map<int, CollisionFamily::Worst>& collision_worst, const std::string& after,
                      std::vector<std::string>* lines);

}  // namespace odori::fit_internal
