#include "fit/interpolate.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace odori {

CubicSpline InterpolateSamples(const JointTrajectory& reference) {
  const int n = reference.num_samples();
  if (n < 2)
    throw std::invalid_argument("fit: solver none needs at least 2 reference samples, got " + std::to_string(n));
  const int m = n + 2;
  Eigen::MatrixXd cp(m, reference.num_joints());
  // tridiagonal system in p_1..p_n (row i: sample i); thesis eq. (3.9) at u = 0
  // row 0:   (4 p_1 + 2 p_2) / 6 = θ_0        (p_0 = p_2)
  // row i:   (p_i + 4 p_{i+1} + p_{i+2}) / 6 = θ_i
  // row n-1: (2 p_{n-1} + 4 p_n) / 6 = θ_{n-1} (p_{n+1} = p_{n-1})
  std::vector<double> sub(n, 1.0 / 6.0), dia(n, 4.0 / 6.0), sup(n, 1.0 / 6.0);
  sup[0] = 2.0 / 6.0;
  sub[n - 1] = 2.0 / 6.0;
  std::vector<double> c(n), d(n);
  for (int j = 0; j < reference.num_joints(); ++j) {
    // Thomas algorithm (diagonally dominant: stable without pivoting)
    c[0] = sup[0] / dia[0];
    d[0] = reference.angles(0, j) / dia[0];
    for (int i = 1; i < n; ++i) {
      const double den = dia[i] - sub[i] * c[i - 1];
      c[i] = sup[i] / den;
      d[i] = (reference.angles(i, j) - sub[i] * d[i - 1]) / den;
    }
    cp(n, j) = d[n - 1];
    for (int i = n - 2; i >= 0; --i) cp(i + 1, j) = d[i] - c[i] * cp(i + 2, j);
    cp(0, j) = cp(2, j);
    cp(m - 1, j) = cp(m - 3, j);
  }
  return CubicSpline(reference.t0_s, 1.0 / reference.rate_hz, reference.joint_names, std::move(cp));
}

}  // namespace odori
