#include "fit/thesis_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace odori {
namespace {

struct JointLimits {
  int column = 0;     // spline column
  int robot = 0;      // robot.joints() index
  double v_ub = 0.0;  // [rad/s]
  double a_ub = 0.0;  // [rad/s^2]
  double f_ub = 0.0;  // [N m]
  double lower = 0.0, upper = 0.0;  // buffered range [rad]
};

// Velocity voting on p2, thesis ch. 5.2 (eqs. 5.6, 5.7 and the listing).
// Returns true when p2 changed.
bool VoteVelocity(double p0, double p1, double* p2, double p3, double period, double v_ub) {
  const double v_lb = -v_ub;
  const double v_begin = (*p2 - p0) / 2.0 / period;
  double temp1 = 0.0, temp2 = 0.0;
  if (v_begin > v_ub) {
    temp1 = p0 + 2.0 * period * v_ub;
  } else if (v_begin < v_lb) {
    temp1 = p0 + 2.0 * period * v_lb;
  }
  const double v_middle = (p3 + 5.0 * *p2 - 5.0 * p1 - p0) / 8.0 / period;
  if (v_middle > v_ub) {
    temp2 = (-p3 + 5.0 * p1 + p0 + 8.0 * period * v_ub) / 5.0;
  } else if (v_middle < v_lb) {
    temp2 = (-p3 + 5.0 * p1 + p0 + 8.0 * period * v_lb) / 5.0;
  }
  if (v_begin > v_ub && v_middle > v_ub) {
    *p2 = std::min(temp1, temp2);
  } else if (v_begin < v_lb && v_middle < v_lb) {
    *p2 = std::max(temp1, temp2);
  } else if (v_begin > v_ub || v_begin < v_lb) {
    *p2 = temp1;
  } else if (v_middle > v_ub || v_middle < v_lb) {
    *p2 = temp2;
  } else {
    return false;
  }
  return true;
}

// Acceleration limit on p2, thesis eq. (5.16) and its listing.
bool LimitAcceleration(double p0, double p1, double* p2, double period, double a_ub) {
  const double a_begin = (*p2 - 2.0 * p1 + p0) / (period * period);
  if (a_begin > a_ub) {
    *p2 = 2.0 * p1 - p0 + period * period * a_ub;
  } else if (a_begin < -a_ub) {
    *p2 = 2.0 * p1 - p0 - period * period * a_ub;
  } else {
    return false;
  }
  return true;
}

// Composition of velocity and acceleration limits: the thesis's voting, with
// priority begin velocity > begin acceleration > middle velocity.
bool VoteVelocityAcceleration(double p0, double p1, double* p2, double p3, double period, double v_ub,
                              double a_ub) {
  const double v_lb = -v_ub, a_lb = -a_ub, t = period;
  double temp1 = 0.0, temp2 = 0.0, temp3 = 0.0;
  const double v_begin = (*p2 - p0) / 2.0 / t;
  if (v_begin > v_ub) {
    temp1 = p0 + 2.0 * t * v_ub;
  } else if (v_begin < v_lb) {
    temp1 = p0 + 2.0 * t * v_lb;
  }
  const double a_begin = (*p2 - 2.0 * p1 + p0) / (t * t);
  if (a_begin > a_ub) {
    temp2 = 2.0 * p1 - p0 + t * t * a_ub;
  } else if (a_begin < a_lb) {
    temp2 = 2.0 * p1 - p0 + t * t * a_lb;
  }
  const double v_middle = (p3 + 5.0 * *p2 - 5.0 * p1 - p0) / 8.0 / t;
  if (v_middle > v_ub) {
    temp3 = (-p3 + 5.0 * p1 + p0 + 8.0 * t * v_ub) / 5.0;
  } else if (v_middle < v_lb) {
    temp3 = (-p3 + 5.0 * p1 + p0 + 8.0 * t * v_lb) / 5.0;
  }
  const bool vb_hi = v_begin > v_ub, vb_lo = v_begin < v_lb;
  const bool ab_hi = a_begin > a_ub, ab_lo = a_begin < a_lb;
  const bool vm_hi = v_middle > v_ub, vm_lo = v_middle < v_lb;
  if (vb_hi && ab_hi && vm_hi) {
    *p2 = std::min({temp1, temp2, temp3});
  } else if (vb_lo && ab_lo && vm_lo) {
    *p2 = std::max({temp1, temp2, temp3});
  } else if (vb_hi && ab_hi) {
    *p2 = std::min(temp1, temp2);
  } else if (vb_lo && ab_lo) {
    *p2 = std::max(temp1, temp2);
  } else if (vb_hi && vm_hi) {
    *p2 = std::min(temp1, temp3);
  } else if (vb_lo && vm_lo) {
    *p2 = std::max(temp1, temp3);
  } else if (ab_hi && vm_hi) {
    *p2 = std::min(temp2, temp3);
  } else if (ab_lo && vm_lo) {
    *p2 = std::max(temp2, temp3);
  } else if (vb_hi || vb_lo) {
    *p2 = temp1;
  } else if (ab_hi || ab_lo) {
    *p2 = temp2;
  } else if (vm_hi || vm_lo) {
    *p2 = temp3;
  } else {
    return false;
  }
  return true;
}

// q, q̇, q̈ at the begin of period k for every robot joint (thesis eqs. 3.16-3.17)
void BeginState(const Eigen::MatrixXd& p, int k, double period, const std::vector<int>& robot_of_column,
                Eigen::VectorXd* q, Eigen::VectorXd* qd, Eigen::VectorXd* qdd) {
  q->setZero();
  qd->setZero();
  qdd->setZero();
  for (std::size_t c = 0; c < robot_of_column.size(); ++c) {
    const int r = robot_of_column[c];
    const double p0 = p(k, c), p1 = p(k + 1, c), p2 = p(k + 2, c);
    (*q)(r) = (p0 + 4.0 * p1 + p2) / 6.0;
    (*qd)(r) = (p2 - p0) / (2.0 * period);
    (*qdd)(r) = (p2 - 2.0 * p1 + p0) / (period * period);
  }
}

// The iterative force search of one joint at one period (thesis ch. 5.2).
void SearchForce(Eigen::MatrixXd* p, int k, double period, const JointLimits& joint,
                 const std::vector<int>& robot_of_column, InverseDynamics& dynamics, const ThesisOptions& thesis,
                 ThesisReport* report) {
  const int n = dynamics.num_joints();
  Eigen::VectorXd q(n), qd(n), qdd(n);
  double f_old = std::numeric_limits<double>::infinity();
  int my_break = 0;
  bool counted = false;
  for (int iteration = 0;; ++iteration) {
    // F_i from the inverse dynamics at the period begin, eq. (5.20)
    BeginState(*p, k, period, robot_of_column, &q, &qd, &qdd);
    const double f = dynamics.Compute(q, qd, qdd)(joint.robot);
    const bool out = f < -joint.f_ub || f > joint.f_ub;
    if (out && !counted) {
      ++report->force_searches;
      counted = true;
    }
    // stuck in a local minimum: |F| not decreasing, a limited number of times
    if (std::abs(f) >= std::abs(f_old)) {
      ++my_break;
      if (my_break >= thesis.max_allowable) {
        ++report->force_gave_up;
        return;
      }
    }
    f_old = f;
    if (!out) return;
    if (iteration >= thesis.max_iterations) {
      ++report->force_gave_up;
      return;
    }
    // sensitivity K = 2 M_ii / T (armature inside M_ii): step p2 by del
    const double sensitivity = 2.0 * dynamics.MassMatrix(q)(joint.robot, joint.robot) / period;
    double& p2 = (*p)(k + 2, joint.column);
    if (f < -joint.f_ub) {
      if (sensitivity > 0.0) p2 += thesis.del;
      if (sensitivity < 0.0) p2 -= thesis.del;
    } else {
      if (sensitivity > 0.0) p2 -= thesis.del;
      if (sensitivity < 0.0) p2 += thesis.del;
    }
    ++report->force_iterations;
  }
}

}  // namespace

void ApplyThesisLimits(CubicSpline* spline, const std::vector<int>& joints, const RobotModel& robot,
                       InverseDynamics& dynamics, const LimitOptions& limits, const ThesisOptions& thesis,
                       ThesisReport* report) {
  ThesisReport local;
  if (report == nullptr) report = &local;
  *report = ThesisReport();
  const int m = spline->num_control_points();
  if (m < 6) {
    std::ostringstream msg;
    msg << "ApplyThesisLimits: " << m << " control points; tied ends need at least 6";
    throw std::invalid_argument(msg.str());
  }
  if (dynamics.num_joints() != robot.num_joints()) {
    std::ostringstream msg;
    msg << "ApplyThesisLimits: inverse dynamics has " << dynamics.num_joints() << " joints, the robot "
        << robot.num_joints();
    throw std::invalid_argument(msg.str());
  }
  if (!(thesis.del > 0.0) || thesis.max_allowable < 1 || thesis.max_iterations < 0) {
    std::ostringstream msg;
    msg << "ApplyThesisLimits: thesis.del = " << thesis.del << " must be > 0 and thesis.max_allowable = "
        << thesis.max_allowable << " >= 1, max_iterations = " << thesis.max_iterations << " >= 0";
    throw std::invalid_argument(msg.str());
  }
  // every spline column in the robot (for the full-body inverse dynamics)
  std::vector<int> robot_of_column(spline->num_joints());
  for (int c = 0; c < spline->num_joints(); ++c) {
    robot_of_column[c] = robot.JointIndex(spline->joint_names()[c]);
    if (robot_of_column[c] < 0) {
      throw std::invalid_argument("ApplyThesisLimits: joint " + spline->joint_names()[c] + " of the spline is not in " +
                                  robot.path());
    }
  }
  // the limits of the joints to process
  std::vector<JointLimits> processed;
  for (int column : joints) {
    if (column < 0 || column >= spline->num_joints()) {
      std::ostringstream msg;
      msg << "ApplyThesisLimits: joint column " << column << " outside [0, " << spline->num_joints() << ")";
      throw std::invalid_argument(msg.str());
    }
    const JointInfo& info = robot.joints()[robot_of_column[column]];
    JointLimits jl;
    jl.column = column;
    jl.robot = robot_of_column[column];
    jl.v_ub = limits.velocity_scale ? VelocityLimit(limits, info.velocity_limit) : 0.0;
    jl.a_ub = limits.acceleration_limit ? *limits.acceleration_limit : 0.0;
    jl.f_ub = limits.torque_scale ? TorqueLimit(limits, jl.robot, info.effort_limit) : 0.0;
    const BufferedAngleRange buffered = BufferedRange(limits, info.range_lower, info.range_upper);
    jl.lower = buffered.lower;
    jl.upper = buffered.upper;
    if (limits.angle_buffer_rad && jl.lower > jl.upper) {
      std::ostringstream msg;
      msg << "ApplyThesisLimits: fit.limits.angle_buffer_rad = " << *limits.angle_buffer_rad << " leaves no range of "
          << info.name << " [" << info.range_lower << ", " << info.range_upper << "]";
      throw std::invalid_argument(msg.str());
    }
    processed.push_back(jl);
  }
  const double period = spline->knot_period_s();
  Eigen::MatrixXd& p = spline->mutable_control_points();
  for (int k = 0; k < spline->num_spans(); ++k) {
    ++report->periods;
    // 1. force first: "the force is iteratively reduced before explicitly limit the velocity"
    if (limits.torque_scale) {
      for (const JointLimits& jl : processed) SearchForce(&p, k, period, jl, robot_of_column, dynamics, thesis, report);
    }
    for (const JointLimits& jl : processed) {
      const int c = jl.column;
      const double p0 = p(k, c), p1 = p(k + 1, c), p3 = p(k + 3, c);
      double& p2 = p(k + 2, c);
      // 2. velocity / acceleration voting on p2
      if (limits.velocity_scale && limits.acceleration_limit) {
        if (VoteVelocityAcceleration(p0, p1, &p2, p3, period, jl.v_ub, jl.a_ub)) ++report->velocity_adjustments;
      } else if (limits.velocity_scale) {
        if (VoteVelocity(p0, p1, &p2, p3, period, jl.v_ub)) ++report->velocity_adjustments;
      } else if (limits.acceleration_limit) {
        if (LimitAcceleration(p0, p1, &p2, period, jl.a_ub)) ++report->acceleration_adjustments;
      }
      // 3. angle: the bound constraint on the control point
      if (limits.angle_buffer_rad && (p2 < jl.lower || p2 > jl.upper)) {
        p2 = std::clamp(p2, jl.lower, jl.upper);
        ++report->angle_clamps;
      }
    }
  }
  // re-tie the ends: start block to p_0, end block to p_{m-3}
  for (const JointLimits& jl : processed) {
    p(1, jl.column) = p(2, jl.column) = p(0, jl.column);
    p(m - 2, jl.column) = p(m - 1, jl.column) = p(m - 3, jl.column);
  }
}

}  // namespace odori
