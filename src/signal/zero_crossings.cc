#include "signal/zero_crossings.h"

namespace odori {

Eigen::VectorXd CentralDifference(const Eigen::VectorXd& y, double sample_rate_hz) {
  const Eigen::Index length = y.size();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(length);
  if (length < 2) return v;
  // one-sided at the ends, central inside
  v(0) = (y(1) - y(0)) * sample_rate_hz;
  v(length - 1) = (y(length - 1) - y(length - 2)) * sample_rate_hz;
  for (Eigen::Index n = 1; n + 1 < length; ++n) v(n) = 0.5 * (y(n + 1) - y(n - 1)) * sample_rate_hz;
  return v;
}

std::vector<double> VelocityZeroCrossings(const Eigen::VectorXd& y, double sample_rate_hz, double t0_s) {
  const Eigen::VectorXd v = CentralDifference(y, sample_rate_hz);
  std::vector<double> crossings;
  // walk the nonzero samples; a sign change between two of them is a crossing
  Eigen::Index prev = -1;
  for (Eigen::Index n = 0; n < v.size(); ++n) {
    if (v(n) == 0.0) continue;
    if (prev >= 0 && (v(prev) > 0.0) != (v(n) > 0.0)) {
      // linear interpolation between the last sample before and the first after
      const double frac = v(prev) / (v(prev) - v(n));
      crossings.push_back(t0_s + (prev + frac * (n - prev)) / sample_rate_hz);
    }
    prev = n;
  }
  return crossings;
}

}  // namespace odori
