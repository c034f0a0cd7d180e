#include "fit/refine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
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

// the limits of `before` that hold and are broken in `after`
std::string BrokenLimits(const Certificate& before, const Certificate& after) {
  std::ostringstream out;
  out << std::setprecision(9);
  for (std::size_t j = 0; j < after.joints.size() && j < before.joints.size(); ++j) {
    const JointCertificate& a = after.joints[j];
    const JointCertificate& b = before.joints[j];
    const struct {
      const char* name;
      const LimitCheck& before;
      const LimitCheck& after;
    } checks[] = {{"angle", b.angle, a.angle},
                  {"velocity", b.velocity, a.velocity},
                  {"acceleration", b.acceleration, a.acceleration},
                  {"torque", b.torque, a.torque}};
    for (const auto& c : checks) {
      if (c.before.met && !c.after.met) {
        out << (out.tellp() > 0 ? "; " : "") << a.joint << " " << c.name << " " << c.after.ratio << "x limit at t="
            << c.after.time_s << " s";
      }
    }
  }
  return out.str();
}

}  // namespace

double FeasibleBlendStep(const CubicSpline& base, const Certificate& base_certificate, const CubicSpline& refit,
                         const RobotModel& robot, InverseDynamics& dynamics, const LimitOptions& limits,
                         double rate_hz, CubicSpline* blend, Certificate* blend_certificate) {
  constexpr int kBisectionSteps = 12;  // step resolution 2^-12
  double feasible = 0.0, infeasible = 1.0;
  *blend = base;
  *blend_certificate = base_certificate;
  for (int step = 0; step < kBisectionSteps; ++step) {
    const double alpha = 0.5 * (feasible + infeasible);
    CubicSpline candidate = base;
    candidate.mutable_control_points() =
        base.control_points() + alpha * (refit.control_points() - base.control_points());
    Certificate certificate = CertifySpline(candidate, robot, dynamics, limits, rate_hz);
    if (BrokenLimits(base_certificate, certificate).empty()) {
      feasible = alpha;
      *blend = std::move(candidate);
      *blend_certificate = std::move(certificate);
    } else {
      infeasible = alpha;
    }
  }
  return feasible;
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

    // local re-optimization; the fit enforces every limit on every touched span
    FitResult refined = FitTrajectory(reference, hands, robot, dynamics, options, &start);
    Errors(reference, refined.spline, joints, &record.rms_error_after_rad, &record.max_error_after_rad);

    // keep it only when no limit is lost and the error did not rise; a refit
    // that broke a limit is blended back towards the (certified) subdivided
    // base as far as needed, since the ALM can end a hair over a limit
    std::string broken = BrokenLimits(current.certificate, refined.certificate);
    if (!broken.empty()) {
      CubicSpline blend;
      Certificate blend_certificate;
      const double alpha = FeasibleBlendStep(start.spline, current.certificate, refined.spline, robot, dynamics,
                                             options.limits, reference.rate_hz, &blend, &blend_certificate);
      if (alpha > 0.0) {
        std::ostringstream msg;
        msg << "refit broke " << broken << "; blended back to step " << alpha << " towards it";
        record.note = msg.str();
        refined.spline = std::move(blend);
        refined.certificate = std::move(blend_certificate);
        refined.infeasible = current.infeasible;
        Errors(reference, refined.spline, joints, &record.rms_error_after_rad, &record.max_error_after_rad);
        refined.stats.rms_error_rad = record.rms_error_after_rad;
        refined.stats.max_error_rad = record.max_error_after_rad;
        broken.clear();
      }
    }
    if (!broken.empty()) {
      record.accepted = false;
      record.note = "rejected: broke " + broken;
    } else if (record.rms_error_after_rad > record.rms_error_before_rad) {
      record.accepted = false;
      std::ostringstream msg;
      msg << "rejected: RMS error rose from " << record.rms_error_before_rad << " to " << record.rms_error_after_rad
          << " rad";
      record.note = msg.str();
    }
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
  }
  return result;
}

}  // namespace odori
