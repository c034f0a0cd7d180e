#include "spline/subdivide.h"

#include <algorithm>
#include <utility>

namespace odori {

CubicSpline Subdivide(const CubicSpline& spline) {
  const Eigen::MatrixXd& p = spline.control_points();
  const int m = spline.num_control_points();
  Eigen::MatrixXd hp(2 * m - 3, spline.num_joints());
  // thesis eq. (5.27): hp_l = sum_i h_{l+3-2i} p_i, h = 1/8 {1, 4, 6, 4, 1}
  for (int a = 1; a < m; ++a) {
    // even l = 2a - 2: the two-point rule (h_3, h_1) = (p_{a-1} + p_a) / 2
    hp.row(2 * a - 2) = p.row(a - 1) + 0.5 * (p.row(a) - p.row(a - 1));
    // odd l = 2a - 1: the three-point rule (h_4, h_2, h_0) = (p_{a-1} + 6 p_a + p_{a+1}) / 8,
    // in differences so equal points (the tied ends) stay bit-identical
    if (a + 1 < m) {
      hp.row(2 * a - 1) = p.row(a) + 0.125 * ((p.row(a - 1) - p.row(a)) + (p.row(a + 1) - p.row(a)));
    }
  }
  return CubicSpline(spline.t0_s(), 0.5 * spline.knot_period_s(), spline.joint_names(), std::move(hp));
}

IndexRange SubdividedDependents(int original_index, int num_original_control_points) {
  IndexRange range;
  range.first = std::max(0, 2 * original_index - 3);
  range.last = std::min(2 * num_original_control_points - 4, 2 * original_index + 1);
  return range;
}

}  // namespace odori
