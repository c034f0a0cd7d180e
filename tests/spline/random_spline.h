// Seeded random splines for the spline tests.
#pragma once

#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "spline/cubic_spline.h"

namespace odori::testing {

// num_joints joints with control points uniform in [-amplitude, amplitude].
// When tie_ends, the first and last three control points are equal.
inline CubicSpline RandomSpline(std::mt19937* rng, int num_control_points, int num_joints, double knot_period_s,
                                double t0_s = 0.0, double amplitude = 1.0, bool tie_ends = false) {
  std::uniform_real_distribution<double> dist(-amplitude, amplitude);
  Eigen::MatrixXd p(num_control_points, num_joints);
  for (int j = 0; j < num_joints; ++j) {
    for (int i = 0; i < num_control_points; ++i) p(i, j) = dist(*rng);
    if (tie_ends) {
      p(1, j) = p(2, j) = p(0, j);
      p(num_control_points - 2, j) = p(num_control_points - 3, j) = p(num_control_points - 1, j);
    }
  }
  std::vector<std::string> names;
  for (int j = 0; j < num_joints; ++j) names.push_back("J" + std::to_string(j));
  return CubicSpline(t0_s, knot_period_s, names, p);
}

// Smooth splines: a random walk of control points, steps uniform in
// [-step, step] from 0 (one joint).
inline CubicSpline RandomWalkSpline(std::mt19937* rng, int num_control_points, double knot_period_s, double step,
                                    double t0_s = 0.0) {
  std::uniform_real_distribution<double> dist(-step, step);
  Eigen::MatrixXd p(num_control_points, 1);
  p(0, 0) = 0.0;
  for (int i = 1; i < num_control_points; ++i) p(i, 0) = p(i - 1, 0) + dist(*rng);
  return CubicSpline(t0_s, knot_period_s, {"J0"}, p);
}

}  // namespace odori::testing
