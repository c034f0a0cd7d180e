// CollisionFamily: the self-collision limit as one constraint family of the
// augmented Lagrangian fit (DESIGN.md §4), private to fit/.
//
// At every 200 Hz sample of the spline and every pair MuJoCo can collide
// (robot/self_collision.h): d(q(t_n)) >= margin, as g = (target - d) / s <= 0
// with target = margin + limit_margin x s and s = kCollisionScale, so an
// iterate within the ALM's stopping accuracy keeps d >= margin. Rows are
// screened like torque: a (sample, pair) becomes a residual only while the
// pair is within margin + kCollisionScreen, or holds a multiplier. d and its
// gradient are exact at every Ceres evaluation (GJK and mj_jac on both
// threads, in the evaluation callback): a row linearized once per round let
// the inner solve step deep into the waist on the salsa (min distance -4 cm
// -> -18 cm in two rounds). dd/dq is chained with the B-spline value weights
// B0 onto the span's unknowns, over the joints that move one body of the
// pair relative to the other.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ceres/ceres.h>

#include "fit/problem_layout.h"
#include "fit/span_params.h"
#include "robot/robot_model.h"
#include "robot/self_collision.h"
#include "spline/sample_weights.h"

namespace odori::fit_internal {

inline constexpr double kCollisionQueryRadius = 0.06;  // distances beyond are not computed [m]
inline constexpr double kCollisionScreen = 0.03;       // rows for pairs within margin + this [m]
inline constexpr double kCollisionScale = 0.01;        // normalization of g [m]
// Rows sit at each near pair's local minima of distance over time and this
// many samples either side: the samples between follow the smooth spline,
// and any that still breaks its target gains a multiplier, hence a row.
inline constexpr int kCollisionMinimumSpread = 2;

class CollisionFamily {
 public:
  // The family over every 200 Hz sample of layout.start with unknowns.
  // robot_index[j] is the robot joint of spline joint j. `mu` is the ALM's
  // penalty, read by the residuals.
  CollisionFamily(const ProblemLayout& layout, const std::vector<int>& robot_index, const RobotModel& robot,
                  double margin_m, double rate_hz, double limit_margin, int threads, const double* mu);
  ~CollisionFamily();

  int num_pairs() const { return static_cast<int>(collision_.front()->pairs().size()); }

  // Distances of every pair at every sample for x (capped at the query
  // radius), kept for Measure and Screen.
  void MeasureAll(const std::vector<double>& x);

  // The worst distance of a pair below the margin, for the report.
  struct Worst {
    double distance_m = 0.0, time_s = 0.0;
  };
  // Largest g over the rows from the last MeasureAll; multiplier update when
  // `update`; max min(lambda, -g) into *complementarity; pairs under the
  // margin (by more than the certificate's tolerance) into *worst.
  double Measure(bool update, double* complementarity, std::map<int, Worst>* worst);
  // Largest g from the last MeasureAll, nothing updated.
  double MaxViolation() const;

  // Marks the near minima of the last MeasureAll as rows of every later inner
  // problem (a rejected round stepped into pairs its screen left out);
  // returns how many were not marked before.
  int ForceNear();

  // Rows of the next inner problem: near pairs, those with a multiplier and
  // the forced ones, evaluated at x.
  void Screen(const std::vector<double>& x);
  // Distances of the rows' samples at x, and their gradients when
  // `gradients` (the evaluation callback: candidate points need no Jacobian).
  void Prepare(const std::vector<double>& x, bool gradients);

  // The residual blocks of the screened rows and their unknowns.
  const std::vector<std::unique_ptr<ceres::CostFunction>>& costs() const { return costs_; }
  const std::vector<std::vector<int>>& cost_vars() const { return cost_vars_; }

  // For a solver that states the rows as constraints (ipopt): the screened
  // rows of the last Screen, in the order of costs(); a row is
  // d >= target_m(). EvaluateRows computes d (and dd/dx when `gradients`)
  // exactly for every row at x; RowDistance/RowGradient read them.
  int num_rows() const { return static_cast<int>(row_sample_.size()); }
  void EvaluateRows(const std::vector<double>& x, bool gradients);
  double RowDistance(int row) const;
  // dd/dx_{cost_vars()[row][b]}
  double RowGradient(int row, int b) const;
  double target_m() const { return target_m_; }
  // Keeps every current row in later screens and adds the (sample, pair)s of
  // the last MeasureAll below the target that are not rows, with
  // kCollisionMinimumSpread samples either side; returns how many broke
  // outside the rows.
  int ForceViolated();

  std::string PairName(int pair) const { return collision_.front()->pairs()[pair].name(); }
  double margin_m() const { return margin_m_; }

  struct Sample;

 private:
  // Per (sample, pair): within kCollisionMinimumSpread samples of a local
  // minimum over time of a near pair's distance, at the last MeasureAll.
  std::vector<bool> NearMinima() const;
  Eigen::VectorXd PoseAt(const std::vector<double>& x, const SampleWeight& w) const;

  const ProblemLayout& layout_;
  std::vector<int> robot_index_;
  int num_robot_joints_ = 0;
  double margin_m_, target_m_;
  const double* mu_;
  std::vector<std::unique_ptr<SelfCollision>> collision_;  // one per thread
  std::vector<std::unique_ptr<Sample>> samples_;            // samples with unknowns
  Eigen::MatrixXd last_d_;                                  // samples x pairs
  std::vector<double> lambda_;                              // samples x pairs
  std::vector<bool> forced_;                                // samples x pairs
  std::vector<int> active_;                                 // samples with rows
  std::vector<std::unique_ptr<ceres::CostFunction>> costs_;
  std::vector<std::vector<int>> cost_vars_;
  std::vector<int> row_sample_, row_index_;  // per cost: index into active_ samples_, row of that sample
  std::vector<std::vector<int>> row_cols_;   // per cost: columns of the sample's grad
};

}  // namespace odori::fit_internal
