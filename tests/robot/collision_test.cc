// Collision geometry of models/hrp2_upper.xml: nothing touches in the rest
// poses; an arm can hit the torso, the head and the other arm.
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <mujoco/mujoco.h>

#include "robot/mujoco_test_fixture.h"
#include "robot/robot_model.h"

namespace odori {
namespace {

constexpr int kGridPoints = 5;  // per chest/head joint in the rest-pose sweep

class CollisionTest : public testing::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    data_ = mj_makeData(robot_.model());
  }
  void TearDown() override {
    ExpectNoDataWarnings(data_);
    mj_deleteData(data_);
    MujocoTest::TearDown();
  }
  // Sets the named joints (others zero) and returns the contacting body pairs.
  std::set<std::pair<std::string, std::string>> Contacts(const std::vector<std::pair<const char*, double>>& pose) {
    const mjModel* m = robot_.model();
    mju_zero(data_->qpos, m->nq);
    for (const auto& [name, angle] : pose) data_->qpos[robot_.Joint(name).qpos_adr] = angle;
    mj_forward(m, data_);
    std::set<std::pair<std::string, std::string>> pairs;
    for (int c = 0; c < data_->ncon; ++c) {
      std::string a = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[data_->contact[c].geom1]);
      std::string b = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[data_->contact[c].geom2]);
      if (b < a) std::swap(a, b);
      pairs.insert({a, b});
    }
    return pairs;
  }
  static bool Touches(const std::set<std::pair<std::string, std::string>>& pairs, const std::string& prefix_a,
                      const std::string& body_b) {
    for (const auto& [a, b] : pairs) {
      if ((a.rfind(prefix_a, 0) == 0 && b == body_b) || (b.rfind(prefix_a, 0) == 0 && a == body_b)) return true;
    }
    return false;
  }

  RobotModel robot_ = RobotModel::Load(kDefaultModelPath);
  mjData* data_ = nullptr;
};

TEST_F(CollisionTest, ZeroPoseHasNoContacts) { EXPECT_TRUE(Contacts({}).empty()); }

TEST_F(CollisionTest, HangingArmsNeverTouchWhileChestAndHeadSweepTheirRanges) {
  auto grid = [](const JointInfo& j, int k) { return j.range_lower + j.range() * k / (kGridPoints - 1); };
  const JointInfo& c0 = robot_.Joint("CHEST_JOINT0");
  const JointInfo& c1 = robot_.Joint("CHEST_JOINT1");
  const JointInfo& h0 = robot_.Joint("HEAD_JOINT0");
  const JointInfo& h1 = robot_.Joint("HEAD_JOINT1");
  for (int a = 0; a < kGridPoints; ++a)
    for (int b = 0; b < kGridPoints; ++b)
      for (int c = 0; c < kGridPoints; ++c)
        for (int d = 0; d < kGridPoints; ++d) {
          const auto pairs = Contacts({{"CHEST_JOINT0", grid(c0, a)}, {"CHEST_JOINT1", grid(c1, b)},
                                       {"HEAD_JOINT0", grid(h0, c)}, {"HEAD_JOINT1", grid(h1, d)}});
          EXPECT_TRUE(pairs.empty()) << "chest " << grid(c0, a) << " " << grid(c1, b) << " head " << grid(h0, c)
                                     << " " << grid(h1, d) << ": " << pairs.size() << " contacting pairs";
        }
}

TEST_F(CollisionTest, ForearmAcrossTheBodyHitsTheChest) {
  const auto pairs = Contacts({{"RARM_JOINT1", 0.17}, {"RARM_JOINT2", 1.6}, {"RARM_JOINT3", -2.3}});
  EXPECT_TRUE(Touches(pairs, "RARM_LINK", "CHEST_LINK1"));
}

TEST_F(CollisionTest, RaisedHandHitsTheHead) {
  const auto pairs = Contacts({{"RARM_JOINT0", -2.6}, {"RARM_JOINT2", 1.2}, {"RARM_JOINT3", -2.0}});
  EXPECT_TRUE(Touches(pairs, "RARM_LINK", "HEAD_LINK1"));
}

TEST_F(CollisionTest, CrossedForearmsHitEachOther) {
  const auto pairs = Contacts({{"RARM_JOINT0", -1.57}, {"RARM_JOINT2", 1.6}, {"RARM_JOINT3", -1.2},
                               {"LARM_JOINT0", -1.57}, {"LARM_JOINT2", -1.6}, {"LARM_JOINT3", -1.2}});
  bool arms = false;
  for (const auto& [a, b] : pairs) arms |= (a.rfind("LARM", 0) == 0 && b.rfind("RARM", 0) == 0);
  EXPECT_TRUE(arms);
}

}  // namespace
}  // namespace odori
