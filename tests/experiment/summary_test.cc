#include "experiment/summary.h"

#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fit/fit.h"

namespace odori {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(VerdictTest, PassNeedsFeasibleCertifiedAndCompleted) {
  FitResult fit;
  ReplayResult replay;
  replay.completed = true;
  std::vector<std::string> reasons;
  EXPECT_TRUE(Verdict(fit, replay, &reasons));
  EXPECT_TRUE(reasons.empty());
}

TEST(VerdictTest, ReasonsListEveryCauseOnce) {
  FitResult fit;
  fit.certificate.all_met = false;
  const Violation velocity{"RARM_JOINT0", LimitKind::kVelocity, 4.8, 4.0, 1.2, 1.0};
  const Violation torque{"RARM_JOINT3", LimitKind::kTorque, 55.0, 50.0, 1.1, 2.0};
  fit.certificate.violations = {velocity, torque};
  // the solver missed the velocity limit: listed once, as infeasible
  fit.infeasible = {"infeasible: " + ViolationText(velocity)};
  fit.solver_missed = {velocity};
  ReplayResult replay;
  replay.completed = false;
  replay.stop = StopEvent{3.405, "RARM_JOINT3", 0.0712, 0.0485, "tracking error"};
  std::vector<std::string> reasons;
  EXPECT_FALSE(Verdict(fit, replay, &reasons));
  EXPECT_THAT(reasons, ElementsAre("infeasible: RARM_JOINT0 velocity 1.2x limit at t=1.000 s",
                                   "limit not certified: RARM_JOINT3 torque 1.1x limit at t=2.000 s",
                                   "servo stop: RARM_JOINT3 tracking error 0.0712 rad > threshold 0.0485 rad at t=3.405 s"));
}

// The demo's stop without the collision limit: the right finger in the left palm.
StopEvent PalmsSelfContact() {
  StopEvent stop;
  stop.time_s = 6.41;
  stop.reason = "self-contact";
  stop.body1 = "RARM_LINK5";
  stop.body2 = "LARM_LINK5";
  return stop;
}

TEST(VerdictTest, SelfContactIsAReasonNamingBothLinksAndTheTime) {
  FitResult fit;
  ReplayResult replay;
  replay.stop = PalmsSelfContact();
  std::vector<std::string> reasons;
  EXPECT_FALSE(Verdict(fit, replay, &reasons));
  EXPECT_THAT(reasons, ElementsAre("self-contact: RARM_LINK5 with LARM_LINK5 at t=6.410 s"));
}

TEST(VerdictTest, SimulatorFailureIsAReason) {
  FitResult fit;
  ReplayResult replay;
  replay.stop = StopEvent{0.5, "", 0.0, 0.0, "MuJoCo warning: Nan, Inf or huge value in QACC"};
  std::vector<std::string> reasons;
  EXPECT_FALSE(Verdict(fit, replay, &reasons));
  EXPECT_THAT(reasons, ElementsAre(HasSubstr("replay stopped at t=0.500 s: MuJoCo warning")));
}

class SummaryJsonTest : public ::testing::Test {
 protected:
  void SetUp() override {
    config_.name = "t";
    config_.model = "models/hrp2_upper.xml";
    robot_ = std::make_unique<RobotModel>(RobotModel::Load("models/hrp2_upper.xml"));
    motion_.trajectory.joint_names = {"RARM_JOINT0"};
    motion_.trajectory.angles = Eigen::MatrixXd::Zero(41, 1);
    motion_.dialect = "builtin:demo";
    fit_.spline = CubicSpline(0.0, 0.2, {"RARM_JOINT0"}, Eigen::MatrixXd::Zero(4, 1));
    JointCertificate jc;
    jc.joint = "RARM_JOINT0";
    jc.angle = LimitCheck{true, 0.5, 1.0, 0.5, 0.1, true};
    jc.velocity = LimitCheck{true, 2.0, 4.0, 0.5, 0.2, true};
    jc.torque.enabled = false;
    fit_.certificate.joints = {jc};
    replay_.completed = true;
    replay_.joints = {JointReplayStats{"RARM_JOINT0", 0.01, 0.08, 0.125, 5.0, 160.3, 0.031, true}};
    record_.config = &config_;
    record_.robot = robot_.get();
    record_.retarget = &motion_;
    record_.base_fit = &fit_;
    record_.final_fit = &fit_;
    record_.refine_levels = &levels_;
    record_.replay = &replay_;
    record_.pass = true;
  }
  ExperimentConfig config_;
  std::unique_ptr<RobotModel> robot_;
  RetargetResult motion_;
  FitResult fit_;
  std::vector<RefineLevel> levels_;
  ReplayResult replay_;
  RunRecord record_;
};

TEST_F(SummaryJsonTest, HasTheContractNames) {
  record_.timings_s = {{"retarget", 0.1}, {"fit", 1.5}};
  const nlohmann::json j = nlohmann::json::parse(SummaryJson(record_));
  EXPECT_EQ(j["verdict"], "pass");
  EXPECT_TRUE(j["reasons"].is_array());
  EXPECT_EQ(j["fit"]["solver"], "ipopt");  // the default
  EXPECT_EQ(j["refine"]["refit_solver"], "ipopt");  // auto: the fit's own solver, collision or not
  EXPECT_TRUE(j["fit"]["rms_error_rad"].is_number());
  EXPECT_TRUE(j["fit"]["max_error_rad"].is_number());
  EXPECT_EQ(j["limits"]["RARM_JOINT0"]["angle"], 0.5);
  EXPECT_EQ(j["limits"]["RARM_JOINT0"]["velocity"], 0.5);
  EXPECT_TRUE(j["limits"]["RARM_JOINT0"]["torque"].is_null());
  EXPECT_TRUE(j["limits"]["RARM_JOINT0"]["acceleration"].is_null());
  EXPECT_EQ(j["certificate"]["joints"]["RARM_JOINT0"]["velocity"]["peak"], 2.0);
  EXPECT_EQ(j["replay"]["completed"], true);
  EXPECT_TRUE(j["replay"]["stop"].is_null());
  EXPECT_EQ(j["replay"]["max_tracking_error_rad"]["RARM_JOINT0"], 0.01);
  EXPECT_EQ(j["replay"]["error_ratio"]["RARM_JOINT0"], 0.125);
  EXPECT_EQ(j["timings_s"]["fit"], 1.5);
  EXPECT_EQ(j["clip"], "builtin:demo");
}

TEST_F(SummaryJsonTest, OnlyTimingsDependOnTime) {
  record_.timings_s = {{"fit", 1.0}};
  record_.refine_level_times_s = {0.5};
  nlohmann::json a = nlohmann::json::parse(SummaryJson(record_));
  record_.timings_s = {{"fit", 2.0}};
  record_.refine_level_times_s = {0.7};
  nlohmann::json b = nlohmann::json::parse(SummaryJson(record_));
  EXPECT_NE(a, b);
  a.erase("timings_s");
  b.erase("timings_s");
  EXPECT_EQ(a, b);
}

TEST_F(SummaryJsonTest, ViolationsAreTypedFindingsWithTheirText) {
  const Violation torque{"RARM_JOINT3", LimitKind::kTorque, 55.0, 50.0, 1.1, 2.0};
  const Violation contact{"RARM_palm|LARM_palm", LimitKind::kCollision, -0.002, 0.01,
                          std::numeric_limits<double>::infinity(), 6.415};
  fit_.certificate.all_met = false;
  fit_.certificate.violations = {torque, contact};
  const nlohmann::json j = nlohmann::json::parse(SummaryJson(record_));
  const nlohmann::json& v = j["certificate"]["violations"];
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0]["subject"], "RARM_JOINT3");
  EXPECT_EQ(v[0]["kind"], "torque");
  EXPECT_EQ(v[0]["peak"], 55.0);
  EXPECT_EQ(v[0]["limit"], 50.0);
  EXPECT_EQ(v[0]["ratio"], 1.1);
  EXPECT_EQ(v[0]["time_s"], 2.0);
  EXPECT_EQ(v[0]["text"], "RARM_JOINT3 torque 1.1x limit at t=2.000 s");
  EXPECT_EQ(v[1]["kind"], "collision");
  EXPECT_TRUE(v[1]["ratio"].is_null());  // past contact: no finite ratio, and JSON has no infinity
  EXPECT_EQ(v[1]["text"], "self-collision RARM_palm|LARM_palm distance -0.002 m below the margin 0.01 m at t=6.415 s");
}

TEST_F(SummaryJsonTest, RefineLevelsSayWhetherTheyWereKeptAndWhy) {
  RefineLevel kept;
  kept.level = 1;
  kept.note = "refit broke RARM_JOINT0 torque 1.5x limit at t=1 s; blended back piece by piece";
  RefineLevel rejected;
  rejected.level = 2;
  rejected.accepted = false;
  rejected.note = "rejected: RMS error rose from 0.1 to 0.2 rad";
  levels_ = {kept, rejected};
  const nlohmann::json j = nlohmann::json::parse(SummaryJson(record_));
  ASSERT_EQ(j["refine"]["levels"].size(), 2u);
  EXPECT_EQ(j["refine"]["levels"][0]["accepted"], true);
  EXPECT_EQ(j["refine"]["levels"][0]["note"], kept.note);
  EXPECT_EQ(j["refine"]["levels"][1]["accepted"], false);
  EXPECT_EQ(j["refine"]["levels"][1]["note"], rejected.note);
}

TEST_F(SummaryJsonTest, StopIsWrittenWithItsFields) {
  replay_.completed = false;
  replay_.stop = StopEvent{1.25, "RARM_JOINT0", 0.09, 0.08, "tracking error"};
  const nlohmann::json j = nlohmann::json::parse(SummaryJson(record_));
  EXPECT_EQ(j["replay"]["stop"]["time_s"], 1.25);
  EXPECT_EQ(j["replay"]["stop"]["joint"], "RARM_JOINT0");
  EXPECT_EQ(j["replay"]["stop"]["error_rad"], 0.09);
  EXPECT_EQ(j["replay"]["stop"]["threshold_rad"], 0.08);
}

TEST_F(SummaryJsonTest, SelfContactStopNamesBothLinks) {
  replay_.completed = false;
  replay_.stop = PalmsSelfContact();
  replay_.contacts = {ContactEvent{6.41, "RARM_LINK5", "LARM_LINK5", "RARM_palm", "LARM_palm"}};
  const nlohmann::json j = nlohmann::json::parse(SummaryJson(record_));
  EXPECT_EQ(j["replay"]["stop"]["reason"], "self-contact");
  EXPECT_EQ(j["replay"]["stop"]["body1"], "RARM_LINK5");
  EXPECT_EQ(j["replay"]["stop"]["body2"], "LARM_LINK5");
  EXPECT_EQ(j["replay"]["stop"]["joint"], "");
  EXPECT_EQ(j["replay"]["stop"]["time_s"], 6.41);
  EXPECT_EQ(j["replay"]["contacts"][0]["body1"], "RARM_LINK5");
}

}  // namespace
}  // namespace odori
