#include "experiment/result_files.h"

#include <unistd.h>

#include <filesystem>
#include <memory>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace odori {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr double kExact = 1e-12;          // analytic spline derivatives
constexpr double kCentralDifference = 1e-9;  // central differences of a line or parabola

// τ = 1 q + 2 q̇ + 3 q̈ per joint: an analytic model the table must reproduce.
class LinearDynamics : public InverseDynamics {
 public:
  explicit LinearDynamics(int n) : n_(n) {}
  int num_joints() const override { return n_; }
  Eigen::VectorXd Compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) override {
    return q + 2.0 * qd + 3.0 * qdd;
  }
  Eigen::MatrixXd MassMatrix(const Eigen::VectorXd&) override { return 3.0 * Eigen::MatrixXd::Identity(n_, n_); }
  std::unique_ptr<InverseDynamics> Clone() const override { return std::make_unique<LinearDynamics>(n_); }

 private:
  int n_;
};

// Control points on a line make q(t) linear in the interior spans.
CubicSpline LineSpline() {
  Eigen::MatrixXd p(8, 2);
  for (int i = 0; i < 8; ++i) {
    p(i, 0) = 0.1 * i;  // slope 0.1 / T
    p(i, 1) = 0.5;      // constant
  }
  return CubicSpline(0.0, 0.2, {"A", "B"}, p);
}

JointTrajectory Samples(int n, std::vector<std::string> names) {
  JointTrajectory t;
  t.joint_names = std::move(names);
  t.angles = Eigen::MatrixXd::Zero(n, static_cast<int>(t.joint_names.size()));
  return t;
}

TEST(ResultFilesTest, SampleSplineUsesTheTimesOfTheReference) {
  const CubicSpline spline = LineSpline();
  const JointTrajectory s = SampleSpline(spline, Samples(201, {"A", "B"}));
  ASSERT_EQ(s.num_samples(), 201);
  EXPECT_EQ(s.joint_names, spline.joint_names());
  for (int i = 0; i < s.num_samples(); i += 17) EXPECT_EQ(s.angles(i, 0), spline.Value(0, s.time(i)));
}

TEST(ResultFilesTest, DynamicsTableMatchesAnAnalyticModel) {
  const CubicSpline spline = LineSpline();
  // raw: q_A = 2 t^2 (q̇ = 4t, q̈ = 4), q_B absent from the model
  JointTrajectory raw = Samples(201, {"A", "B"});
  for (int i = 0; i < raw.num_samples(); ++i) raw.angles(i, 0) = 2.0 * raw.time(i) * raw.time(i);
  LinearDynamics dynamics(1);
  const CsvTable table = DynamicsTable(spline, raw, {"A"}, dynamics);
  ASSERT_EQ(table.columns.size(), 13u);
  EXPECT_EQ(table.columns[1], "A_vel");
  EXPECT_EQ(table.columns[6], "A_tau_raw");
  for (int i = 5; i < 195; i += 13) {
    const double t = raw.time(i);
    const double q = spline.Value(0, t), qd = spline.Velocity(0, t), qdd = spline.Acceleration(0, t);
    EXPECT_NEAR(table.values(i, table.Column("A_vel")), qd, kExact);
    EXPECT_NEAR(table.values(i, table.Column("A_tau")), q + 2 * qd + 3 * qdd, kExact);
    EXPECT_NEAR(table.values(i, table.Column("A_vel_raw")), 4.0 * t, kCentralDifference);
    EXPECT_NEAR(table.values(i, table.Column("A_acc_raw")), 4.0, 1e-6);
    EXPECT_NEAR(table.values(i, table.Column("A_tau_raw")), 2 * t * t + 8 * t + 12, 1e-5);
    EXPECT_EQ(table.values(i, table.Column("B_tau")), 0.0);  // not in the model
  }
}

TEST(ResultFilesTest, ReplayCsvRoundTrip) {
  ReplayResult replay;
  replay.joint_names = {"A", "B"};
  replay.time_s = Eigen::VectorXd::LinSpaced(5, 0.0, 0.02);
  replay.commanded = Eigen::MatrixXd::Random(5, 2);
  replay.actual = Eigen::MatrixXd::Random(5, 2);
  replay.torque = Eigen::MatrixXd::Random(5, 2);
  const CsvTable table = ReplayTable(replay);
  EXPECT_EQ(table.columns, (std::vector<std::string>{"time_s", "A_cmd", "A_act", "A_tau", "B_cmd", "B_act", "B_tau"}));
  const std::string path = (fs::temp_directory_path() / ("odori_replay_" + std::to_string(::getpid()) + ".csv")).string();
  WriteCsv(table, path);
  const ReplayTrack track = ReadReplayCsv(path);
  EXPECT_EQ(track.joint_names, replay.joint_names);
  EXPECT_TRUE((track.commanded.array() == replay.commanded.array()).all());
  EXPECT_TRUE((track.actual.array() == replay.actual.array()).all());
  EXPECT_TRUE((track.torque.array() == replay.torque.array()).all());
  // a joint without its _act column is an error naming it
  CsvTable broken = table;
  broken.columns[2] = "A_other";
  WriteCsv(broken, path);
  EXPECT_THAT([&] { ReadReplayCsv(path); }, ::testing::ThrowsMessage<CsvError>(HasSubstr("joint A lacks its _act")));
  fs::remove(path);
}

TEST(ResultFilesTest, TrajectoryTableRoundTrip) {
  JointTrajectory t = Samples(3, {"A"});
  t.angles << 0.1, 0.2, 0.3;
  const JointTrajectory back = TrajectoryFromTable(TrajectoryTable(t), "x.csv");
  EXPECT_EQ(back.joint_names, t.joint_names);
  EXPECT_EQ(back.angles, t.angles);
  EXPECT_DOUBLE_EQ(back.rate_hz, 200.0);
}

}  // namespace
}  // namespace odori
