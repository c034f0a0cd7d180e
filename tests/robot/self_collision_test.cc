// SelfCollision on models/hrp2_upper.xml: the pair list is MuJoCo's own,
// the distances agree with known geometry, the gradients with finite
// differences, and the levers bound the gradients.
#include "robot/self_collision.h"

#include <cmath>
#include <functional>
#include <random>
#include <set>
#include <utility>

#include <gmock/gmock.h>
#include <mujoco/mujoco.h>

#include "robot/mujoco_test_fixture.h"

namespace odori {
namespace {

constexpr double kRadius = 0.05;  // the fit's screening radius [m]

class SelfCollisionTest : public testing::MujocoTest {
 protected:
  RobotModel robot_ = RobotModel::Load(kDefaultModelPath);
  // a random pose inside the joint ranges
  Eigen::VectorXd RandomPose(std::mt19937& rng) const {
    Eigen::VectorXd q(robot_.num_joints());
    for (int j = 0; j < robot_.num_joints(); ++j) {
      std::uniform_real_distribution<double> u(robot_.joints()[j].range_lower, robot_.joints()[j].range_upper);
      q[j] = u(rng);
    }
    return q;
  }
};

TEST_F(SelfCollisionTest, PairsAreThoseMujocoCollidesWithAHugeMargin) {
  SelfCollision collision(robot_, kRadius);
  std::set<std::pair<int, int>> derived;
  for (const CollisionPair& p : collision.pairs()) derived.insert({p.geom1, p.geom2});
  // MuJoCo's own broad phase with every geom margin at 10 m reports every
  // pair its filter lets through
  mjModel* m = mj_copyModel(nullptr, robot_.model());
  m->nconmax = 20000;
  for (int g = 0; g < m->ngeom; ++g) m->geom_margin[g] = 10.0;
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  mj_collision(m, d);
  std::set<std::pair<int, int>> seen;
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = std::min(d->contact[c].geom1, d->contact[c].geom2);
    const int g2 = std::max(d->contact[c].geom1, d->contact[c].geom2);
    if (m->geom_bodyid[g1] != 0 && m->geom_bodyid[g2] != 0) seen.insert({g1, g2});
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  EXPECT_EQ(derived, seen);
  EXPECT_GT(derived.size(), 50u);
  // the model's excludes and the parent-child filter are honoured
  for (const CollisionPair& p : collision.pairs()) {
    EXPECT_FALSE(p.body1_name == "RARM_LINK0" && p.body2_name == "RARM_LINK2") << p.name();
    EXPECT_FALSE(p.body1_name == "RARM_LINK4" && p.body2_name == "RARM_LINK5") << p.name();
  }
}

TEST_F(SelfCollisionTest, RestPoseIsClearAndRandomPosesPenetrate) {
  SelfCollision collision(robot_, kRadius);
  // rest pose: every pair within 5 cm keeps a positive distance
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(robot_.num_joints());
  for (const PairDistance& pd : collision.Near(rest, false))
    EXPECT_GT(pd.distance_m, 0.0) << collision.pairs()[pd.pair].name();
  // over random poses in range a palm goes through its own shoulder, the head
  // and the waist (the failures), with negative distances
  std::mt19937 rng(3);
  std::set<std::string> penetrated;
  for (int trial = 0; trial < 3000; ++trial)
    for (const PairDistance& pd : collision.Near(RandomPose(rng), false))
      if (pd.distance_m < 0.0) penetrated.insert(collision.pairs()[pd.pair].name());
  std::string all;
  for (const std::string& name : penetrated) all += name + " ";
  EXPECT_TRUE(penetrated.count("RARM_shoulder|RARM_palm")) << all;
  EXPECT_TRUE(penetrated.count("head|RARM_palm"));
  EXPECT_TRUE(penetrated.count("waist|LARM_palm"));
}

TEST_F(SelfCollisionTest, GradientsMatchCentralDifferences) {
  SelfCollision collision(robot_, kRadius);
  std::mt19937 rng(7);
  int checked = 0, agreed = 0;
  const double h = 1e-6;
  for (int trial = 0; trial < 400; ++trial) {
    const Eigen::VectorXd q = RandomPose(rng);
    for (const PairDistance& pd : collision.Near(q, true)) {
      if (pd.distance_m <= 0.0) continue;  // exact where separated; penetration is MuJoCo's depth
      // directional derivative along a random direction
      Eigen::VectorXd dir = Eigen::VectorXd::Random(q.size());
      dir.normalize();
      auto distance = [&](const Eigen::VectorXd& qq) { return collision.Distances(qq)[pd.pair]; };
      const double plus = distance(q + h * dir), minus = distance(q - h * dir);
      if (std::max(plus, minus) >= kRadius) continue;  // left the query radius
      const double fd = (plus - minus) / (2 * h);
      const double an = pd.gradient.dot(dir);
      ++checked;
      if (std::abs(fd - an) <= 1e-3 + 1e-2 * std::abs(fd)) ++agreed;
    }
  }
  ASSERT_GT(checked, 100);
  // kinks (a box's closest feature switching) may sit inside ±h at a few poses
  EXPECT_GE(agreed, static_cast<int>(0.995 * checked)) << agreed << " of " << checked;
}

TEST_F(SelfCollisionTest, LeversBoundTheGradients) {
  SelfCollision collision(robot_, kRadius);
  std::mt19937 rng(11);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = RandomPose(rng);
    for (const PairDistance& pd : collision.Near(q, true)) {
      if (pd.distance_m < 0.0) continue;
      for (int j = 0; j < q.size(); ++j) {
        EXPECT_LE(std::abs(pd.gradient[j]), collision.levers()(pd.pair, j) + 1e-9)
            << collision.pairs()[pd.pair].name() << " " << robot_.joints()[j].name;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100);
}

// Two bodies on hinges: a 0.2 m box and a geom of `type`, turned by `euler`
// [deg], placed so that the true gap along x is `gap` [m].
RobotModel TwoGeoms(const std::string& type, const std::string& size, const std::string& euler, double gap) {
  auto xml = [&](double x) {
    return "<mujoco><size nuser_jnt='2'/><worldbody><body name='a'>"
           "<joint name='J0' type='hinge' axis='0 0 1' range='-1 1' limited='true' user='3 5'/>"
           "<geom type='box' size='0.1 0.1 0.1'/></body>"
           "<body name='b' pos='" + std::to_string(x) + " 0 0' euler='" + euler + "'>"
           "<joint name='J1' type='hinge' axis='0 0 1' range='-1 1' limited='true' user='3 5'/>"
           "<geom type='" + type + "' size='" + size + "'/></body></worldbody><actuator>"
           "<position joint='J0' kp='10' ctrlrange='-1 1' ctrllimited='true' forcerange='-5 5' forcelimited='true'/>"
           "<position joint='J1' kp='10' ctrlrange='-1 1' ctrllimited='true' forcerange='-5 5' forcelimited='true'/>"
           "</actuator></mujoco>";
  };
  // the geom's extent towards the box: its lowest x at body x = 0.3
  RobotModel probe = RobotModel::FromXmlString(xml(0.3), "probe");
  mjData* d = mj_makeData(probe.model());
  mj_kinematics(probe.model(), d);
  mjtNum aabb_low = 0.0;
  {
    // support of the geom along -x by dense directions is overkill: use
    // MuJoCo's own exact extent for these shapes via a far plane probe
    const int g = 1;
    const mjtNum* mat = d->geom_xmat + 9 * g;
    const mjtNum* sz = probe.model()->geom_size + 3 * g;
    const std::string t = type;
    mjtNum extent = 0.0;
    if (t == "sphere") extent = sz[0];
    else if (t == "capsule") extent = sz[0] + sz[1] * std::abs(mat[2]);
    else if (t == "box") extent = sz[0] * std::abs(mat[0]) + sz[1] * std::abs(mat[1]) + sz[2] * std::abs(mat[2]);
    else extent = sz[0] * std::sqrt(1 - mat[2] * mat[2]) + sz[1] * std::abs(mat[2]);  // cylinder
    aabb_low = d->geom_xpos[3 * g] - extent;
  }
  mj_deleteData(d);
  return RobotModel::FromXmlString(xml(0.3 - (aabb_low - 0.1) + gap), "two_geoms");
}

TEST(SelfCollisionGeometryTest, DistancesMatchKnownGaps) {
  const struct {
    const char* type;
    const char* size;
  } geoms[] = {{"sphere", "0.04"}, {"capsule", "0.03 0.05"}, {"box", "0.04 0.03 0.05"}, {"cylinder", "0.04 0.05"}};
  for (const auto& geom : geoms) {
    for (const char* euler : {"0 0 0", "0 0 45", "30 20 45"}) {
      for (double gap : {0.004, 0.012, 0.03}) {
        RobotModel robot = TwoGeoms(geom.type, geom.size, euler, gap);
        SelfCollision collision(robot, kRadius);
        ASSERT_EQ(collision.pairs().size(), 1u);
        const Eigen::VectorXd d = collision.Distances(Eigen::VectorXd::Zero(robot.num_joints()));
        EXPECT_NEAR(d[0], gap, 1e-6) << geom.type << " euler " << euler << " gap " << gap;
      }
    }
  }
  // signed for round shapes: a sphere 3 mm into the box
  RobotModel robot = TwoGeoms("sphere", "0.04", "0 0 0", -0.003);
  SelfCollision collision(robot, kRadius);
  EXPECT_NEAR(collision.Distances(Eigen::VectorXd::Zero(2))[0], -0.003, 1e-9);
}

// MuJoCo's distances on random poses of HRP-2: with geom margins at the
// query radius, `margins`; else the replay's model, where a reported
// contact is what stops the replay.
struct MujocoDistances {
  std::vector<Eigen::VectorXd> poses;
  std::vector<Eigen::VectorXd> distances;  // per pose, per pair; kRadius when not reported
};
MujocoDistances RandomMujocoDistances(const RobotModel& robot, const SelfCollision& collision, bool margins,
                                      const std::function<Eigen::VectorXd()>& pose, int count) {
  mjModel* m = mj_copyModel(nullptr, robot.model());
  m->nconmax = 20000;
  for (int g = 0; g < m->ngeom; ++g) m->geom_margin[g] = margins ? kRadius : 0.0;
  mjData* d = mj_makeData(m);
  MujocoDistances out;
  for (int trial = 0; trial < count; ++trial) {
    const Eigen::VectorXd q = pose();
    mju_copy(d->qpos, m->qpos0, m->nq);
    for (int j = 0; j < robot.num_joints(); ++j) d->qpos[robot.joints()[j].qpos_adr] = q[j];
    mj_kinematics(m, d);
    mj_collision(m, d);
    Eigen::VectorXd theirs = Eigen::VectorXd::Constant(static_cast<int>(collision.pairs().size()), kRadius);
    for (int c = 0; c < d->ncon; ++c)
      for (size_t p = 0; p < collision.pairs().size(); ++p) {
        const CollisionPair& pair = collision.pairs()[p];
        const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
        if ((pair.geom1 == g1 && pair.geom2 == g2) || (pair.geom1 == g2 && pair.geom2 == g1))
          theirs[p] = std::min(theirs[p], d->contact[c].dist);
      }
    out.poses.push_back(q);
    out.distances.push_back(theirs);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return out;
}

// Where MuJoCo 2.2.2's own distance is exact (a sphere or a capsule against
// anything), it agrees with SelfCollision within 0.5 mm. (Box-box halves a
// corner-face gap, see DistancesMatchKnownGaps; cylinders go through MPR,
// whose depth on margin-inflated shapes is off by several mm.)
TEST_F(SelfCollisionTest, AgreesWithMujocoWhereMujocoIsExact) {
  SelfCollision collision(robot_, kRadius);
  std::mt19937 rng(9);
  const MujocoDistances mujoco = RandomMujocoDistances(robot_, collision, true, [&] { return RandomPose(rng); }, 400);
  const mjModel* m = robot_.model();
  int round = 0;
  for (size_t i = 0; i < mujoco.poses.size(); ++i) {
    const Eigen::VectorXd mine = collision.Distances(mujoco.poses[i]);
    for (size_t p = 0; p < collision.pairs().size(); ++p) {
      const CollisionPair& pair = collision.pairs()[p];
      const int t1 = m->geom_type[pair.geom1], t2 = m->geom_type[pair.geom2];
      const bool is_round = t1 == mjGEOM_SPHERE || t1 == mjGEOM_CAPSULE || t2 == mjGEOM_SPHERE || t2 == mjGEOM_CAPSULE;
      const double theirs = mujoco.distances[i][p];
      if (!is_round || !(theirs > 0.0 && theirs < kRadius - 1e-3)) continue;
      EXPECT_NEAR(mine[p], theirs, 5e-4) << pair.name();
      ++round;
    }
  }
  EXPECT_GT(round, 100);
}

// The replay's contacts (MuJoCo at margin 0) are exactly the pairs
// SelfCollision finds penetrating, up to 1 mm either way.
TEST_F(SelfCollisionTest, PenetrationIsWhatTheReplayCollides) {
  SelfCollision collision(robot_, kRadius);
  std::mt19937 rng(13);
  const MujocoDistances replay = RandomMujocoDistances(robot_, collision, false, [&] { return RandomPose(rng); }, 1000);
  int touching = 0, clear = 0;
  for (size_t i = 0; i < replay.poses.size(); ++i) {
    const Eigen::VectorXd mine = collision.Distances(replay.poses[i]);
    for (size_t p = 0; p < collision.pairs().size(); ++p) {
      const bool contact = replay.distances[i][p] < kRadius;
      if (mine[p] < -1e-3) {
        EXPECT_TRUE(contact) << collision.pairs()[p].name() << " at " << mine[p] << " m";
        ++touching;
      } else if (mine[p] > 1e-3) {
        EXPECT_FALSE(contact) << collision.pairs()[p].name() << " at " << mine[p] << " m";
        ++clear;
      }
    }
  }
  EXPECT_GT(touching, 100);
  EXPECT_GT(clear, 1000);
}

TEST(SelfCollisionGeometryTest, RejectsANonPositiveRadius) {
  EXPECT_THROW(
      {
        RobotModel robot = RobotModel::Load(kDefaultModelPath);
        SelfCollision collision(robot, 0.0);
      },
      std::invalid_argument);
}

}  // namespace
}  // namespace odori
