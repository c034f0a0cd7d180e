#include "motion/resample.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace odori {
namespace {
constexpr double kTimeTolerance = 1e-9;  // [s]
}  // namespace

int ResampledCount(int num_source, double source_dt, double t_start, double rate_hz) {
  if (num_source < 1) return 0;
  const double span = (num_source - 1) * source_dt - t_start;
  if (span < -kTimeTolerance) return 0;
  const double count = std::floor(std::max(0.0, span) * rate_hz + kTimeTolerance * rate_hz) + 1;
  // the callers' input limits (24 h, <= 1 kHz) keep this far below; a cast of
  // a larger double would be undefined
  if (!(count < static_cast<double>(std::numeric_limits<int>::max())))
    throw std::invalid_argument("ResampledCount: " + std::to_string(count) + " samples do not fit an int");
  return static_cast<int>(count);
}

Eigen::MatrixXd ResampleCatmullRom(const Eigen::MatrixXd& samples, double source_dt, double t_start,
                                   double rate_hz, int num_out) {
  assert(samples.rows() >= 1 && source_dt > 0 && rate_hz > 0);
  const int n = static_cast<int>(samples.rows());
  Eigen::MatrixXd out(num_out, samples.cols());
  if (n == 1) {
    for (int i = 0; i < num_out; ++i) out.row(i) = samples.row(0);
    return out;
  }
  // tangents in units of value per source frame
  Eigen::MatrixXd tangent(n, samples.cols());
  tangent.row(0) = samples.row(1) - samples.row(0);
  tangent.row(n - 1) = samples.row(n - 1) - samples.row(n - 2);
  for (int k = 1; k < n - 1; ++k) tangent.row(k) = 0.5 * (samples.row(k + 1) - samples.row(k - 1));

  for (int i = 0; i < num_out; ++i) {
    // source frame index and local parameter u in [0, 1]
    const double s = std::clamp((t_start + i / rate_hz) / source_dt, 0.0, static_cast<double>(n - 1));
    const int k = std::min(static_cast<int>(std::floor(s)), n - 2);
    const double u = s - k;
    const double u2 = u * u, u3 = u2 * u;
    // cubic Hermite basis
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    out.row(i) =
        h00 * samples.row(k) + h10 * tangent.row(k) + h01 * samples.row(k + 1) + h11 * tangent.row(k + 1);
  }
  return out;
}

}  // namespace odori
