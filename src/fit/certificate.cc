#include "fit/certificate.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "spline/sample_weights.h"
#include "spline/spline_extrema.h"

namespace odori {
namespace {

void Finish(const std::string& joint, const char* what, LimitCheck* check, Certificate* cert) {
  check->ratio = check->limit > 0.0 ? check->peak / check->limit : std::numeric_limits<double>::infinity();
  check->met = !check->enabled || check->ratio <= 1.0 + kLimitTolerance;
  if (check->met) return;
  cert->all_met = false;
  char buf[160];
  std::snprintf(buf, sizeof(buf), "%s %s %.9gx limit at t=%.3f s", joint.c_str(), what, check->ratio,
                check->time_s);
  cert->violations.push_back(buf);
}

}  // namespace

Certificate CertifySpline(const CubicSpline& spline, const RobotModel& robot, InverseDynamics& dynamics,
                          const LimitOptions& limits, double rate_hz) {
  Certificate cert;
  const int nj = spline.num_joints();
  std::vector<int> robot_index(nj);
  for (int j = 0; j < nj; ++j) {
    robot_index[j] = robot.JointIndex(spline.joint_names()[j]);
    if (robot_index[j] < 0)
      throw std::invalid_argument("certificate: joint " + spline.joint_names()[j] + " of the spline is not in the model " +
                                  robot.path());
  }
  cert.joints.resize(nj);
  for (int j = 0; j < nj; ++j) {
    const JointInfo& info = robot.joints()[robot_index[j]];
    JointCertificate& jc = cert.joints[j];
    jc.joint = info.name;
    // angle: exact cubic extrema per span against the buffered range
    const ValueRange range = SplineValueRange(spline, j);
    const double buffer = limits.angle_buffer_rad.value_or(0.0);
    const double lo = info.range_lower + buffer, hi = info.range_upper - buffer;
    const double mid = 0.5 * (lo + hi);
    jc.angle.enabled = limits.angle_buffer_rad.has_value();
    jc.angle.limit = 0.5 * (hi - lo);
    const bool max_side = std::abs(range.max - mid) >= std::abs(range.min - mid);
    jc.angle.peak = max_side ? std::abs(range.max - mid) : std::abs(range.min - mid);
    jc.angle.time_s = max_side ? range.max_time_s : range.min_time_s;
    jc.angle_margin_rad = std::min(info.range_upper - range.max, range.min - info.range_lower);
    Finish(info.name, "angle", &jc.angle, &cert);
    // velocity: exact span peaks (endpoints and the parabola's vertex)
    jc.velocity.enabled = limits.velocity_scale.has_value();
    const Peak vel = VelocityPeak(spline, j);
    jc.velocity.peak = vel.magnitude;
    jc.velocity.time_s = vel.time_s;
    jc.velocity.limit = limits.velocity_scale.value_or(1.0) * info.velocity_limit;
    Finish(info.name, "velocity", &jc.velocity, &cert);
    // acceleration: the knots
    jc.acceleration.enabled = limits.acceleration_limit.has_value();
    const Peak acc = AccelerationPeak(spline, j);
    jc.acceleration.peak = acc.magnitude;
    jc.acceleration.time_s = acc.time_s;
    jc.acceleration.limit = limits.acceleration_limit.value_or(std::numeric_limits<double>::infinity());
    if (jc.acceleration.enabled) Finish(info.name, "acceleration", &jc.acceleration, &cert);
    else jc.acceleration.ratio = 0.0;
    jc.torque.enabled = limits.torque_scale.has_value();
    jc.torque.limit = jc.torque.enabled ? TorqueLimit(limits, robot_index[j], info.effort_limit) : info.effort_limit;
  }
  // torque: inverse dynamics at every sample over [t0, end], all joints coupled
  const int num_samples = static_cast<int>(std::floor((spline.end_time_s() - spline.t0_s()) * rate_hz + 1e-9)) + 1;
  const std::vector<SampleWeight> weights = ComputeSampleWeights(spline, spline.t0_s(), rate_hz, num_samples);
  const Eigen::MatrixXd q = EvaluateSamples(spline, weights, Derivative::kValue);
  const Eigen::MatrixXd qd = EvaluateSamples(spline, weights, Derivative::kVelocity);
  const Eigen::MatrixXd qdd = EvaluateSamples(spline, weights, Derivative::kAcceleration);
  const int nr = robot.num_joints();
  Eigen::VectorXd rq = Eigen::VectorXd::Zero(nr), rqd = rq, rqdd = rq;
  for (int n = 0; n < num_samples; ++n) {
    for (int j = 0; j < nj; ++j) {
      rq[robot_index[j]] = q(n, j);
      rqd[robot_index[j]] = qd(n, j);
      rqdd[robot_index[j]] = qdd(n, j);
    }
    const Eigen::VectorXd tau = dynamics.Compute(rq, rqd, rqdd);
    for (int j = 0; j < nj; ++j) {
      const double a = std::abs(tau[robot_index[j]]);
      if (a > cert.joints[j].torque.peak) {
        cert.joints[j].torque.peak = a;
        cert.joints[j].torque.time_s = spline.t0_s() + n / rate_hz;
      }
    }
  }
  for (int j = 0; j < nj; ++j) Finish(cert.joints[j].joint, "torque", &cert.joints[j].torque, &cert);
  return cert;
}

}  // namespace odori
