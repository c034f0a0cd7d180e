#include "fit/certificate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "robot/self_collision.h"
#include "spline/sample_weights.h"
#include "spline/spline_extrema.h"

namespace odori {
namespace {

void Finish(const std::string& joint, LimitKind kind, LimitCheck* check, Certificate* cert) {
  check->ratio = check->limit > 0.0 ? check->peak / check->limit : std::numeric_limits<double>::infinity();
  check->met = !check->enabled || check->ratio <= 1.0 + kLimitTolerance;
  if (check->met) return;
  cert->all_met = false;
  cert->violations.push_back(Violation{joint, kind, check->peak, check->limit, check->ratio, check->time_s});
}

constexpr double kFinestBisection = 1e-4;  // [s]: the between-samples bound stops refining here

// A lower bound on pair p's distance over [a, b], given d at both ends and L
// bounding |dd/dt| on it: d >= (d_a + d_b - L (b - a)) / 2 (Lipschitz). Where
// that cannot exclude a contact (< 0) but could (neither end is in contact),
// the interval is bisected, the spline evaluated at the midpoint, down to
// kFinestBisection. An end in contact is a contact whatever the bisection
// finds: bisecting those took 0.95 of the 1.05 s the salsa lead's
// least-squares spline took to certify (bench/collision_bench BM_Certify).
double BetweenBound(const CubicSpline& spline, const std::vector<int>& robot_index, SelfCollision& collision,
                    int p, double lipschitz, double a, double b, double da, double db, Eigen::VectorXd& q) {
  const double bound = 0.5 * (da + db - lipschitz * (b - a));
  if (bound >= 0.0 || b - a <= kFinestBisection || da < 0.0 || db < 0.0) return bound;
  const double m = 0.5 * (a + b);
  for (int j = 0; j < spline.num_joints(); ++j) q[robot_index[j]] = spline.Value(j, m);
  const std::vector<int> only{p};
  const std::vector<PairDistance> near = collision.Near(q, false, &only);
  const double dm = near.empty() ? collision.query_radius_m() : std::min(near.front().distance_m, collision.query_radius_m());
  return std::min(BetweenBound(spline, robot_index, collision, p, lipschitz, a, m, da, dm, q),
                  BetweenBound(spline, robot_index, collision, p, lipschitz, m, b, dm, db, q));
}

// The self-collision check of `cert` at the samples q (rows, robot order).
void CertifyCollision(const CubicSpline& spline, const RobotModel& robot, const std::vector<int>& robot_index,
                      const std::vector<SampleWeight>& weights, const Eigen::MatrixXd& robot_q,
                      const LimitOptions& limits, double rate_hz, const std::string& moved_joint, Certificate* cert) {
  CollisionCheck& cc = cert->collision;
  cc.enabled = limits.collision_margin_m.has_value();
  cc.margin_m = limits.collision_margin_m.value_or(0.0);
  SelfCollision collision(robot, kCertificateQueryRadius);
  const int np = static_cast<int>(collision.pairs().size());
  const int ns = static_cast<int>(robot_q.rows());
  // the pairs to check: all, or those the moved joint turns one body of relative to the other
  std::vector<int> checked;
  const int moved = moved_joint.empty() ? -1 : robot.JointIndex(moved_joint);
  if (!moved_joint.empty() && moved < 0)
    throw std::invalid_argument("certificate: moved joint " + moved_joint + " is not in the model " + robot.path());
  for (int p = 0; p < np; ++p)
    if (moved < 0 || collision.levers()(p, moved) != 0.0) checked.push_back(p);
  Eigen::MatrixXd d = Eigen::MatrixXd::Constant(ns, np, kCertificateQueryRadius);
  for (int n = 0; n < ns; ++n)
    for (const PairDistance& pd : collision.Near(robot_q.row(n).transpose(), false, &checked))
      d(n, pd.pair) = std::min(pd.distance_m, kCertificateQueryRadius);
  // per span, sum_j lever_j max|q̇_j| for every pair (the Lipschitz constant of d)
  Eigen::MatrixXd speed = Eigen::MatrixXd::Zero(spline.num_spans(), robot.num_joints());
  for (int k = 0; k < spline.num_spans(); ++k)
    for (int j = 0; j < spline.num_joints(); ++j) speed(k, robot_index[j]) = SpanVelocityPeak(spline, j, k).magnitude;
  const Eigen::MatrixXd lipschitz = speed * collision.levers().transpose();  // spans x pairs
  const double h = 1.0 / rate_hz;
  cc.min_distance_m = kCertificateQueryRadius;
  cc.between_samples_bound_m = kCertificateQueryRadius;
  for (int p = 0; p < np; ++p) {
    Eigen::Index n_min = 0;
    const double min_d = ns > 0 ? d.col(p).minCoeff(&n_min) : kCertificateQueryRadius;
    if (min_d >= kCertificateQueryRadius) continue;
    const CollisionPair& pair = collision.pairs()[p];
    PairCheck pc;
    pc.pair = pair.name();
    pc.body1 = pair.body1_name;
    pc.body2 = pair.body2_name;
    pc.min_distance_m = min_d;
    pc.time_s = spline.t0_s() + n_min * h;
    pc.between_samples_bound_m = min_d;
    Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_joints());
    for (int n = 0; n + 1 < ns; ++n) {
      const double l = std::max(lipschitz(weights[n].span, p), lipschitz(weights[n + 1].span, p));
      const double t = spline.t0_s() + n * h;
      pc.between_samples_bound_m = std::min(
          pc.between_samples_bound_m, BetweenBound(spline, robot_index, collision, p, l, t, t + h, d(n, p), d(n + 1, p), q));
    }
    pc.met = !cc.enabled || (min_d >= cc.margin_m - kCollisionTolerance && pc.between_samples_bound_m >= 0.0);
    if (min_d < cc.min_distance_m) {
      cc.min_distance_m = min_d;
      cc.time_s = pc.time_s;
      cc.pair = pc.pair;
    }
    cc.between_samples_bound_m = std::min(cc.between_samples_bound_m, pc.between_samples_bound_m);
    if (!pc.met) {
      cc.met = false;
      cert->all_met = false;
      constexpr double kInf = std::numeric_limits<double>::infinity();
      if (min_d < cc.margin_m - kCollisionTolerance)
        cert->violations.push_back(Violation{pc.pair, LimitKind::kCollision, min_d, cc.margin_m,
                                             min_d > 0.0 ? cc.margin_m / min_d : kInf, pc.time_s});
      else
        cert->violations.push_back(Violation{pc.pair, LimitKind::kCollisionBetweenSamples,
                                             pc.between_samples_bound_m, 0.0, kInf, pc.time_s});
    }
    cc.pairs.push_back(std::move(pc));
  }
}

}  // namespace

Certificate CertifySpline(const CubicSpline& spline, const RobotModel& robot, InverseDynamics& dynamics,
                          const LimitOptions& limits, double rate_hz, bool collision, const std::string& moved_joint) {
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
    const BufferedAngleRange buffered = BufferedRange(limits, info.range_lower, info.range_upper);
    const double lo = buffered.lower, hi = buffered.upper;
    const double mid = 0.5 * (lo + hi);
    jc.angle.enabled = limits.angle_buffer_rad.has_value();
    jc.angle.limit = 0.5 * (hi - lo);
    const bool max_side = std::abs(range.max - mid) >= std::abs(range.min - mid);
    jc.angle.peak = max_side ? std::abs(range.max - mid) : std::abs(range.min - mid);
    jc.angle.time_s = max_side ? range.max_time_s : range.min_time_s;
    jc.angle_margin_rad = std::min(info.range_upper - range.max, range.min - info.range_lower);
    Finish(info.name, LimitKind::kAngle, &jc.angle, &cert);
    // velocity: exact span peaks (endpoints and the parabola's vertex)
    jc.velocity.enabled = limits.velocity_scale.has_value();
    const Peak vel = VelocityPeak(spline, j);
    jc.velocity.peak = vel.magnitude;
    jc.velocity.time_s = vel.time_s;
    jc.velocity.limit = VelocityLimit(limits, info.velocity_limit);
    Finish(info.name, LimitKind::kVelocity, &jc.velocity, &cert);
    // acceleration: the knots
    jc.acceleration.enabled = limits.acceleration_limit.has_value();
    const Peak acc = AccelerationPeak(spline, j);
    jc.acceleration.peak = acc.magnitude;
    jc.acceleration.time_s = acc.time_s;
    jc.acceleration.limit = limits.acceleration_limit.value_or(std::numeric_limits<double>::infinity());
    if (jc.acceleration.enabled) Finish(info.name, LimitKind::kAcceleration, &jc.acceleration, &cert);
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
  Eigen::MatrixXd robot_q = Eigen::MatrixXd::Zero(num_samples, nr);
  for (int n = 0; n < num_samples; ++n) {
    for (int j = 0; j < nj; ++j) {
      rq[robot_index[j]] = q(n, j);
      rqd[robot_index[j]] = qd(n, j);
      rqdd[robot_index[j]] = qdd(n, j);
    }
    robot_q.row(n) = rq.transpose();
    const Eigen::VectorXd tau = dynamics.Compute(rq, rqd, rqdd);
    for (int j = 0; j < nj; ++j) {
      const double a = std::abs(tau[robot_index[j]]);
      if (a > cert.joints[j].torque.peak) {
        cert.joints[j].torque.peak = a;
        cert.joints[j].torque.time_s = spline.t0_s() + n / rate_hz;
      }
    }
  }
  for (int j = 0; j < nj; ++j) Finish(cert.joints[j].joint, LimitKind::kTorque, &cert.joints[j].torque, &cert);
  if (collision) CertifyCollision(spline, robot, robot_index, weights, robot_q, limits, rate_hz, moved_joint, &cert);
  return cert;
}

}  // namespace odori
