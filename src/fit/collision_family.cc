#include "fit/collision_family.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fit/certificate.h"

namespace odori::fit_internal {

struct CollisionFamily::Sample {
  SampleWeight weight;
  double time_s = 0.0;
  SpanParams params;         // joints with unknowns in the span
  std::vector<int> columns;  // robot index of params.joints
  std::vector<int> rows;     // the pair of each screened row
  std::vector<double> d;     // per row, at the current point [m] (a lower bound where the row is inactive)
  Eigen::MatrixXd grad;      // rows x params.vars, dd/dx at the current point [m/rad]
  Eigen::VectorXd q_exact;   // the pose of the last exact distances (empty: none since Screen)
  std::vector<double> d_exact;
};

namespace {

// g = (target - d) / s of one (sample, pair) row as sqrt(mu) max(0, g + lambda/mu),
// d and dd/dx as the evaluation callback left them for the current point.
class CollisionCost : public ceres::CostFunction {
 public:
  CollisionCost(const CollisionFamily::Sample* sample, int row, std::vector<int> cols, double target,
                const double* lambda, const double* mu)
      : sample_(sample), row_(row), cols_(std::move(cols)), target_(target), lambda_(lambda), mu_(mu) {
    set_num_residuals(1);
    for (size_t b = 0; b < cols_.size(); ++b) mutable_parameter_block_sizes()->push_back(1);
  }
  bool Evaluate(double const* const*, double* residuals, double** jacobians) const override;

 private:
  const CollisionFamily::Sample* sample_;
  int row_;
  std::vector<int> cols_;  // columns of sample_->grad
  double target_;
  const double* lambda_;
  const double* mu_;
};

}  // namespace

bool CollisionCost::Evaluate(double const* const*, double* residuals, double** jacobians) const {
  const double mu = *mu_, sqrt_mu = std::sqrt(mu);
  const double d = sample_->d[row_];
  const double a = (target_ - d) / kCollisionScale + *lambda_ / mu;
  residuals[0] = a > 0.0 ? sqrt_mu * a : 0.0;
  if (!jacobians) return true;
  const double f = a > 0.0 ? -sqrt_mu / kCollisionScale : 0.0;
  for (size_t b = 0; b < cols_.size(); ++b)
    if (jacobians[b]) jacobians[b][0] = f * sample_->grad(row_, cols_[b]);
  return true;
}

CollisionFamily::CollisionFamily(const ProblemLayout& layout, const std::vector<int>& robot_index,
                                 const RobotModel& robot, double margin_m, double rate_hz, double limit_margin,
                                 int threads, const double* mu)
    : layout_(layout),
      robot_index_(robot_index),
      num_robot_joints_(robot.num_joints()),
      margin_m_(margin_m),
      target_m_(margin_m + limit_margin * kCollisionScale),
      mu_(mu) {
  collision_.push_back(std::make_unique<SelfCollision>(robot, kCollisionQueryRadius));
  for (int t = 1; t < std::max(1, threads); ++t) collision_.push_back(collision_.front()->Clone());
  const CubicSpline& s = layout_.start;
  const int n = static_cast<int>(std::floor((s.end_time_s() - s.t0_s()) * rate_hz + 1e-9)) + 1;
  const std::vector<SampleWeight> grid =
      ComputeSampleWeights(s.t0_s(), s.knot_period_s(), s.num_spans(), s.t0_s(), rate_hz, n);
  std::vector<int> all(s.num_joints());
  for (int j = 0; j < s.num_joints(); ++j) all[j] = j;
  for (int g = 0; g < n; ++g) {
    if (!layout_.SpanHasAnyVars(grid[g].span)) continue;
    auto sample = std::make_unique<Sample>();
    sample->weight = grid[g];
    sample->time_s = s.t0_s() + g / rate_hz;
    sample->params = MakeSpanParams(layout_, all, grid[g].span, true);
    for (int j : sample->params.joints) sample->columns.push_back(robot_index_[j]);
    samples_.push_back(std::move(sample));
  }
  lambda_.assign(samples_.size() * num_pairs(), 0.0);
  forced_.assign(samples_.size() * num_pairs(), false);
  last_d_ = Eigen::MatrixXd::Constant(static_cast<int>(samples_.size()), num_pairs(), kCollisionQueryRadius);
}

CollisionFamily::~CollisionFamily() = default;

Eigen::VectorXd CollisionFamily::PoseAt(const std::vector<double>& x, const SampleWeight& w) const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(num_robot_joints_);
  double p[4];
  for (int j = 0; j < layout_.start.num_joints(); ++j) {
    layout_.SpanPoints(x, j, w.span, p);
    for (int c = 0; c < 4; ++c) q[robot_index_[j]] += w.value[c] * p[c];
  }
  return q;
}

void CollisionFamily::MeasureAll(const std::vector<double>& x) {
  ParallelFor(static_cast<int>(samples_.size()), static_cast<int>(collision_.size()), [&](int t, int i) {
    last_d_.row(i) = collision_[t]->Distances(PoseAt(x, samples_[i]->weight)).transpose();
  });
}

double CollisionFamily::Measure(bool update, double* complementarity, std::map<int, Worst>* worst) {
  double max_g = -std::numeric_limits<double>::infinity();
  const int np = num_pairs();
  for (size_t i = 0; i < samples_.size(); ++i) {
    for (int p = 0; p < np; ++p) {
      const double d = last_d_(static_cast<int>(i), p);
      const double g = (target_m_ - d) / kCollisionScale;
      double& lambda = lambda_[i * np + p];
      if (update) lambda = std::max(0.0, lambda + *mu_ * g);
      *complementarity = std::max(*complementarity, std::min(lambda, -g));
      max_g = std::max(max_g, g);
      if (worst && d < margin_m_ - kCollisionTolerance) {
        auto it = worst->find(p);
        if (it == worst->end() || d < it->second.distance_m) (*worst)[p] = {d, samples_[i]->time_s};
      }
    }
  }
  return max_g;
}

void CollisionFamily::Prepare(const std::vector<double>& x, bool gradients) {
  const int np = num_pairs();
  const Eigen::MatrixXd& levers = collision_.front()->levers();
  ParallelFor(static_cast<int>(active_.size()), static_cast<int>(collision_.size()), [&](int t, int i) {
    Sample& s = *samples_[active_[i]];
    const Eigen::VectorXd q = PoseAt(x, s.weight);
    // both lists are in pair order
    auto match = [](const std::vector<PairDistance>& near, const std::vector<int>& pairs) {
      std::vector<const PairDistance*> found(pairs.size(), nullptr);
      for (size_t r = 0, k = 0; r < pairs.size(); ++r) {
        while (k < near.size() && near[k].pair < pairs[r]) ++k;
        if (k < near.size() && near[k].pair == pairs[r]) found[r] = &near[k];
      }
      return found;
    };
    auto row_lambda = [&](size_t r) { return lambda_[static_cast<size_t>(active_[i]) * np + s.rows[r]]; };
    // Every row provably inactive (residual and Jacobian exactly 0): the
    // distance moves by at most sum_j lever_j |Δq_j| from the last exact one,
    // so no pose is needed. Late in an inner solve the steps are small and
    // most samples are skipped this way.
    if (s.q_exact.size() == q.size()) {
      const Eigen::VectorXd dq = (q - s.q_exact).cwiseAbs();
      bool inactive = true;
      for (size_t r = 0; r < s.rows.size() && inactive; ++r) {
        const double bound = s.d_exact[r] - levers.row(s.rows[r]).dot(dq);
        inactive = (target_m_ - bound) / kCollisionScale + row_lambda(r) / *mu_ <= 0.0;
        s.d[r] = bound;
      }
      if (inactive) {
        if (gradients) s.grad.setZero();
        return;
      }
    }
    const std::vector<PairDistance> near = collision_[t]->Near(q, false, &s.rows);
    const std::vector<const PairDistance*> at = match(near, s.rows);
    for (size_t r = 0; r < s.rows.size(); ++r) s.d[r] = at[r] ? at[r]->distance_m : kCollisionQueryRadius;
    s.q_exact = q;
    s.d_exact = s.d;
    if (!gradients) return;
    // gradients only for the rows whose residual is active (the others' are zero)
    s.grad.setZero();
    std::vector<int> active_rows, active_pairs;
    for (size_t r = 0; r < s.rows.size(); ++r)
      if ((target_m_ - s.d[r]) / kCollisionScale + row_lambda(r) / *mu_ > 0.0 && at[r]) {
        active_rows.push_back(static_cast<int>(r));
        active_pairs.push_back(s.rows[r]);
      }
    if (active_rows.empty()) return;
    const std::vector<PairDistance> with_gradients = collision_[t]->Near(q, true, &active_pairs);
    const std::vector<const PairDistance*> grad_at = match(with_gradients, active_pairs);
    for (size_t a = 0; a < active_rows.size(); ++a) {
      if (!grad_at[a]) continue;
      const int r = active_rows[a];
      for (size_t jj = 0; jj < s.params.joints.size(); ++jj) {
        const double dq = grad_at[a]->gradient[s.columns[jj]];
        for (int c = 0; c < 4; ++c)
          if (s.params.slot[jj][c] >= 0) s.grad(r, s.params.slot[jj][c]) += dq * s.weight.value[c];
      }
    }
  });
}

double CollisionFamily::MaxViolation() const {
  return samples_.empty() ? -std::numeric_limits<double>::infinity() : (target_m_ - last_d_.minCoeff()) / kCollisionScale;
}

int CollisionFamily::ForceNear() {
  const std::vector<bool> minima = NearMinima();
  int added = 0;
  for (size_t r = 0; r < minima.size(); ++r)
    if (minima[r] && !forced_[r]) {
      forced_[r] = true;
      ++added;
    }
  return added;
}

std::vector<bool> CollisionFamily::NearMinima() const {
  const int np = num_pairs(), n = static_cast<int>(samples_.size());
  std::vector<bool> keep(samples_.size() * np, false);
  for (int p = 0; p < np; ++p)
    for (int i = 0; i < n; ++i) {
      const double d = last_d_(i, p);
      if (d >= margin_m_ + kCollisionScreen) continue;
      if ((i > 0 && last_d_(i - 1, p) <= d) || (i + 1 < n && last_d_(i + 1, p) < d)) continue;
      for (int k = std::max(0, i - kCollisionMinimumSpread); k <= std::min(n - 1, i + kCollisionMinimumSpread); ++k)
        keep[static_cast<size_t>(k) * np + p] = true;
    }
  return keep;
}

void CollisionFamily::Screen(const std::vector<double>& x) {
  const int np = num_pairs();
  const std::vector<bool> minima = NearMinima();
  active_.clear();
  for (size_t i = 0; i < samples_.size(); ++i) {
    Sample& s = *samples_[i];
    s.rows.clear();
    for (int p = 0; p < np; ++p)
      if (minima[i * np + p] || lambda_[i * np + p] > 0.0 || forced_[i * np + p]) s.rows.push_back(p);
    s.d.assign(s.rows.size(), kCollisionQueryRadius);
    s.q_exact.resize(0);
    s.grad = Eigen::MatrixXd::Zero(static_cast<int>(s.rows.size()), static_cast<int>(s.params.vars.size()));
    if (!s.rows.empty()) active_.push_back(static_cast<int>(i));
  }
  Prepare(x, true);
  // one residual per row, over the unknowns of the joints that move the pair
  costs_.clear();
  cost_vars_.clear();
  row_sample_.clear();
  row_index_.clear();
  row_cols_.clear();
  const Eigen::MatrixXd& levers = collision_.front()->levers();
  for (int i : active_) {
    const Sample& s = *samples_[i];
    for (size_t r = 0; r < s.rows.size(); ++r) {
      std::vector<int> cols;
      for (size_t jj = 0; jj < s.params.joints.size(); ++jj) {
        if (levers(s.rows[r], s.columns[jj]) == 0.0) continue;
        for (int c = 0; c < 4; ++c) {
          const int slot = s.params.slot[jj][c];
          if (slot >= 0 && std::find(cols.begin(), cols.end(), slot) == cols.end()) cols.push_back(slot);
        }
      }
      if (cols.empty()) continue;
      std::vector<int> vars;
      for (int c : cols) vars.push_back(s.params.vars[c]);
      row_sample_.push_back(i);
      row_index_.push_back(static_cast<int>(r));
      row_cols_.push_back(cols);
      costs_.push_back(std::make_unique<CollisionCost>(&s, static_cast<int>(r), cols, target_m_,
                                                        &lambda_[static_cast<size_t>(i) * np + s.rows[r]], mu_));
      cost_vars_.push_back(std::move(vars));
    }
  }
}

void CollisionFamily::EvaluateRows(const std::vector<double>& x, bool gradients) {
  ParallelFor(static_cast<int>(active_.size()), static_cast<int>(collision_.size()), [&](int t, int i) {
    Sample& s = *samples_[active_[i]];
    const Eigen::VectorXd q = PoseAt(x, s.weight);
    const std::vector<PairDistance> near = collision_[t]->Near(q, gradients, &s.rows);
    // both lists are in pair order
    if (gradients) s.grad.setZero();
    for (size_t r = 0, k = 0; r < s.rows.size(); ++r) {
      while (k < near.size() && near[k].pair < s.rows[r]) ++k;
      const bool found = k < near.size() && near[k].pair == s.rows[r];
      s.d[r] = found ? near[k].distance_m : kCollisionQueryRadius;
      if (!gradients || !found) continue;
      for (size_t jj = 0; jj < s.params.joints.size(); ++jj) {
        const double dq = near[k].gradient[s.columns[jj]];
        for (int c = 0; c < 4; ++c)
          if (s.params.slot[jj][c] >= 0) s.grad(static_cast<int>(r), s.params.slot[jj][c]) += dq * s.weight.value[c];
      }
    }
    s.q_exact.resize(0);
  });
}

double CollisionFamily::RowDistance(int row) const { return samples_[row_sample_[row]]->d[row_index_[row]]; }

double CollisionFamily::RowGradient(int row, int b) const {
  return samples_[row_sample_[row]]->grad(row_index_[row], row_cols_[row][b]);
}

int CollisionFamily::ForceViolated() {
  const int np = num_pairs(), n = static_cast<int>(samples_.size());
  std::vector<bool> is_row(samples_.size() * np, false);
  for (int i : active_)
    for (int p : samples_[i]->rows) is_row[static_cast<size_t>(i) * np + p] = forced_[static_cast<size_t>(i) * np + p] = true;
  int broken = 0;
  for (int i = 0; i < n; ++i)
    for (int p = 0; p < np; ++p) {
      if (is_row[static_cast<size_t>(i) * np + p] || last_d_(i, p) >= target_m_) continue;
      ++broken;
      for (int k = std::max(0, i - kCollisionMinimumSpread); k <= std::min(n - 1, i + kCollisionMinimumSpread); ++k)
        forced_[static_cast<size_t>(k) * np + p] = true;
    }
  return broken;
}

}  // namespace odori::fit_internal
