#include "spline/sample_weights.h"

#include <algorithm>

#include "spline/basis.h"

namespace odori {

std::vector<SampleWeight> ComputeSampleWeights(double t0_s, double knot_period_s, int num_spans,
                                               double sample_t0_s, double rate_hz, int num_samples) {
  std::vector<SampleWeight> weights(static_cast<std::size_t>(std::max(num_samples, 0)));
  const double inv_t = 1.0 / knot_period_s;
  const double inv_t2 = inv_t * inv_t;
  for (int n = 0; n < num_samples; ++n) {
    // locate the frame, then thesis eqs. (3.9)-(3.11) at its local time
    const SpanLocation loc = LocateSpan(t0_s, knot_period_s, num_spans, sample_t0_s + n / rate_hz);
    const BasisWeights b = CubicBasis(loc.u);
    SampleWeight& w = weights[n];
    w.span = loc.span;
    w.u = loc.u;
    for (int i = 0; i < 4; ++i) {
      w.value[i] = b.b[i];
      w.velocity[i] = b.db[i] * inv_t;
      w.acceleration[i] = b.ddb[i] * inv_t2;
    }
  }
  return weights;
}

std::vector<SampleWeight> ComputeSampleWeights(const CubicSpline& spline, double sample_t0_s, double rate_hz,
                                               int num_samples) {
  return ComputeSampleWeights(spline.t0_s(), spline.knot_period_s(), spline.num_spans(), sample_t0_s, rate_hz,
                              num_samples);
}

Eigen::MatrixXd EvaluateSamples(const CubicSpline& spline, const std::vector<SampleWeight>& weights,
                                Derivative derivative) {
  const Eigen::MatrixXd& p = spline.control_points();
  Eigen::MatrixXd out(static_cast<Eigen::Index>(weights.size()), spline.num_joints());
  for (std::size_t n = 0; n < weights.size(); ++n) {
    const SampleWeight& w = weights[n];
    const std::array<double, 4>& c = derivative == Derivative::kValue      ? w.value
                                     : derivative == Derivative::kVelocity ? w.velocity
                                                                           : w.acceleration;
    out.row(static_cast<Eigen::Index>(n)) =
        c[0] * p.row(w.span) + c[1] * p.row(w.span + 1) + c[2] * p.row(w.span + 2) + c[3] * p.row(w.span + 3);
  }
  return out;
}

}  // namespace odori
