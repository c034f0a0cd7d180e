#include "fit/refine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "spline/subdivide.h"

namespace odori {
namespace {

constexpr int kTiedGroup = 3;  // first and last three control points are tied (thesis 5.1)

struct PointRange {
  int first = 0, last = -1;
  bool error = false, density = false;
};

// control points whose support overlaps [start_s, end_s]
PointRange RangeOfInterval(const JointInterval& interval, const CubicSpline& fine) {
  const double t = fine.knot_period_s();
  const int spans = fine.num_spans();
  auto span_of = [&](double time) {
    const double s = std::floor((time - fine.t0_s()) / t);
    return static_cast<int>(std::clamp(s, 0.0, static_cast<double>(spans - 1)));
  };
  PointRange range;
  range.first = span_of(interval.start_s);
  range.last = span_of(interval.end_s) + 3;
  return range;
}

// widens to min_points (both sides alternately) and over the tied groups
void Widen(PointRange* r, int min_points, int num_points) {
  bool left = true;
  while (r->last - r->first + 1 < min_points && (r->first > 0 || r->last < num_points - 1)) {
    if ((left && r->first > 0) || r->last >= num_points - 1) {
      --r->first;
    } else {
      ++r->last;
    }
    left = !left;
  }
  if (r->first < kTiedGroup) r->first = 0;
  if (r->last > num_points - 1 - kTiedGroup) r->last = num_points - 1;
}

// RMS and max of q - θ over `joints` into the level record's fields
void Errors(const JointTrajectory& reference, const CubicSpline& spline, const std::vector<std::string>& joints,
            double* rms, double* max) {
  const TrackingErrors errors = MeasureTrackingErrors(reference, spline, joints);
  *rms = errors.rms_rad;
  *max = errors.max_rad;
}

}  // namespace

std::vector<LostLimit> LostLimits(const Certificate& before, const Certificate& after) {
  std::vector<LostLimit> lost;
  for (std::size_t j = 0; j < after.joints.size() && j < before.joints.size(); ++j) {
    const JointCertificate& a = after.joints[j];
    const JointCertificate& b = before.joints[j];
    const struct {
      LimitKind kind;
      const LimitCheck& before;
      const LimitCheck& after;
    } checks[] = {{LimitKind::kAngle, b.angle, a.angle},
                  {LimitKind::kVelocity, b.velocity, a.velocity},
                  {LimitKind::kAcceleration, b.acceleration, a.acceleration},
                  {LimitKind::kTorque, b.torque, a.torque}};
    for (const auto& c : checks) {
      if (c.before.met ? c.after.met : c.after.peak <= c.before.peak) continue;
      lost.push_back({a.joint, c.kind, c.after.ratio, c.after.time_s,
                      c.before.met ? std::nullopt : std::optional<double>(c.before.ratio)});
    }
  }
  // self-collision, pair by pair (a pair absent from `before` was farther
  // than the certificate's query radius, so met)
  for (const PairCheck& a : after.collision.pairs) {
    const auto b = std::find_if(before.collision.pairs.begin(), before.collision.pairs.end(),
                                [&](const PairCheck& p) { return p.pair == a.pair; });
    const bool before_met = b == before.collision.pairs.end() || b->met;
    if (before_met ? a.met : a.min_distance_m >= b->min_distance_m) continue;
    lost.push_back({a.pair, LimitKind::kCollision, a.min_distance_m, a.time_s,
                    before_met ? std::nullopt : std::optional<double>(b->min_distance_m)});
  }
  return lost;
}

std::string LostLimitsText(const std::vector<LostLimit>& lost) {
  std::ostringstream out;
  out << std::setprecision(9);
  for (const LostLimit& l : lost) {
    out << (out.tellp() > 0 ? "; " : "");
    const bool pair = l.kind == LimitKind::kCollision;
    if (pair) {
      out << "self-collision " << l.subject << " " << l.value << " m at t=" << l.time_s << " s";
    } else {
      out << l.subject << " " << LimitKindName(l.kind) << " " << l.value << "x limit at t=" << l.time_s << " s";
    }
    if (l.was) out << " (was " << *l.was << (pair ? " m)" : "x)");
  }
  return out.str();
}

namespace {

// The certificate of spans first_span..last_span of `spline` alone, every
// joint: a spline of just their control points, whose 200 Hz torque grid is
// the whole spline's where the span boundaries fall on it; self-collision
// only for the pairs `moved_joint` moves (the blend moves one joint at a time).
Certificate SpanCertificate(const CubicSpline& spline, int first_span, int last_span, const RobotModel& robot,
                            InverseDynamics& dynamics, const LimitOptions& limits, double rate_hz,
                            const std::string& moved_joint) {
  const CubicSpline part(spline.t0_s() + first_span * spline.knot_period_s(), spline.knot_period_s(),
                         spline.joint_names(), spline.control_points().middleRows(first_span, last_span - first_span + 4));
  // the collision check only when it is a limit: the blend certifies pieces thousands of times
  return CertifySpline(part, robot, dynamics, limits, rate_hz, limits.collision_margin_m.has_value(), moved_joint);
}

bool OnGrid(double samples) { return std::abs(samples - std::round(samples)) < 1e-9 * std::max(1.0, samples); }

// Splits each window into pieces of at least `min_points` control points,
// and at least the tied group, so a piece never splits one.
std::vector<RefineWindow> Pieces(const std::vector<RefineWindow>& windows, int min_points) {
  std::vector<RefineWindow> pieces;
  for (const RefineWindow& w : windows) {
    const int n = std::max(1, w.free_control_points / std::max(kTiedGroup, min_points));
    for (int c = 0; c < n; ++c) {
      RefineWindow piece = w;
      piece.first_control_point = w.first_control_point + w.free_control_points * c / n;
      piece.last_control_point = w.first_control_point + w.free_control_points * (c + 1) / n - 1;
      piece.free_control_points = piece.last_control_point - piece.first_control_point + 1;
      pieces.push_back(piece);
    }
  }
  return pieces;
}

}  // namespace

CubicSpline BlendPieces(const CubicSpline& base, const CubicSpline& refit, const std::vector<RefineWindow>& windows,
                        int min_piece_points, const RobotModel& robot, InverseDynamics& dynamics,
                        const LimitOptions& limits, double rate_hz, std::vector<double>* steps) {
  constexpr int kBisectionSteps = 12;  // step resolution 2^-12 of what is left
  // Later passes retry the pieces held back, once the pieces after them have
  // moved (torque couples the joints): on the salsa clips the second and
  // third lowered the level-2 RMS by 1-2%, later ones by under 0.5%.
  constexpr int kMaxPasses = 3;
  CubicSpline blend = base;
  const std::vector<RefineWindow> pieces = Pieces(windows, min_piece_points);
  steps->assign(pieces.size(), 0.0);
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    bool moved = false;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const RefineWindow& piece = pieces[p];
      if ((*steps)[p] == 1.0) continue;
      const int j = base.JointIndex(piece.joint);
      // spans the piece's control points touch (span k uses p_k..p_k+3)
      int first_span = std::max(0, piece.first_control_point - 3);
      // the sub-spline's torque grid must be the whole one's: start on it
      while (first_span > 0 && !OnGrid(first_span * base.knot_period_s() * rate_hz)) --first_span;
      const int last_span = std::min(base.num_spans() - 1, piece.last_control_point);
      const Certificate before =
          SpanCertificate(blend, first_span, last_span, robot, dynamics, limits, rate_hz, piece.joint);
      const auto from = base.control_points().block(piece.first_control_point, j, piece.free_control_points, 1);
      const auto to = refit.control_points().block(piece.first_control_point, j, piece.free_control_points, 1);
      // this piece of the blend at step alpha, kept if it keeps the limits
      auto points = blend.mutable_control_points().block(piece.first_control_point, j, piece.free_control_points, 1);
      auto try_step = [&](double alpha) {
        const Eigen::VectorXd held = points;
        points = from + alpha * (to - from);
        if (LostLimits(before,
                       SpanCertificate(blend, first_span, last_span, robot, dynamics, limits, rate_hz, piece.joint))
                .empty())
          return true;
        points = held;
        return false;
      };
      double feasible = (*steps)[p];
      if (try_step(1.0)) {
        feasible = 1.0;
      } else {
        double infeasible = 1.0;
        for (int step = 0; step < kBisectionSteps; ++step) {
          const double alpha = 0.5 * (feasible + infeasible);
          (try_step(alpha) ? feasible : infeasible) = alpha;
        }
      }
      moved |= feasible > (*steps)[p];
      (*steps)[p] = feasible;
    }
    if (!moved) break;
  }
  return blend;
}

std::vector<RefineWindow> MapWindows(const std::vector<JointInterval>& errors,
                                     const std::vector<JointInterval>& density, const CubicSpline& fine,
                                     int min_window_control_points) {
  const int m = fine.num_control_points();
  std::vector<RefineWindow> windows;
  for (int j = 0; j < fine.num_joints(); ++j) {
    const std::string& joint = fine.joint_names()[j];
    // the flagged intervals of this joint as control point ranges
    std::vector<PointRange> ranges;
    for (const JointInterval& interval : errors) {
      if (interval.joint != joint) continue;
      PointRange r = RangeOfInterval(interval, fine);
      r.error = true;
      ranges.push_back(r);
    }
    for (const JointInterval& interval : density) {
      if (interval.joint != joint) continue;
      PointRange r = RangeOfInterval(interval, fine);
      r.density = true;
      ranges.push_back(r);
    }
    for (PointRange& r : ranges) Widen(&r, min_window_control_points, m);
    // merge overlapping or adjacent ranges
    std::sort(ranges.begin(), ranges.end(), [](const PointRange& a, const PointRange& b) { return a.first < b.first; });
    std::vector<PointRange> merged;
    for (const PointRange& r : ranges) {
      if (!merged.empty() && r.first <= merged.back().last + 1) {
        merged.back().last = std::max(merged.back().last, r.last);
        merged.back().error |= r.error;
        merged.back().density |= r.density;
      } else {
        merged.push_back(r);
      }
    }
    for (const PointRange& r : merged) {
      RefineWindow w;
      w.joint = joint;
      w.first_control_point = r.first;
      w.last_control_point = r.last;
      w.free_control_points = r.last - r.first + 1;
      w.start_s = std::max(fine.t0_s(), fine.t0_s() + (r.first - 3) * fine.knot_period_s());
      w.end_s = std::min(fine.end_time_s(), fine.t0_s() + (r.last + 1) * fine.knot_period_s());
      w.cause = r.error && r.density ? "error+density" : r.error ? "error" : "density";
      windows.push_back(w);
    }
  }
  return windows;
}

SolverKind RefitSolverFor(const FitOptions& options, RefineOptions::RefitSolver refit) {
  if (options.solver != SolverKind::kAlm && options.solver != SolverKind::kIpopt) return options.solver;
  switch (refit) {
    case RefineOptions::RefitSolver::kAlm:
      return SolverKind::kAlm;
    case RefineOptions::RefitSolver::kIpopt:
      return SolverKind::kIpopt;
    case RefineOptions::RefitSolver::kAuto:
      break;
  }
  return options.solver;  // the winner of each case (RefineOptions::RefitSolver)
}

RefineResult Refine(const JointTrajectory& reference, const HandTargets* hands, const RobotModel& robot,
                    InverseDynamics& dynamics, const FitOptions& options, const RefineOptions& refine,
                    const FitResult& base) {
  if (refine.levels < 0) {
    throw std::invalid_argument("refine.levels = " + std::to_string(refine.levels) + " must be >= 0");
  }
  if (!(refine.error_threshold_rad > 0.0)) {
    std::ostringstream msg;
    msg << "refine.error_threshold_rad = " << refine.error_threshold_rad << " must be > 0";
    throw std::invalid_argument(msg.str());
  }
  if (refine.min_window_control_points < 1) {
    throw std::invalid_argument("refine.min_window_control_points = " +
                                std::to_string(refine.min_window_control_points) + " must be >= 1");
  }
  if (refine.refit_iterations < 1) {
    throw std::invalid_argument("refine.refit_iterations = " + std::to_string(refine.refit_iterations) +
                                " must be >= 1");
  }
  RefineResult result;
  result.fit = base;
  if (refine.levels == 0 || options.solver == SolverKind::kNone) return result;
  const std::vector<std::string> joints = OptimizedJoints(reference, options);

  // density intervals once, from the raw reference at the base period (ch. 5.4)
  std::vector<JointInterval> density;
  if (refine.density) {
    DensityOptions density_options;
    density_options.knot_period_s = base.spline.knot_period_s();
    density_options.max_level = refine.levels;
    density = DetectDensity(reference, joints, density_options);
  }

  for (int level = 1; level <= refine.levels; ++level) {
    const auto clock_start = std::chrono::steady_clock::now();
    const FitResult& current = result.fit;
    // flag: the error detector on the current spline, density of this level and finer
    const std::vector<JointInterval> errors =
        DetectErrors(reference, current.spline, joints, refine.error_threshold_rad);
    std::vector<JointInterval> dense;
    for (const JointInterval& interval : density) {
      if (interval.level >= level) dense.push_back(interval);
    }
    if (errors.empty() && dense.empty()) break;

    // exact subdivision (eq. 5.27), then free only the flagged windows
    FitStart start;
    start.spline = Subdivide(current.spline);
    start.ipopt_iterations = refine.refit_iterations;
    RefineLevel record;
    record.level = level;
    record.knot_period_s = start.spline.knot_period_s();
    record.windows = MapWindows(errors, dense, start.spline, refine.min_window_control_points);
    start.free = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(start.spline.num_control_points(),
                                                                            start.spline.num_joints(), false);
    for (const RefineWindow& w : record.windows) {
      const int j = start.spline.JointIndex(w.joint);
      start.free.block(w.first_control_point, j, w.free_control_points, 1).setConstant(true);
      record.free_control_points += w.free_control_points;
    }
    Errors(reference, start.spline, joints, &record.rms_error_before_rad, &record.max_error_before_rad);

    // local re-optimization. The alm solver's refit with torque did not
    // converge at T/4 (salsa lead: 300 s, penalty at 1e10, still 30% over),
    // because q̈, so τ, grows like 1/T^2; ipopt's does (bench/solver_bench
    // level2_window). So an alm refit holds the kinematic limits (angle,
    // velocity, acceleration) alone and torque comes back by blending; an
    // ipopt refit optimizes torque (RefineOptions::refit_solver). The
    // thesis solver keeps its own torque projection (ch. 5.2).
    FitOptions kinematic = options;
    kinematic.solver = RefitSolverFor(options, refine.refit_solver);
    if (kinematic.solver == SolverKind::kAlm) kinematic.limits.torque_scale.reset();
    FitResult refined = FitTrajectory(reference, hands, robot, dynamics, kinematic, &start);
    refined.certificate = CertifySpline(refined.spline, robot, dynamics, options.limits, reference.rate_hz);
    refined.infeasible = current.infeasible;  // what the level's start could not meet; no refit adds to it
    Errors(reference, refined.spline, joints, &record.rms_error_after_rad, &record.max_error_after_rad);

    // keep it only when no limit is lost and the error did not rise; a refit
    // that broke a limit (torque, or a hair over a kinematic limit, where the
    // ALM ends) is blended back towards the certified subdivided base piece by
    // piece, as far as each piece's spans keep every limit
    std::vector<LostLimit> broken = LostLimits(current.certificate, refined.certificate);
    bool kept_nothing = false;  // every piece blended back to the start
    if (!broken.empty()) {
      std::vector<double> steps;
      CubicSpline blend = BlendPieces(start.spline, refined.spline, record.windows, refine.min_window_control_points,
                                      robot, dynamics, options.limits, reference.rate_hz, &steps);
      Certificate blend_certificate = CertifySpline(blend, robot, dynamics, options.limits, reference.rate_hz);
      std::vector<LostLimit> still = LostLimits(current.certificate, blend_certificate);
      const long whole = std::count(steps.begin(), steps.end(), 1.0);
      const long kept = std::count(steps.begin(), steps.end(), 0.0);
      std::ostringstream msg;
      msg << "refit broke " << LostLimitsText(broken) << "; blended back piece by piece: " << whole << " of " << steps.size()
          << " pieces whole, " << steps.size() - whole - kept << " partly, " << kept << " not at all";
      record.note = msg.str();
      if (still.empty()) {
        refined.spline = std::move(blend);
        refined.certificate = std::move(blend_certificate);
        Errors(reference, refined.spline, joints, &record.rms_error_after_rad, &record.max_error_after_rad);
        refined.stats.rms_error_rad = record.rms_error_after_rad;
        refined.stats.max_error_rad = record.max_error_after_rad;
      }
      broken = std::move(still);
      kept_nothing = kept == static_cast<long>(steps.size());
    }
    if (!broken.empty()) {
      record.accepted = false;
      record.note = "rejected: broke " + LostLimitsText(broken);
    } else if (kept_nothing) {
      record.accepted = false;
      record.note = "rejected: " + record.note;
    } else if (record.rms_error_after_rad > record.rms_error_before_rad) {
      record.accepted = false;
      std::ostringstream msg;
      msg << "rejected: RMS error rose from " << record.rms_error_before_rad << " to " << record.rms_error_after_rad
          << " rad";
      record.note = msg.str();
    }
    if (refined.stats.iteration_budget_spent)
      record.note += std::string(record.note.empty() ? "" : "; ") + "its refit stopped at refine.refit_iterations = " +
                     std::to_string(refine.refit_iterations);
    if (record.accepted) {
      result.fit = std::move(refined);
    } else {
      // the subdivided spline is the same curve: re-certify at the finer period
      FitResult same = current;
      same.spline = start.spline;
      same.certificate = CertifySpline(same.spline, robot, dynamics, options.limits, reference.rate_hz);
      result.fit = std::move(same);
      record.rms_error_after_rad = record.rms_error_before_rad;
      record.max_error_after_rad = record.max_error_before_rad;
    }
    record.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
    result.levels.push_back(record);
    result.level_fits.push_back(result.fit);
  }
  return result;
}

}  // namespace odori
