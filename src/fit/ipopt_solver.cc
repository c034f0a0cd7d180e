#include "fit/ipopt_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <IpIpoptApplication.hpp>
#include <IpIpoptCalculatedQuantities.hpp>
#include <IpIpoptData.hpp>
#include <IpOrigIpoptNLP.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <IpTNLPAdapter.hpp>

#include "fit/infeasible_report.h"
#include "fit/ipopt_stall.h"
#include "fit/problem.h"

namespace odori::fit_internal {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kInf = 1e19;         // IPOPT's default nlp_upper_bound_inf
constexpr int kMaxPasses = 12;        // screen, solve, add what broke, re-solve
constexpr int kMaxIterations = 3000;  // IPOPT iterations per pass
// IPOPT tol (scaled NLP error). Not IPOPT's 1e-8: the torque, hand and
// collision Jacobians are forward differences (about 1e-7 relative), and
// at mu = 1e-11 the dual infeasibility then wandered at 1e-5..1e-4 long
// after the objective had settled, until the line search failed
// (Infeasible_Problem_Detected). Salsa lead at every default limit,
// refine.levels=0: 1e-8 took 367 iterations in three passes, two of them
// failed; 1e-6 took 184, all three succeeded, the same objective to 1e-9.
constexpr double kTolerance = 1e-6;
// Absolute violation of the normalized constraints accepted: far below the
// margin (1e-4 by default) the targets sit inside the limits.
constexpr double kConstraintTolerance = 1e-7;
constexpr double kRatioTolerance = 1e-9;  // the certificate's peak/limit <= 1 + tol
constexpr double kRefitMuMax = 1e-3;  // mu_max of a refinement refit (SetOptions)
// A refit's acceptable point (SetOptions): this many iterates in a row at a
// scaled NLP error below kRefitAcceptableTol (its plateau: 1e-5..1e-3)
constexpr int kRefitAcceptableIter = 5;
constexpr double kRefitAcceptableTol = 1e-3;
// A refit's split rows (IpoptFit::MoveSplits): a row at kSplitHeld x its
// target holds its span, and a span peaking below kSplitLoose x target
// there is held short; worth a pass while a pass gains kSplitGain. At 1e-4
// the salsa clips at every default limit ran 1-2 passes more per refit,
// each gaining 0.001-0.025% (odori run --no-render: lead 44.9 -> 37.0 s,
// follow 58.0 -> 48.3 s at 1e-3, every level within 3.2e-4 in objective).
constexpr double kSplitHeld = 0.9999;
constexpr double kSplitLoose = 0.999;
constexpr double kSplitGain = 1e-3;

// One constraint of a pass: a span constraint (FitProblem::constraints; the
// interior velocity one once per sign, or in a refit as its two split rows,
// rows 2 and 3), a torque row of a sample, a collision
// row (CollisionFamily row order). Values are normalized by the target.
struct Constraint {
  enum Kind { kSpan, kTorque, kCollision } kind = kSpan;
  int id = 0;             // span: constraint id; torque: torque_data index; collision: row
  int row = 0;            // span interior: 0 = +, 1 = - sign; torque: index into torque_rows
  std::vector<int> cols;  // torque: columns of TorqueSampleData::jac
  std::vector<int> vars;  // Jacobian columns (unknowns), unique
  double lo = -kInf, hi = kInf;
  double u = 0.0;  // interior row of a refit: where q̇ is split (SplitVelocityRow)
};

// Warm-start key of a constraint: (kind, id, row); collision rows are
// renumbered by every screen, so theirs restart at 0.
using Key = std::tuple<int, int, int>;

// The NLP of one pass over `unknowns` (ascending indices into the layout's
// unknowns; the others hold their values in *x): the objective terms that
// read them and the constraints `constraints`, whose unknowns must all be
// among them. x, z_lower, z_upper are over every unknown of the layout.
class FitTnlp : public Ipopt::TNLP {
 public:
  FitTnlp(FitProblem& problem, CollisionFamily* collision, const std::vector<const SpanConstraintGroup*>& groups,
          std::vector<Constraint> constraints, std::vector<int> unknowns, std::vector<double>* x,
          std::vector<double>* z_lower, std::vector<double>* z_upper, std::vector<double>* lambda, bool split)
      : p_(problem),
        split_(split),
        collision_(collision),
        groups_(groups),
        cons_(std::move(constraints)),
        vars_(std::move(unknowns)),
        x_(x),
        z_lower_(z_lower),
        z_upper_(z_upper),
        lambda_(lambda),
        point_(*x) {
    local_.assign(p_.layout.num_vars, -1);
    for (size_t i = 0; i < vars_.size(); ++i) local_[vars_[i]] = static_cast<int>(i);
    auto reads_unknowns = [&](const std::vector<int>& vars) {
      return std::any_of(vars.begin(), vars.end(), [&](int v) { return local_[v] >= 0; });
    };
    for (const DataBlock& b : p_.data)
      if (reads_unknowns(b.params.vars)) data_.push_back(&b);
    for (const auto& d : p_.hand_data)
      if (reads_unknowns(d->params.vars)) hands_.push_back(d.get());
    for (const Constraint& c : cons_)
      for (int v : c.vars)
        if (local_[v] < 0) throw std::logic_error("ipopt: a constraint reads an unknown outside its pass");
    // Hessian pattern (lower triangle): the data blocks and the hand samples
    auto add_block = [&](const std::vector<int>& vars) {
      for (int a : vars)
        for (int b : vars)
          if (b <= a && local_[a] >= 0 && local_[b] >= 0) hess_index_.emplace(std::make_pair(a, b), 0);
    };
    for (const DataBlock* b : data_) add_block(b->params.vars);
    for (const HandSampleData* d : hands_) add_block(d->params.vars);
    for (const SpanConstraintGroup& g : p_.span_groups) add_block(g.params.vars);
    for (auto& [entry, index] : hess_index_) {
      index = static_cast<int>(hess_entries_.size());
      hess_entries_.push_back(entry);
    }
    // The data term (5.1) is linear in the unknowns: its Hessian 2 J^T J is
    // constant, summed once here instead of at every eval_h.
    data_hessian_.assign(hess_entries_.size(), 0.0);
    for (const DataBlock* block : data_) {
      const DataBlock& b = *block;
      const std::vector<int> index = LowerIndex(b.params.vars);
      const int nv = static_cast<int>(b.params.vars.size());
      for (size_t r = 0; r < b.rows.size(); ++r) {
        // residual r = rows[r] . p with p_c = x[vars[slot[c]]]: dr/dx sums the tied slots
        double jr[4] = {0, 0, 0, 0};
        for (int c = 0; c < 4; ++c)
          if (b.params.slot[0][c] >= 0) jr[b.params.slot[0][c]] += b.rows[r][c];
        for (int a = 0; a < nv; ++a)
          for (int c = 0; c < nv; ++c)
            if (index[a * nv + c] >= 0) data_hessian_[index[a * nv + c]] += 2.0 * jr[a] * jr[c];
      }
    }
    for (const HandSampleData* d : hands_) hand_index_.push_back(LowerIndex(d->params.vars));
    for (const Constraint& c : cons_) {
      if (c.kind == Constraint::kTorque && (torque_ids_.empty() || torque_ids_.back() != c.id))
        torque_ids_.push_back(c.id);
      nnz_jac_ += static_cast<int>(c.vars.size());
    }
    interior_index_.resize(cons_.size());
    for (size_t i = 0; i < cons_.size(); ++i) {
      const Constraint& c = cons_[i];
      if (split_ || c.kind != Constraint::kSpan || !p_.constraints[c.id].interior) continue;
      const SpanParams& sp = groups_[c.id]->params;
      interior_index_[i].assign(16, -1);
      for (int a = 0; a < 4; ++a)
        for (int e = 0; e < 4; ++e) {
          if (sp.slot[0][a] < 0 || sp.slot[0][e] < 0) continue;
          const int va = sp.vars[sp.slot[0][a]], ve = sp.vars[sp.slot[0][e]];
          if (ve <= va) interior_index_[i][4 * a + e] = hess_index_.at({va, ve});  // in the pass: checked above
        }
    }
  }

  int iterations = 0;
  double objective = 0.0;
  bool stalled = false;  // stopped at the best feasible iterate (StallWatch)
  bool kept_best = false;  // failed, and handed back its best feasible iterate
  int num_torque_samples() const { return static_cast<int>(torque_ids_.size()); }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = static_cast<Index>(vars_.size());
    m = static_cast<Index>(cons_.size());
    nnz_jac_g = nnz_jac_;
    nnz_h_lag = static_cast<Index>(hess_entries_.size());
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      const int v = vars_[i];
      const bool bounded = std::isfinite(p_.lower[v]);
      x_l[i] = bounded ? p_.AimLower(v) : -kInf;
      x_u[i] = bounded ? p_.AimUpper(v) : kInf;
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = cons_[i].lo;
      g_u[i] = cons_[i].hi;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index,
                          bool init_lambda, Number* lambda) override {
    for (Index i = 0; i < n; ++i) {
      if (init_x) x[i] = (*x_)[vars_[i]];
      if (init_z) {
        z_L[i] = (*z_lower_)[vars_[i]];
        z_U[i] = (*z_upper_)[vars_[i]];
      }
    }
    if (init_lambda) std::copy(lambda_->begin(), lambda_->end(), lambda);
    return true;
  }

  bool eval_f(Index n, const Number* x, bool new_x, Number& obj_value) override {
    Update(n, x, new_x);
    obj_value = DataObjective(nullptr);
    const double w = p_.in.options->hand.weight;
    for (HandSampleData* d : hands_) {
      p_.HandEvaluate(*d, point_, false);
      obj_value += w * (d->fk - d->target).squaredNorm();
    }
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) override {
    Update(n, x, new_x);
    std::vector<double> g(point_.size(), 0.0);  // over every unknown
    DataObjective(&g);
    const double w = p_.in.options->hand.weight;
    for (HandSampleData* d : hands_) {
      p_.HandEvaluate(*d, point_, true);
      const Eigen::VectorXd e = 2.0 * w * d->jac.transpose() * (d->fk - d->target);
      for (size_t b = 0; b < d->params.vars.size(); ++b) g[d->params.vars[b]] += e[b];
    }
    for (Index i = 0; i < n; ++i) grad_f[i] = g[vars_[i]];
    return true;
  }

  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
    Update(n, x, new_x);
    EnsureValues();
    for (Index i = 0; i < m; ++i) g[i] = Value(cons_[i], nullptr);
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) {
      Index k = 0;
      for (Index i = 0; i < m; ++i)
        for (int v : cons_[i].vars) {
          iRow[k] = i;
          jCol[k] = local_[v];
          ++k;
        }
      return true;
    }
    Update(n, x, new_x);
    EnsureJacobians();
    Index k = 0;
    std::vector<double> row;
    for (Index i = 0; i < m; ++i) {
      Value(cons_[i], &row);
      for (double r : row) values[k++] = r;
    }
    return true;
  }

  // Gauss-Newton: obj_factor x 2 J^T J of the objective's residuals (see SolveIpopt).
  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m, const Number* lambda, bool,
              Index nele_hess, Index* iRow, Index* jCol, Number* values) override {
    if (!values) {
      for (Index k = 0; k < nele_hess; ++k) {
        iRow[k] = local_[hess_entries_[k].first];
        jCol[k] = local_[hess_entries_[k].second];
      }
      return true;
    }
    Update(n, x, new_x);
    for (Index k = 0; k < nele_hess; ++k) values[k] = obj_factor * data_hessian_[k];
    const double w = p_.in.options->hand.weight;
    for (size_t h = 0; h < hands_.size(); ++h) {
      HandSampleData& d = *hands_[h];
      p_.HandEvaluate(d, point_, true);
      const Eigen::MatrixXd jtj = 2.0 * w * d.jac.transpose() * d.jac;
      const int nv = static_cast<int>(d.params.vars.size());
      for (int a = 0; a < nv; ++a)
        for (int c = 0; c < nv; ++c)
          if (hand_index_[h][a * nv + c] >= 0) values[hand_index_[h][a * nv + c]] += obj_factor * jtj(a, c);
    }
    // the interior velocity constraints' exact curvature (quadratic in p)
    for (Index i = 0; i < m; ++i) {
      const Constraint& c = cons_[i];
      if (interior_index_[i].empty() || lambda[i] == 0.0) continue;
      std::array<std::array<double, 4>, 4> hc{};
      InteriorVelocityC1(p_.constraints[c.id], PointsAt(groups_[c.id]->params, 0, point_), p_.knot_period_s,
                         c.row == 0 ? 1.0 : -1.0, nullptr, &hc);
      for (int a = 0; a < 4; ++a)
        for (int e = 0; e < 4; ++e)
          if (interior_index_[i][4 * a + e] >= 0) values[interior_index_[i][4 * a + e]] += lambda[i] * hc[a][e];
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L, const Number* z_U,
                         Index m, const Number* g, const Number* lambda, Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    // A pass that failed hands back its best feasible iterate unless it
    // ended at a better feasible point. At tol 1e-8, on the salsa lead at
    // every thesis limit (experiments/thesis/all_limits.yaml), the torque
    // pass reached 654.746 at mu 1e-11, every row met and dual infeasibility
    // 2e-5, then its line search failed and the restoration phase wandered
    // to 669.084 before IPOPT said Infeasible_Problem_Detected. At
    // kTolerance that pass succeeds; the salsa follow and the Bandai dance
    // at every default limit still end this way.
    const bool failed = status != Ipopt::SUCCESS && status != Ipopt::STOP_AT_ACCEPTABLE_POINT && !stalled;
    kept_best = failed && HandBackBestFeasible(!best_x_.empty(), Feasible(m, g), obj_value, stall_.best_objective());
    const Number* final_x = x;
    objective = obj_value;
    if (stalled || kept_best) {
      objective = stall_.best_objective();
      final_x = best_x_.data();  // the multipliers stay those of the last iterate: a warm start only
    }
    for (Index i = 0; i < n; ++i) {
      (*x_)[vars_[i]] = final_x[i];
      (*z_lower_)[vars_[i]] = z_L[i];
      (*z_upper_)[vars_[i]] = z_U[i];
    }
    lambda_->assign(lambda, lambda + m);
  }

  // Counts iterations and stops a stalled pass (StallWatch): returning false
  // ends IPOPT with User_Requested_Stop, and finalize_solution hands back the
  // best feasible iterate.
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number, Number, Number, Number, Number, Number,
                             Number, Number, Index, const Ipopt::IpoptData* data,
                             Ipopt::IpoptCalculatedQuantities* cq) override {
    iterations = iter;
    if (mode != Ipopt::RegularMode || !data || !cq) return true;
    // the iterate in the TNLP's variables (IPOPT's own vector leaves fixed ones out)
    auto* orig = dynamic_cast<Ipopt::OrigIpoptNLP*>(Ipopt::GetRawPtr(cq->GetIpoptNLP()));
    auto* adapter = orig ? dynamic_cast<Ipopt::TNLPAdapter*>(Ipopt::GetRawPtr(orig->nlp())) : nullptr;
    if (!adapter) return true;  // no iterate to keep: the pass runs on, never stopped
    // the constraint values IPOPT holds for it, in the TNLP's order
    std::vector<double> g(cons_.size());
    adapter->ResortG(*cq->unscaled_curr_c(), *cq->unscaled_curr_d(), g.data());
    const bool feasible = Feasible(static_cast<Index>(g.size()), g.data());
    switch (stall_.Observe(feasible, cq->unscaled_curr_f())) {
      case StallWatch::Step::kBest:
        best_x_.resize(vars_.size());
        adapter->ResortX(*data->curr()->x(), best_x_.data());
        return true;
      case StallWatch::Step::kStalled: stalled = !best_x_.empty(); return !stalled;
      default: return true;
    }
  }

 private:
  // Whether constraint values g meet every row to FeasibleRowTolerance.
  bool Feasible(Index m, const Number* g) const {
    for (Index i = 0; i < m; ++i) {
      const double tol = RowTolerance(cons_[i]);
      if (g[i] < cons_[i].lo - tol || g[i] > cons_[i].hi + tol) return false;
    }
    return true;
  }

  double RowTolerance(const Constraint& c) const {
    const bool quadratic = c.kind == Constraint::kSpan && p_.constraints[c.id].interior && !split_;
    return FeasibleRowTolerance(quadratic, c.hi < kInf ? c.hi : c.lo,
                                p_.in.options->limit_margin);
  }

  // Position in hess_entries_ of each lower-triangle pair (vars[a], vars[c]),
  // row-major over a, c; -1 above the diagonal or outside the pass.
  std::vector<int> LowerIndex(const std::vector<int>& vars) const {
    const int nv = static_cast<int>(vars.size());
    std::vector<int> index(nv * nv, -1);
    for (int a = 0; a < nv; ++a)
      for (int c = 0; c < nv; ++c)
        if (vars[c] <= vars[a] && local_[vars[a]] >= 0 && local_[vars[c]] >= 0)
          index[a * nv + c] = hess_index_.at({vars[a], vars[c]});
    return index;
  }

  void Update(Index n, const Number* x, bool new_x) {
    if (!new_x && point_set_) return;
    for (Index i = 0; i < n; ++i) point_[vars_[i]] = x[i];
    point_set_ = true;
    values_ready_ = jacobians_ready_ = false;
  }

  // Thesis eq. (5.1) over the pass's data blocks; its gradient over every unknown.
  double DataObjective(std::vector<double>* grad) const {
    double f = 0.0;
    for (const DataBlock* block : data_) {
      const DataBlock& b = *block;
      const std::array<double, 4> p = PointsAt(b.params, 0, point_);
      for (size_t r = 0; r < b.rows.size(); ++r) {
        const Eigen::Vector4d& l = b.rows[r];
        const double e = l[0] * p[0] + l[1] * p[1] + l[2] * p[2] + l[3] * p[3] - b.rhs[r];
        f += e * e;
        if (!grad) continue;
        for (int c = 0; c < 4; ++c)
          if (b.params.slot[0][c] >= 0) (*grad)[b.params.vars[b.params.slot[0][c]]] += 2.0 * e * l[c];
      }
    }
    return f;
  }

  // τ at the torque samples and the collision distances at point_
  void EnsureValues() {
    if (values_ready_) return;
    ParallelFor(static_cast<int>(torque_ids_.size()), p_.num_threads(), [&](int t, int i) {
      TorqueSampleData& d = *p_.torque_data[torque_ids_[i]];
      Eigen::VectorXd q, qd, qdd;
      p_.SampleState(point_, d.weight, &q, &qd, &qdd);
      d.tau = p_.dynamics[t]->Compute(q, qd, qdd);
    });
    if (collision_) collision_->EvaluateRows(point_, false);
    values_ready_ = true;
  }

  void EnsureJacobians() {
    if (jacobians_ready_) return;
    p_.LinearizeTorque(point_, torque_ids_, /*few_columns=*/true);
    if (collision_) collision_->EvaluateRows(point_, true);
    jacobians_ready_ = values_ready_ = true;
  }

  // Value of a constraint at point_, and its Jacobian row over c.vars when `jac`.
  double Value(const Constraint& c, std::vector<double>* jac) const {
    if (jac) jac->assign(c.vars.size(), 0.0);
    switch (c.kind) {
      case Constraint::kSpan: {
        const SpanConstraint& sc = p_.constraints[c.id];
        const SpanParams& sp = groups_[c.id]->params;
        const std::array<double, 4> p = PointsAt(sp, 0, point_);
        std::array<double, 4> dg{};
        double g = 0.0;
        if (sc.interior && !split_) {
          g = InteriorVelocityC1(sc, p, p_.knot_period_s, c.row == 0 ? 1.0 : -1.0, &dg);
        } else {
          // a point constraint, or a refit's split interior row, as the
          // linear k . p / target in [-1, 1]
          const std::array<double, 4> k = sc.interior ? SplitVelocityRow(c.u, p_.knot_period_s, c.row - 2)
                                                      : PointCoefficients(sc, p_.knot_period_s);
          for (int i = 0; i < 4; ++i) dg[i] = k[i] / sc.target;
          g = (k[0] * p[0] + k[1] * p[1] + k[2] * p[2] + k[3] * p[3]) / sc.target;
        }
        if (jac)
          for (int i = 0; i < 4; ++i)
            if (sp.slot[0][i] >= 0) (*jac)[sp.slot[0][i]] += dg[i];
        return g;
      }
      case Constraint::kTorque: {
        const TorqueSampleData& d = *p_.torque_data[c.id];
        const TorqueRow& row = p_.torque_rows[c.row];
        if (jac)
          for (size_t b = 0; b < c.cols.size(); ++b) (*jac)[b] = d.jac(c.row, c.cols[b]) / row.target;
        return d.tau[row.robot_index] / row.target;
      }
      case Constraint::kCollision: {
        if (jac)
          for (size_t b = 0; b < c.vars.size(); ++b)
            (*jac)[b] = collision_->RowGradient(c.id, static_cast<int>(b)) / kCollisionScale;
        return (collision_->RowDistance(c.id) - collision_->target_m()) / kCollisionScale;
      }
    }
    return 0.0;
  }

  FitProblem& p_;
  bool split_;  // interior velocity limits as split rows (IpoptFit::split_)
  CollisionFamily* collision_;
  const std::vector<const SpanConstraintGroup*>& groups_;
  std::vector<Constraint> cons_;
  std::vector<int> vars_;   // the pass's unknowns, ascending: IPOPT's variable i is vars_[i]
  std::vector<int> local_;  // every unknown's IPOPT index, -1 outside the pass
  std::vector<const DataBlock*> data_;   // the data blocks that read the pass's unknowns
  std::vector<HandSampleData*> hands_;   // the hand samples that do
  std::vector<double>*x_, *z_lower_, *z_upper_, *lambda_;
  std::vector<int> torque_ids_;  // torque samples with rows, ascending
  int nnz_jac_ = 0;
  std::vector<std::pair<int, int>> hess_entries_;
  std::map<std::pair<int, int>, int> hess_index_;
  StallWatch stall_;
  std::vector<double> best_x_;  // the pass's best feasible iterate (StallWatch)
  std::vector<double> data_hessian_;               // 2 J^T J of the data term, per hess_entries_
  std::vector<std::vector<int>> hand_index_;       // LowerIndex of each hand sample's unknowns
  std::vector<std::vector<int>> interior_index_;   // per constraint: 4 x 4 Hessian positions (interior only)
  std::vector<double> point_;  // every unknown: the pass's from IPOPT, the others from *x_
  bool point_set_ = false, values_ready_ = false, jacobians_ready_ = false;
};

const char* StatusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    default: return "IPOPT error";
  }
}

// The solve: passes of screen, IPOPT, check every sample.
class IpoptFit {
 public:
  IpoptFit(const SolverInput& input, const ProblemLayout& layout) : in_(input), p_(input, layout) {
    static const double kUnusedMu = 1.0;  // CollisionFamily's ALM penalty; the row interface does not read it
    if (in_.enforce_limits) collision_ = p_.MakeCollision(&kUnusedMu);
    group_.assign(p_.constraints.size(), nullptr);
    for (const SpanConstraintGroup& g : p_.span_groups)
      for (int id : g.ids) group_[id] = &g;
    torque_in_.assign(p_.torque_data.size() * p_.torque_rows.size(), false);
  }

  std::vector<std::string>& infeasible() { return p_.infeasible; }

  SolverOutput Run(std::vector<double> x) {
    SolverOutput out;
    const int n = p_.layout.num_vars;
    for (int v = 0; v < n; ++v)
      if (std::isfinite(p_.lower[v])) x[v] = std::clamp(x[v], p_.AimLower(v), p_.AimUpper(v));
    const std::vector<double> start = x;  // a refit's: it meets every limit
    // From a cold start the first pass leaves torque out when kinematic
    // limits exist (as the ALM's first round): they decide most of it, and
    // the start's torques come from velocities they remove.
    bool torque_pass = in_.warm_start || p_.constraints.empty();
    if (torque_pass) JoinNearTorque(x);
    // A cold fit starts at the unconstrained one, and most of its span
    // constraints stay far from their limits: they join when near (or, after
    // a pass, when broken), as torque rows do. At every default limit, level
    // 0 (`odori run --no-render --set refine.levels=0`), salsa lead 12.3 ->
    // 7.2 s, Bandai 24.5 -> 17.1 s, the RMS error within 2e-4 of itself. Not
    // in a refit, whose start is already at its limits: screened at 0.5,
    // bench/solver_bench's level-2 window took 528 iterations against 236,
    // and its refinement row spent the refit budget, 0.8% higher.
    if (!in_.warm_start) {
      span_in_.assign(p_.constraints.size(), false);
      JoinNearSpans(x);
    }
    if (collision_) {
      collision_->MeasureAll(x);
      collision_->Screen(x);
    }
    std::vector<double> z_lower(n, 0.0), z_upper(n, 0.0);
    std::map<Key, double> multipliers;
    bool warm = false, solved = false;
    double previous_objective = 0.0;
    std::string message;
    for (int pass = 1; pass <= kMaxPasses; ++pass) {
      const auto clock = std::chrono::steady_clock::now();
      const std::vector<Constraint> cons = Constraints(x);
      std::vector<int> part_of;
      const std::vector<std::vector<int>> parts = Parts(cons, &part_of);
      std::map<std::string, int> statuses;
      double objective = 0.0;
      int torque_samples = 0, pass_iterations = 0;
      solved = true;
      std::map<std::vector<int>, SolvedPart> solved_parts;
      for (size_t k = 0; k < parts.size(); ++k) {
        std::vector<Constraint> part_cons;
        std::vector<Key> keys;
        for (size_t i = 0; i < cons.size(); ++i)
          if (part_of[i] == static_cast<int>(k)) {
            part_cons.push_back(cons[i]);
            keys.push_back(KeyOf(cons[i]));
          }
        // A part the last pass solved, with the same unknowns and rows, is
        // the same NLP (no other part's unknowns reach it): it keeps its
        // point, as a fit of its joints alone would, without a warm re-solve.
        // Not with collision rows, whose keys are renumbered by every screen,
        // nor in a refit, whose split rows move after every pass.
        const bool collision_rows = std::any_of(part_cons.begin(), part_cons.end(),
                                                [](const Constraint& c) { return c.kind == Constraint::kCollision; });
        PartResult r;
        const auto last = last_parts_.find(parts[k]);
        if (!split_ && !collision_rows && last != last_parts_.end() && last->second.keys == keys &&
            last->second.result.solved) {
          r = last->second.result;
          r.iterations = 0;
        } else {
          r = SolvePart(std::move(part_cons), parts[k], warm, IterationsLeft(out), &x, &z_lower, &z_upper, &multipliers);
        }
        solved_parts[parts[k]] = {keys, r};
        pass_iterations = std::max(pass_iterations, r.iterations);
        solved = solved && r.solved;
        ++statuses[r.message];
        objective += r.objective;
        torque_samples += r.torque_samples;
      }
      last_parts_ = std::move(solved_parts);
      // The parts of a pass run side by side, so the pass counts its longest
      // part, as one IPOPT over all of them takes at least as many: every
      // part has the budget left at the start of the pass. Summed, the
      // refits of experiments/bandai/velocity_0.8_hierarchical.yaml spent
      // refine.refit_iterations at both levels and left self-collisions of
      // up to 4.5 cm to the blend.
      out.inner_iterations += pass_iterations;
      out.outer_iterations = pass;
      message = PassMessage(statuses, parts.size());
      if (trace_)
        std::fprintf(stderr, "ipopt pass %d: %zu constraints (%d torque samples) in %zu parts, %d iterations, %s, objective %.12g, %.2f s\n",
                     pass, cons.size(), torque_samples, parts.size(), pass_iterations, message.c_str(), objective,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - clock).count());
      warm = solved;
      // check every sample; what broke its target outside the problem joins
      const int added_spans = JoinNearSpans(x).broken;
      int added = added_spans;
      // split rows that held a span short of its target move to its vertex:
      // another pass after the first only while the last one still gained
      // kSplitGain (each gains less: on the refinement row's level-1 refit
      // 612.330, 612.256, 612.216, ... to 612.143 after 12 passes)
      const int loose = MoveSplits(x);
      const bool split_pass = loose > 0 && (pass == 1 || previous_objective - objective > kSplitGain * std::abs(objective));
      if (split_pass) added += loose;
      int added_torque = 0, added_collision = 0;
      previous_objective = objective;
      if (!p_.torque_rows.empty()) {
        if (!torque_pass) {
          torque_pass = true;
          added_torque = JoinNearTorque(x).joined + 1;
          added += added_torque;
        } else {
          added_torque = JoinNearTorque(x).broken;
          added += added_torque;
        }
      }
      if (collision_) {
        collision_->MeasureAll(x);
        added_collision = collision_->ForceViolated();
        added += added_collision;
        collision_->Screen(x);
      }
      if (trace_)
        std::fprintf(stderr, "ipopt pass %d adds: %d broken span rows, %d loose splits%s, %d torque, %d collision\n", pass,
                     added_spans, loose, split_pass ? "" : " (not worth a pass)", added_torque, added_collision);
      if (added == 0) break;
      const int broken = added_spans + added_torque + added_collision;
      if (RestartsAtTheRefitStart(in_.warm_start, pass, broken)) {
        if (trace_) std::fprintf(stderr, "ipopt pass %d broke %d rows: the next starts at the refit's start\n", pass, broken);
        x = start;
        warm = false;
      }
      if (pass == kMaxPasses) solved = false;
      if (BudgetSpent(out)) {
        solved = false;  // rows still to join, no iterations left
        message += ", its budget of " + std::to_string(in_.iteration_budget) + " iterations spent";
        break;
      }
    }
    out.message = "ipopt: " + message + " after " + std::to_string(out.outer_iterations) + " passes";
    Report(x, out.outer_iterations);
    out.infeasible = p_.infeasible;
    out.converged = solved && out.infeasible.empty();
    out.iteration_budget_spent = BudgetSpent(out);
    out.x = std::move(x);
    return out;
  }

 private:
  struct PartResult {
    int iterations = 0;
    bool solved = false;
    std::string message;  // IPOPT's status, or Stalled_At_Best_Feasible
    double objective = 0.0;
    int torque_samples = 0;
  };
  struct SolvedPart {
    std::vector<Key> keys;  // its constraints
    PartResult result;
  };

  // One IPOPT solve over `unknowns` with constraints `cons`, warm from the
  // multipliers of earlier passes; writes its unknowns of x, z_lower and
  // z_upper and its constraints' multipliers.
  PartResult SolvePart(std::vector<Constraint> cons, const std::vector<int>& unknowns, bool warm,
                       int max_iterations, std::vector<double>* x, std::vector<double>* z_lower,
                       std::vector<double>* z_upper, std::map<Key, double>* multipliers) {
    std::vector<double> lambda(cons.size(), 0.0);
    for (size_t i = 0; i < cons.size(); ++i)
      if (auto it = multipliers->find(KeyOf(cons[i])); it != multipliers->end()) lambda[i] = it->second;
    std::vector<Key> keys;
    bool collision_rows = false;
    for (const Constraint& c : cons) {
      keys.push_back(KeyOf(c));
      collision_rows = collision_rows || c.kind == Constraint::kCollision;
    }
    Ipopt::SmartPtr<FitTnlp> nlp =
        new FitTnlp(p_, collision_.get(), group_, std::move(cons), unknowns, x, z_lower,
                    z_upper, &lambda, split_);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    SetOptions(*app->Options(), warm, collision_rows, max_iterations);
    // no ipopt.opt from the working directory (fixed options); a file for
    // development experiments only through ODORI_IPOPT_OPTIONS
    const char* file = std::getenv("ODORI_IPOPT_OPTIONS");
    Ipopt::ApplicationReturnStatus status = app->Initialize(file ? file : "");
    if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
    PartResult r;
    r.iterations = nlp->iterations;
    const bool stalled = status == Ipopt::User_Requested_Stop && nlp->stalled;
    r.message = stalled ? "Stalled_At_Best_Feasible" : StatusName(status);
    if (nlp->kept_best) r.message += ", kept its best feasible iterate";
    r.solved = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level || stalled;
    r.objective = nlp->objective;
    r.torque_samples = nlp->num_torque_samples();
    for (size_t i = 0; i < keys.size(); ++i) (*multipliers)[keys[i]] = lambda[i];
    return r;
  }

  // The pass's NLP falls apart where no objective term or constraint ties
  // its unknowns (velocity and acceleration rows alone: one part per joint).
  // Each part is solved alone: one IPOPT over all of them takes one step
  // length and one barrier parameter for all, held back by the worst part.
  // Salsa lead looped to 60 s, velocity 0.8, cold: 176 iterations together;
  // RARM_JOINT0, LARM_JOINT2, CHEST_JOINT0 alone 36, 15, 9. A pass with
  // collision rows stays whole: every part evaluates the whole collision
  // family, and the demo's refits in parts (27-38 of them) took 173-305
  // iterations in their longest part where whole they took 20-113
  // (refinement 5.2 -> 16.3 s). Returns the parts' unknowns (ascending,
  // parts ordered by their first unknown) and in part_of each
  // constraint's part.
  std::vector<std::vector<int>> Parts(const std::vector<Constraint>& cons, std::vector<int>* part_of) const {
    const int n = p_.layout.num_vars;
    if (std::any_of(cons.begin(), cons.end(), [](const Constraint& c) { return c.kind == Constraint::kCollision; })) {
      part_of->assign(cons.size(), 0);
      std::vector<int> all(n);
      for (int v = 0; v < n; ++v) all[v] = v;
      return {all};
    }
    std::vector<int> root(n);
    for (int v = 0; v < n; ++v) root[v] = v;
    auto find = [&](int v) {
      while (root[v] != v) v = root[v] = root[root[v]];
      return v;
    };
    auto tie = [&](const std::vector<int>& vars) {
      for (size_t i = 1; i < vars.size(); ++i) {
        const int a = find(vars[0]), b = find(vars[i]);
        if (a != b) root[std::max(a, b)] = std::min(a, b);
      }
    };
    for (const DataBlock& b : p_.data) tie(b.params.vars);
    for (const auto& d : p_.hand_data) tie(d->params.vars);
    for (const Constraint& c : cons) tie(c.vars);
    std::vector<int> part(n, -1);
    std::vector<std::vector<int>> parts;
    for (int v = 0; v < n; ++v) {
      const int r = find(v);
      if (part[r] < 0) {
        part[r] = static_cast<int>(parts.size());
        parts.emplace_back();
      }
      parts[part[r]].push_back(v);
    }
    part_of->clear();
    for (const Constraint& c : cons) part_of->push_back(c.vars.empty() ? -1 : part[find(c.vars[0])]);
    return parts;
  }

  // One part: its status; several: how many parts ended how.
  static std::string PassMessage(const std::map<std::string, int>& statuses, size_t num_parts) {
    if (num_parts == 1 && statuses.size() == 1) return statuses.begin()->first;
    std::string m = std::to_string(num_parts) + " parts:";
    for (const auto& [status, count] : statuses) m += " " + std::to_string(count) + " " + status + ",";
    m.pop_back();
    return m;
  }

  // IPOPT iterations a part may take: kMaxIterations, or what is left of
  // SolverInput::iteration_budget after the passes so far
  int IterationsLeft(const SolverOutput& out) const {
    return in_.iteration_budget > 0 ? std::min(kMaxIterations, in_.iteration_budget - out.inner_iterations)
                                    : kMaxIterations;
  }

  // SolverInput::iteration_budget reached by the passes so far
  bool BudgetSpent(const SolverOutput& out) const {
    return in_.iteration_budget > 0 && out.inner_iterations >= in_.iteration_budget;
  }

  static Key KeyOf(const Constraint& c) {
    return {static_cast<int>(c.kind), c.kind == Constraint::kCollision ? -1 : c.id, c.row};
  }

  void SetOptions(Ipopt::OptionsList& o, bool warm, bool collision_rows, int max_iterations) const {
    o.SetIntegerValue("print_level", trace_log_ ? 5 : 0);
    o.SetStringValue("sb", "yes");
    o.SetStringValue("linear_solver", "mumps");
    // AMD ordering: the KKT systems are banded (B-spline supports), and on
    // them MUMPS's automatic choice factorized slower (salsa lead, velocity
    // 0.8: 1.73 -> 1.33 s, same 66 iterations; bench/solver_bench)
    o.SetIntegerValue("mumps_pivot_order", 0);
    o.SetStringValue("hessian_approximation", "exact");  // the Gauss-Newton of eval_h
    o.SetNumericValue("tol", kTolerance);
    o.SetNumericValue("constr_viol_tol", kConstraintTolerance);
    o.SetNumericValue("acceptable_constr_viol_tol", kConstraintTolerance);
    o.SetIntegerValue("max_iter", max_iterations);
    o.SetStringValue("mu_strategy", "adaptive");
    if (std::getenv("ODORI_IPOPT_DERIVATIVE_TEST")) {  // development: IPOPT's finite-difference check
      o.SetStringValue("derivative_test", "first-order");
      o.SetNumericValue("derivative_test_tol", 1e-3);
    }
    if (in_.warm_start && !warm) {
      // a refinement refit starts at a spline that meets every limit, close
      // to its optimum: pushed less far from its bounds, IPOPT stays near it
      // (level-2 window of bench/solver_bench: 140 -> 96 iterations in the
      // first pass; mu_init is not read under mu_strategy adaptive)
      o.SetNumericValue("bound_push", 1e-8);
      o.SetNumericValue("bound_frac", 1e-8);
    }
    // A refit starts next to its optimum, where IPOPT's adaptive mu (up to
    // mu_max_fact x the start's complementarity) held mu near 0.8 for 265
    // iterations and drove the objective from 662 up to 970 before it came
    // down (salsa lead at every default limit, level-1 refit: 445 iterations
    // in the first pass; with mu_max 1e-3 on every pass, through
    // ODORI_IPOPT_OPTIONS, 184, the objective settled by 60).
    if (in_.warm_start) o.SetNumericValue("mu_max", kRefitMuMax);
    // A refit pass settles (its objective flat to 1e-8) long before IPOPT's
    // tol: the dual infeasibility stays at 1e-5..1e-4 (finite-difference
    // torque and collision Jacobians, no torque curvature in the Hessian) and
    // its primal infeasibility at 1e-6..2e-5, so StallWatch alone
    // stopped it 25 stale iterates later. IPOPT's acceptable-point rule, meant
    // for such Hessians, stops it after kRefitAcceptableIter iterates that
    // are flat, near-stationary and, its rows all linear (split rows, torque,
    // collision), within FeasibleRowTolerance of their targets, hence inside
    // the limits. Salsa lead at every default limit (odori run --no-render):
    // 90.6 -> 55.6 s, each level's objective 2e-6 and 4e-5 lower than before.
    if (in_.warm_start) {
      o.SetIntegerValue("acceptable_iter", kRefitAcceptableIter);
      o.SetNumericValue("acceptable_tol", kRefitAcceptableTol);
      o.SetNumericValue("acceptable_obj_change_tol", StallWatch::kStallRelativeGain);
      o.SetNumericValue("acceptable_constr_viol_tol", FeasibleRowTolerance(false, 1.0, p_.in.options->limit_margin));
    }
    if (warm) {
      o.SetStringValue("warm_start_init_point", "yes");
      o.SetNumericValue("warm_start_bound_push", 1e-9);
      o.SetNumericValue("warm_start_bound_frac", 1e-9);
      o.SetNumericValue("warm_start_slack_bound_push", 1e-9);
      o.SetNumericValue("warm_start_slack_bound_frac", 1e-9);
      o.SetNumericValue("warm_start_mult_bound_push", 1e-9);
      o.SetNumericValue("mu_init", 1e-6);
      // A cold fit's warm pass starts next to its optimum at mu 1e-6: the
      // monotone (Fiacco-McCormick) update takes it down without the
      // adaptive strategy's extra solves per iteration (salsa lead looped
      // to 60 s, velocity 0.8 + torque 1.0, its torque pass: 3.9 -> 2.0 s,
      // the same objective to 3e-8). Not beside collision rows, whose
      // gradients jump where the closest features switch: there the salsa
      // lead's torque pass at every default limit ran out of its 3000
      // iterations (205 s) where adaptive takes 4.6 s. Nor in a refit: on
      // bench/solver_bench's refinement row the level-2 refit then spent
      // its refine.refit_iterations and ended 0.7% higher (569.245 against
      // 565.279 in 867 iterations with adaptive).
      if (!collision_rows && !in_.warm_start) o.SetStringValue("mu_strategy", "monotone");
    }
  }

  // Of the rows outside the problem, how many joined it and how many broke their target.
  struct RowJoin {
    int joined = 0;
    int broken = 0;
  };

  // Span constraints outside the problem at x (a cold fit's screen): those
  // at or above kSpanScreenRatio x target join it. Returns as JoinNearTorque.
  RowJoin JoinNearSpans(const std::vector<double>& x) {
    RowJoin join;
    if (span_in_.empty()) return join;  // all in
    for (size_t id = 0; id < p_.constraints.size(); ++id) {
      if (span_in_[id]) continue;
      const SpanConstraint& c = p_.constraints[id];
      double u = 0.0;
      const double peak = ConstraintPeak(c, PointsAt(group_[id]->params, 0, x), p_.knot_period_s, &u);
      if (peak > c.target) ++join.broken;
      if (FitProblem::SpanNearLimit(peak, c)) {
        span_in_[id] = true;
        ++join.joined;
      }
    }
    return join;
  }

  // Torque rows outside the problem at x: those at or above
  // kTorqueScreenRatio x limit join it.
  RowJoin JoinNearTorque(const std::vector<double>& x) {
    RowJoin join;
    if (p_.torque_rows.empty()) return join;
    const Eigen::MatrixXd tau = p_.AllTorques(x);
    const size_t nr = p_.torque_rows.size();
    for (size_t i = 0; i < p_.torque_data.size(); ++i)
      for (size_t r = 0; r < nr; ++r) {
        const TorqueRow& row = p_.torque_rows[r];
        const double t = tau(p_.torque_data[i]->grid_index, row.robot_index);
        if (torque_in_[i * nr + r]) continue;
        if (std::abs(t) > row.target) ++join.broken;
        if (FitProblem::TorqueNearLimit(t, row)) {
          torque_in_[i * nr + r] = true;
          ++join.joined;
        }
      }
    return join;
  }

  std::vector<Constraint> Constraints(const std::vector<double>& x) {
    std::vector<Constraint> cons;
    for (size_t id = 0; id < p_.constraints.size(); ++id) {
      if (!span_in_.empty() && !span_in_[id]) continue;
      Constraint c;
      c.kind = Constraint::kSpan;
      c.id = static_cast<int>(id);
      c.vars = group_[id]->params.vars;
      if (split_ && p_.constraints[id].interior) {
        if (split_u_.empty()) split_u_.assign(p_.constraints.size(), -1.0);
        if (split_u_[id] < 0.0) split_u_[id] = VelocityVertexU(PointsAt(group_[id]->params, 0, x));
        c.u = split_u_[id];
        c.lo = -1.0;
        c.hi = 1.0;
        c.row = 2;  // rows 2, 3: split halves 0, 1 (their own warm-start keys)
        cons.push_back(c);
        c.row = 3;
        cons.push_back(std::move(c));
        continue;
      }
      if (p_.constraints[id].interior) {
        c.hi = 0.0;  // one per sign of q̇ (InteriorVelocityC1)
        cons.push_back(c);
        c.row = 1;
      } else {
        c.lo = -1.0;
        c.hi = 1.0;
      }
      cons.push_back(std::move(c));
    }
    // torque: linearized at x for each row's unknowns (an arm's torque does not see the other arm)
    const size_t nr = p_.torque_rows.size();
    std::vector<int> ids;
    for (size_t i = 0; i < p_.torque_data.size(); ++i)
      for (size_t r = 0; r < nr; ++r)
        if (torque_in_[i * nr + r]) {
          ids.push_back(static_cast<int>(i));
          break;
        }
    if (!ids.empty()) p_.LinearizeTorque(x, ids, /*few_columns=*/true);
    for (int i : ids) {
      const TorqueSampleData& d = *p_.torque_data[i];
      for (size_t r = 0; r < nr; ++r) {
        if (!torque_in_[i * nr + r]) continue;
        Constraint c;
        c.kind = Constraint::kTorque;
        c.id = i;
        c.row = static_cast<int>(r);
        for (int b = 0; b < d.jac.cols(); ++b)
          if (d.jac(static_cast<int>(r), b) != 0.0) {
            c.cols.push_back(b);
            c.vars.push_back(d.params.vars[b]);
          }
        if (c.vars.empty()) continue;
        c.lo = -1.0;
        c.hi = 1.0;
        cons.push_back(std::move(c));
      }
    }
    if (collision_)
      for (int k = 0; k < collision_->num_rows(); ++k) {
        Constraint c;
        c.kind = Constraint::kCollision;
        c.id = k;
        c.vars = collision_->cost_vars()[k];
        c.lo = 0.0;
        cons.push_back(std::move(c));
      }
    return cons;
  }

  // Every limit at x against the limit itself (not the target): what is
  // left over goes to infeasible, one line per joint and kind.
  void Report(const std::vector<double>& x, int passes) {
    LimitWorstMap worst;
    const CubicSpline& s = p_.layout.start;
    const std::string after = " after " + std::to_string(passes) + " IPOPT passes";
    for (int v : p_.bound_vars) {
      const double out = std::max(p_.lower[v] - x[v], x[v] - p_.upper[v]);
      if (out <= kBoundTouch) continue;
      LimitWorst& w = worst[{p_.layout.var_joint[v], 0}];
      const int i0 = p_.layout.var_points[v].front();
      if (out > w.ratio)
        w = {out, x[v], x[v] < p_.lower[v] ? p_.lower[v] : p_.upper[v],
             s.t0_s() + std::clamp(i0 - 1, 0, s.num_spans()) * p_.knot_period_s};
    }
    for (size_t id = 0; id < p_.constraints.size(); ++id) {
      const SpanConstraint& c = p_.constraints[id];
      double u = 0.0;
      const double peak = ConstraintPeak(c, PointsAt(group_[id]->params, 0, x), p_.knot_period_s, &u);
      const double ratio = peak / c.limit;
      if (ratio <= 1.0 + kRatioTolerance) continue;
      LimitWorst& w = worst[{c.joint, c.order}];
      if (ratio > w.ratio) w = {ratio, peak, c.limit, s.t0_s() + (c.span + u) * p_.knot_period_s};
    }
    if (!p_.torque_rows.empty()) {
      const Eigen::MatrixXd tau = p_.AllTorques(x);
      for (size_t g = 0; g < p_.grid.size(); ++g) {
        if (p_.torque_of_grid[g] < 0) continue;
        for (const TorqueRow& row : p_.torque_rows) {
          const double t = std::abs(tau(static_cast<int>(g), row.robot_index));
          const double ratio = t / row.limit;
          if (ratio <= 1.0 + kRatioTolerance) continue;
          LimitWorst& w = worst[{row.spline_joint, 3}];
          if (ratio > w.ratio)
            w = {ratio, t, row.limit, s.t0_s() + (p_.grid[g].span + p_.grid[g].u) * p_.knot_period_s};
        }
      }
    }
    std::map<int, CollisionFamily::Worst> below;
    if (collision_) {
      collision_->MeasureAll(x);
      double complementarity = 0.0;
      collision_->Measure(false, &complementarity, &below);
    }
    AppendInfeasible(s, worst, collision_.get(), below, after, &p_.infeasible);
  }

  const SolverInput& in_;
  FitProblem p_;
  std::unique_ptr<CollisionFamily> collision_;
  std::vector<const SpanConstraintGroup*> group_;  // span constraint id -> its group
  std::map<std::vector<int>, SolvedPart> last_parts_;  // the last pass's parts, by their unknowns
  std::vector<bool> span_in_;    // p_.constraints: in the problem (empty: all, a refit)
  // A refit states the interior velocity limits as split rows
  // (SplitVelocityRow): linear, and met by its start, which sits on its
  // limits. The exact quadratic row (InteriorVelocityC1) is where IPOPT
  // spent its iterations: bench/solver_bench's refinement row took 721
  // iterations (86-106 s) with it, 143 (30 s) with these, 0.05% higher in
  // objective (565.546 against 565.279), RMS 0.11225 against 0.11223 rad.
  // A cold fit keeps the exact row: from the unconstrained start the
  // split points chase the vertices and stall above the optimum (README,
  // "Six more attacks").
  const bool split_ = in_.warm_start;
  std::vector<double> split_u_;  // p_.constraints: an interior row's split u (-1: none yet)

  // Moves every split interior row to its span's vertex at x; returns how
  // many held their span's peak below kSplitLoose x target (they cost the
  // fit: the vertex moved away from the split).
  int MoveSplits(const std::vector<double>& x) {
    if (split_u_.empty()) return 0;
    int loose = 0;
    for (size_t id = 0; id < p_.constraints.size(); ++id) {
      if (split_u_[id] < 0.0) continue;
      const SpanConstraint& c = p_.constraints[id];
      const std::array<double, 4> p = PointsAt(group_[id]->params, 0, x);
      double held = 0.0;
      for (int row = 0; row < 2; ++row) {
        const std::array<double, 4> k = SplitVelocityRow(split_u_[id], p_.knot_period_s, row);
        held = std::max(held, std::abs(k[0] * p[0] + k[1] * p[1] + k[2] * p[2] + k[3] * p[3]) / c.target);
      }
      double u = 0.0;
      const double peak = ConstraintPeak(c, p, p_.knot_period_s, &u) / c.target;
      if (held > kSplitHeld && peak < kSplitLoose) ++loose;
      split_u_[id] = VelocityVertexU(p);
    }
    return loose;
  }
  std::vector<bool> torque_in_;                    // torque_data x torque_rows: in the problem
  // development: one line per pass on stderr; "2": and IPOPT's log
  bool trace_ = std::getenv("ODORI_IPOPT_TRACE") != nullptr;
  bool trace_log_ = trace_ && std::string(std::getenv("ODORI_IPOPT_TRACE")) == "2";
};

}  // namespace

// Hessian of the Lagrangian: Gauss-Newton for the objective, obj_factor x
// 2 J^T J of its residuals, plus the exact curvature of the interior velocity
// constraints (InteriorVelocityC1, a quadratic in p; a refit's split rows
// are linear); the rest of the
// constraint curvature is left out. The data term (5.1) is linear in the
// unknowns, so for it this is the exact Hessian; the velocity and
// acceleration point constraints are linear. Left out: τ(x) (its second
// derivatives would be finite differences of finite differences, a dozen
// inverse dynamics per sample and unknown), the collision distances and the
// hand term's FK curvature. Measured on the 14 s salsa lead (velocity 0.8,
// bench/solver_bench): without the interior constraints' curvature IPOPT
// stalled (3000 iterations, dual infeasibility 1-300, not converged); with
// it 66 iterations, 1.8 s; limited-memory (L-BFGS) reached the same
// objective in 247 iterations, 16 s (with torque 1.0: 395 iterations, 26 s,
// against 86 iterations, 2.8 s).
SolverOutput SolveIpopt(const SolverInput& input, const ProblemLayout& layout, std::vector<double> x0) {
  return SolveFromStart<IpoptFit>(input, layout, std::move(x0));
}

}  // namespace odori::fit_internal
