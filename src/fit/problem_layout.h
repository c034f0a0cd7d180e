// ProblemLayout: how the fit's unknowns map onto the spline's control points
// (DESIGN.md §4), private to fit/.
//
// Per joint the first three and the last three control points are tied
// (thesis ch. 5.1): they share one unknown, so p0 = p1 = p2 and
// p_{m-3} = p_{m-2} = p_{m-1} hold exactly. A group of tied control points is
// an unknown only when every control point of the group is free; all other
// control points keep their start values bit for bit.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "spline/cubic_spline.h"

namespace odori::fit_internal {

struct ProblemLayout {
  // Start spline: fixed control points are read from here.
  CubicSpline start;
  // var(i, j): index of the unknown of control point i of joint j, or -1 (fixed).
  Eigen::MatrixXi var;
  int num_vars = 0;
  // For each unknown: its joint and the control points it sets.
  std::vector<int> var_joint;
  std::vector<std::vector<int>> var_points;

  int num_spans() const { return start.num_spans(); }
  // True when span k of joint j has at least one unknown.
  bool SpanHasVars(int joint, int span) const;
  // True when span k has an unknown in any joint.
  bool SpanHasAnyVars(int span) const;
  // Control points of span k of joint j for unknowns x.
  void SpanPoints(const std::vector<double>& x, int joint, int span, double p[4]) const;
  // The spline for unknowns x.
  CubicSpline ToSpline(const std::vector<double>& x) const;
  // The unknowns read from the start spline (first control point of each group).
  std::vector<double> StartValues() const;
};

// Layout over `start`: joint j has unknowns only when optimized[j], and only
// for groups whose control points all have free(i, j).
// @pre free is num_control_points x num_joints; num_control_points >= 5.
ProblemLayout MakeLayout(const CubicSpline& start, const std::vector<bool>& optimized,
                         const Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>& free);

// Control points for a reference of `duration_s`: m = ceil(duration / T) + 3,
// at least 5 (one span more than the tie needs).
int NumControlPoints(double duration_s, double knot_period_s);

}  // namespace odori::fit_internal
