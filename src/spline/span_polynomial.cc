#include "spline/span_polynomial.h"

#include <sstream>
#include <stdexcept>

namespace odori {

SpanPolynomial SpanCoefficients(double p0, double p1, double p2, double p3) {
  // power-series form of thesis eq. (3.9), written in differences so that
  // equal control points give exactly a constant (zero derivatives)
  SpanPolynomial poly;
  const double second = (p0 - p1) + (p2 - p1);    // thesis eq. (3.13) times T^2
  poly.c0 = p1 + second / 6.0;
  poly.c1 = 0.5 * (p2 - p0);                      // thesis eq. (3.12)
  poly.c2 = 0.5 * second;
  poly.c3 = ((p3 - p0) + 3.0 * (p1 - p2)) / 6.0;
  return poly;
}

SpanPolynomial SpanCoefficients(const CubicSpline& spline, int joint, int span) {
  if (joint < 0 || joint >= spline.num_joints()) {
    std::ostringstream msg;
    msg << "SpanCoefficients: joint index " << joint << " outside [0, " << spline.num_joints() << ")";
    throw std::out_of_range(msg.str());
  }
  if (span < 0 || span >= spline.num_spans()) {
    std::ostringstream msg;
    msg << "SpanCoefficients: span " << span << " outside [0, " << spline.num_spans() << ")";
    throw std::out_of_range(msg.str());
  }
  const Eigen::MatrixXd& p = spline.control_points();
  return SpanCoefficients(p(span, joint), p(span + 1, joint), p(span + 2, joint), p(span + 3, joint));
}

}  // namespace odori
