#include "fit/detectors.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "signal/zero_crossings.h"
#include "signal/zero_phase_filter.h"
#include "spline/sample_weights.h"

namespace odori {
namespace {

int ReferenceColumn(const JointTrajectory& reference, const std::string& joint, const char* caller) {
  const int column = reference.JointIndex(joint);
  if (column < 0) {
    std::ostringstream msg;
    msg << caller << ": joint " << joint << " is not in the reference trajectory";
    throw std::invalid_argument(msg.str());
  }
  return column;
}

// merges consecutive intervals of one joint and one level that overlap or touch
std::vector<JointInterval> MergeIntervals(const std::vector<JointInterval>& intervals) {
  std::vector<JointInterval> merged;
  for (const JointInterval& interval : intervals) {
    if (!merged.empty() && interval.level == merged.back().level && interval.start_s <= merged.back().end_s) {
      merged.back().end_s = std::max(merged.back().end_s, interval.end_s);
    } else {
      merged.push_back(interval);
    }
  }
  return merged;
}

}  // namespace

std::vector<JointInterval> DetectErrors(const JointTrajectory& reference, const CubicSpline& spline,
                                        const std::vector<std::string>& joints, double threshold_rad) {
  if (!(threshold_rad > 0.0)) {
    std::ostringstream msg;
    msg << "DetectErrors: refine.error_threshold_rad = " << threshold_rad << " must be > 0";
    throw std::invalid_argument(msg.str());
  }
  // q(n) at every reference frame from precomputed basis weights
  const std::vector<SampleWeight> weights =
      ComputeSampleWeights(spline, reference.t0_s, reference.rate_hz, reference.num_samples());
  const Eigen::MatrixXd q = EvaluateSamples(spline, weights, Derivative::kValue);
  std::vector<JointInterval> intervals;
  for (const std::string& joint : joints) {
    const int column = ReferenceColumn(reference, joint, "DetectErrors");
    const int spline_column = spline.JointIndex(joint);
    if (spline_column < 0) {
      throw std::invalid_argument("DetectErrors: joint " + joint + " is not in the spline");
    }
    // thesis eq. (5.23), runs of consecutive frames over thErr
    int run_start = -1;
    for (int n = 0; n <= reference.num_samples(); ++n) {
      const bool over = n < reference.num_samples() &&
                        std::abs(reference.angles(n, column) - q(n, spline_column)) > threshold_rad;
      if (over && run_start < 0) run_start = n;
      if (!over && run_start >= 0) {
        intervals.push_back({joint, reference.time(run_start), reference.time(n - 1), 0});
        run_start = -1;
      }
    }
  }
  return intervals;
}

std::vector<JointInterval> DetectDensity(const JointTrajectory& reference, const std::vector<std::string>& joints,
                                         const DensityOptions& options) {
  if (!(options.knot_period_s > 0.0)) {
    std::ostringstream msg;
    msg << "DetectDensity: knot_period_s = " << options.knot_period_s << " must be > 0";
    throw std::invalid_argument(msg.str());
  }
  if (options.max_level < 1) {
    std::ostringstream msg;
    msg << "DetectDensity: max_level = " << options.max_level << " must be >= 1";
    throw std::invalid_argument(msg.str());
  }
  // one zero-phase low-pass for the reference's rate
  LowPassSpec spec = options.filter;
  spec.sample_rate_hz = reference.rate_hz;
  const FirFilter filter = DesignKaiserLowPass(spec);
  std::vector<JointInterval> result;
  for (const std::string& joint : joints) {
    const int column = ReferenceColumn(reference, joint, "DetectDensity");
    // velocity zero crossings of the filtered angle: the extrema (ch. 5.4)
    const Eigen::VectorXd filtered = FilterZeroPhase(filter, reference.angles.col(column));
    const std::vector<double> crossings = VelocityZeroCrossings(filtered, reference.rate_hz, reference.t0_s);
    // swings shorter than T need a finer spline
    std::vector<JointInterval> flagged;
    for (std::size_t i = 0; i + 1 < crossings.size(); ++i) {
      const double gap = crossings[i + 1] - crossings[i];
      if (!(gap < options.knot_period_s)) continue;
      int level = 1;
      while (level < options.max_level && gap < options.knot_period_s / std::pow(2.0, level)) ++level;
      flagged.push_back({joint, crossings[i], crossings[i + 1], level});
    }
    const std::vector<JointInterval> merged = MergeIntervals(flagged);
    result.insert(result.end(), merged.begin(), merged.end());
  }
  return result;
}

}  // namespace odori
