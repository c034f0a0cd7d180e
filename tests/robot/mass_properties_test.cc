// Masses, centres of mass and inertias of models/hrp2_upper.xml against
// ../shared/hrp2/PARAMETERS.md [JSK]: per link, the wrist merge recomputed
// here with the parallel-axis theorem, left/right mirror symmetry and the
// total moving mass.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gmock/gmock.h>
#include <mujoco/mujoco.h>

#include "robot/mujoco_test_fixture.h"
#include "robot/robot_model.h"

namespace odori {
namespace {

constexpr double kMassTolerance = 1e-12;         // [kg], copied digits
constexpr double kComTolerance = 1e-9;           // [m]
// relative to the largest moment: MuJoCo stores principal moments from its
// iterative mju_eig3, accurate to about 1e-6 of the largest moment here
constexpr double kInertiaRelTolerance = 1e-6;
constexpr double kMovingMassRelTolerance = 1e-3; // the 0.1%

struct LinkInertial {
  double mass;                 // [kg]
  Eigen::Vector3d com;         // [m] in the link frame
  Eigen::Matrix3d inertia;     // [kg m^2] about the COM
};

// ixx iyy izz ixy ixz iyz, the order of PARAMETERS.md and MJCF fullinertia
Eigen::Matrix3d Inertia(double ixx, double iyy, double izz, double ixy, double ixz, double iyz) {
  Eigen::Matrix3d i;
  i << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return i;
}

// PARAMETERS.md inertia table, right side
struct TableRow {
  const char* link;
  LinkInertial inertial;
};
const std::vector<TableRow>& Table() {
  static const std::vector<TableRow> rows = {
      {"CHEST_LINK0", {0.786369, {-0.0158016, 0.00529544, -0.0251963}, Inertia(0.00181617, 0.00185079, 0.00233207, -7.322e-05, -0.00027731, -0.00010749)}},
      {"CHEST_LINK1", {11.5246, {-0.0290496, 0.00716411, 0.121025}, Inertia(0.160476, 0.136846, 0.181669, -0.00135932, -0.00414493, 0.00388036)}},
      {"HEAD_LINK0", {0.362181, {-0.00090801, 0.00274824, -0.00825901}, Inertia(0.00038285, 0.00021609, 0.0003473, -5.2e-07, 2.24e-06, -7.26e-06)}},
      {"HEAD_LINK1", {0.921545, {0.00900923, -0.00054084, 0.0888815}, Inertia(0.00393357, 0.00413822, 0.00524469, 4.68e-06, 7.928e-05, -9.051e-05)}},
      {"RARM_LINK0", {0.810076, {-0.00989448, 0.0464526, -0.00015316}, Inertia(0.00221115, 0.00184189, 0.00344772, -0.00030424, 1.47e-06, 4.667e-05)}},
      {"RARM_LINK1", {1.03448, {-0.0105646, -0.0120429, -0.00948156}, Inertia(0.00122098, 0.00172216, 0.00161319, 0.00028119, 9.407e-05, 0.00012041)}},
      {"RARM_LINK2", {1.59929, {-0.00543072, -0.00479797, -0.166872}, Inertia(0.00973049, 0.00970372, 0.00135331, -5.13304e-05, -0.000199167, 0.000137469)}},
      {"RARM_LINK3", {0.77725, {-9.27e-06, -0.0161684, -0.0627015}, Inertia(0.00232668, 0.00212476, 0.00056363, 7e-08, -3.1e-07, 0.00015097)}},
      // hand link = JSK RARM_LINK6, the body of the wrist pitch joint
      {"RARM_LINK5", {1.33256, {0.00067085, -0.00738842, -0.085722}, Inertia(0.00227076, 0.00214173, 0.00067255, -6.3e-07, 3.217e-05, 3.72e-06)}},
  };
  return rows;
}
const LinkInertial kWristYawLink = {0.328543, {-0.00840122, 1.406e-05, 0.0472199}, Inertia(0.00084438, 0.00105692, 0.00034468, -4e-08, -0.00013812, -2.3e-07)};
const LinkInertial kJskWristRollLink = {0.460767, {0.00361678, -0.00180569, -0.00656872}, Inertia(0.00026432, 0.0002938, 0.0002986, -3.17e-06, -1.177e-05, 1.08e-05)};
constexpr double kFingersMass = 0.3293;  // [kg], PARAMETERS.md "fingers ... total"
constexpr double kWaistMass = 15.0295;   // [kg], BODY, welded to the world

// The merge of models/README.md: both frames coincide (zero offsets, zero
// rotations), so COMs add by mass and inertias shift to the common COM.
LinkInertial Merge(const LinkInertial& a, const LinkInertial& b) {
  LinkInertial m;
  m.mass = a.mass + b.mass;
  m.com = (a.mass * a.com + b.mass * b.com) / m.mass;
  auto shift = [&](const LinkInertial& l) {
    const Eigen::Vector3d d = l.com - m.com;
    return Eigen::Matrix3d(l.inertia + l.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  m.inertia = shift(a) + shift(b);
  return m;
}

// y -> -y: COM y and the xy, yz products flip sign
LinkInertial Mirror(const LinkInertial& l) {
  const Eigen::Matrix3d s = Eigen::Vector3d(1, -1, 1).asDiagonal();
  return {l.mass, s * l.com, s * l.inertia * s};
}

LinkInertial FromModel(const mjModel* m, const std::string& body) {
  const int b = mj_name2id(m, mjOBJ_BODY, body.c_str());
  EXPECT_GE(b, 0) << body;
  if (b < 0) return {};
  mjtNum rot[9];
  mju_quat2Mat(rot, m->body_iquat + 4 * b);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(rot);
  const Eigen::Map<const Eigen::Vector3d> diag(m->body_inertia + 3 * b);
  return {m->body_mass[b], Eigen::Map<const Eigen::Vector3d>(m->body_ipos + 3 * b),
          r * diag.asDiagonal() * r.transpose()};
}

void ExpectInertialNear(const LinkInertial& actual, const LinkInertial& expected, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_NEAR(actual.mass, expected.mass, kMassTolerance);
  EXPECT_LT((actual.com - expected.com).cwiseAbs().maxCoeff(), kComTolerance)
      << "model " << actual.com.transpose() << " expected " << expected.com.transpose();
  EXPECT_LT((actual.inertia - expected.inertia).cwiseAbs().maxCoeff(),
            kInertiaRelTolerance * expected.inertia.diagonal().maxCoeff())
      << "model\n" << actual.inertia << "\nexpected\n" << expected.inertia;
}

class MassPropertiesTest : public testing::MujocoTest {
 protected:
  RobotModel robot_ = RobotModel::Load(kDefaultModelPath);
};

TEST_F(MassPropertiesTest, LinksEqualTheTable) {
  for (const TableRow& row : Table()) {
    ExpectInertialNear(FromModel(robot_.model(), row.link), row.inertial, row.link);
  }
}

TEST_F(MassPropertiesTest, WristIsTheParallelAxisMergeOfWristYawAndJskWristRoll) {
  const LinkInertial merged = Merge(kWristYawLink, kJskWristRollLink);
  ExpectInertialNear(FromModel(robot_.model(), "RARM_LINK4"), merged, "RARM_LINK4");
  ExpectInertialNear(FromModel(robot_.model(), "LARM_LINK4"), Mirror(merged), "LARM_LINK4");
}

TEST_F(MassPropertiesTest, FingersCarryTheTableMass) {
  EXPECT_NEAR(FromModel(robot_.model(), "RARM_LINK6").mass, kFingersMass, kMassTolerance);
  EXPECT_NEAR(FromModel(robot_.model(), "LARM_LINK6").mass, kFingersMass, kMassTolerance);
}

TEST_F(MassPropertiesTest, LeftArmMirrorsRightArm) {
  for (int link = 0; link <= 6; ++link) {
    const std::string right = "RARM_LINK" + std::to_string(link);
    const std::string left = "LARM_LINK" + std::to_string(link);
    ExpectInertialNear(FromModel(robot_.model(), left), Mirror(FromModel(robot_.model(), right)), left);
    // link origins mirror too
    const int r = mj_name2id(robot_.model(), mjOBJ_BODY, right.c_str());
    const int l = mj_name2id(robot_.model(), mjOBJ_BODY, left.c_str());
    EXPECT_NEAR(robot_.model()->body_pos[3 * l], robot_.model()->body_pos[3 * r], kComTolerance) << left;
    EXPECT_NEAR(robot_.model()->body_pos[3 * l + 1], -robot_.model()->body_pos[3 * r + 1], kComTolerance) << left;
    EXPECT_NEAR(robot_.model()->body_pos[3 * l + 2], robot_.model()->body_pos[3 * r + 2], kComTolerance) << left;
  }
}

TEST_F(MassPropertiesTest, LeftRangesMirrorRightRanges) {
  // a reflection y -> -y keeps rotations about y and negates those about x, z
  const mjModel* m = robot_.model();
  for (int k = 0; k <= 6; ++k) {
    const JointInfo& r = robot_.Joint("RARM_JOINT" + std::to_string(k));
    const JointInfo& l = robot_.Joint("LARM_JOINT" + std::to_string(k));
    SCOPED_TRACE(l.name);
    const bool pitch = m->jnt_axis[3 * r.joint_id + 1] == 1.0;
    EXPECT_EQ(m->jnt_axis[3 * l.joint_id + 1], m->jnt_axis[3 * r.joint_id + 1]);
    if (pitch) {
      EXPECT_DOUBLE_EQ(l.range_lower, r.range_lower);
      EXPECT_DOUBLE_EQ(l.range_upper, r.range_upper);
    } else {
      EXPECT_DOUBLE_EQ(l.range_lower, -r.range_upper);
      EXPECT_DOUBLE_EQ(l.range_upper, -r.range_lower);
    }
    EXPECT_DOUBLE_EQ(l.velocity_limit, r.velocity_limit);
    EXPECT_DOUBLE_EQ(l.effort_limit, r.effort_limit);
    EXPECT_DOUBLE_EQ(l.kp, r.kp);
    EXPECT_DOUBLE_EQ(l.kd, r.kd);
    EXPECT_DOUBLE_EQ(l.armature, r.armature);
  }
}

TEST_F(MassPropertiesTest, MovingMassIsTheSumOfTheTable) {
  double table = 0.0;
  for (const TableRow& row : Table()) {
    const bool arm = std::string(row.link).rfind("RARM", 0) == 0;
    table += (arm ? 2.0 : 1.0) * row.inertial.mass;
  }
  table += 2.0 * (kWristYawLink.mass + kJskWristRollLink.mass + kFingersMass);

  const mjModel* m = robot_.model();
  double moving = 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_weldid[b] != 0) moving += m->body_mass[b];
  }
  EXPECT_NEAR(moving, table, kMovingMassRelTolerance * table);
  // the waist is welded and is the only fixed mass
  EXPECT_NEAR(mj_getTotalmass(m) - moving, kWaistMass, kMassTolerance);
}

}  // namespace
}  // namespace odori
