#include "experiment/spline_json.h"

#include <unistd.h>

#include <filesystem>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace odori {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr int kSeed = 20051;
constexpr int kSampleTimes = 97;

CubicSpline RandomSpline(std::mt19937& rng, int points, int joints) {
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  Eigen::MatrixXd p(points, joints);
  for (int i = 0; i < points; ++i)
    for (int j = 0; j < joints; ++j) p(i, j) = value(rng);
  std::vector<std::string> names;
  for (int j = 0; j < joints; ++j) names.push_back("J" + std::to_string(j));
  return CubicSpline(0.0, 0.2, names, p);
}

TEST(SplineJsonTest, FollowsTheDesignFormatExactly) {
  const CubicSpline spline(0.0, 0.2, {"RARM_JOINT0", "RARM_JOINT1"},
                           (Eigen::MatrixXd(4, 2) << 0.1, 1, 0.1, 2, 0.1, 3, 0.1, 4).finished());
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(SplineJson(spline));
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"format", "t0_s", "knot_period_s", "joints", "control_points"}));
  EXPECT_EQ(j["format"], "odori-spline/1");
  EXPECT_EQ(j["t0_s"], 0.0);
  EXPECT_EQ(j["knot_period_s"], 0.2);
  EXPECT_EQ(j["joints"], nlohmann::ordered_json({"RARM_JOINT0", "RARM_JOINT1"}));
  EXPECT_EQ(j["control_points"]["RARM_JOINT1"], nlohmann::ordered_json({1.0, 2.0, 3.0, 4.0}));
}

TEST(SplineJsonTest, RoundTripIsBitExactAndTheCurveUnchanged) {
  std::mt19937 rng(kSeed);
  const CubicSpline spline = RandomSpline(rng, 23, 5);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("odori_spline_json_" + std::to_string(::getpid()) + ".json")).string();
  WriteSplineJson(spline, path);
  const CubicSpline back = ReadSplineJson(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.joint_names(), spline.joint_names());
  EXPECT_EQ(back.t0_s(), spline.t0_s());
  EXPECT_EQ(back.knot_period_s(), spline.knot_period_s());
  ASSERT_EQ(back.control_points().rows(), spline.control_points().rows());
  EXPECT_TRUE((back.control_points().array() == spline.control_points().array()).all());
  // the curve itself: identical values at many times
  std::uniform_real_distribution<double> time(spline.t0_s(), spline.end_time_s());
  for (int k = 0; k < kSampleTimes; ++k) {
    const double t = time(rng);
    for (int j = 0; j < spline.num_joints(); ++j) {
      EXPECT_EQ(back.Value(j, t), spline.Value(j, t));
      EXPECT_EQ(back.Velocity(j, t), spline.Velocity(j, t));
    }
  }
}

TEST(SplineJsonTest, MalformedFilesNameTheField) {
  auto error = [](const std::string& text) {
    try {
      ParseSplineJson(text, "s.json");
    } catch (const SplineFormatError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string good_tail = R"("t0_s": 0, "knot_period_s": 0.2, "joints": ["A"], "control_points": {"A": [0, 0, 0, 0]}})";
  EXPECT_THAT(error("{"), HasSubstr("s.json: not JSON"));
  EXPECT_THAT(error(R"({"format": "odori-spline/2", )" + good_tail),
              HasSubstr("s.json: format = \"odori-spline/2\" must be \"odori-spline/1\""));
  EXPECT_THAT(error(R"({"format": "odori-spline/1", "t0_s": 0, "knot_period_s": 0, "joints": ["A"], "control_points": {"A": [0,0,0,0]}})"),
              HasSubstr("knot_period_s = 0 must be > 0"));
  EXPECT_THAT(error(R"({"format": "odori-spline/1", "t0_s": 0, "knot_period_s": 0.2, "joints": ["A", "B"], "control_points": {"A": [0,0,0,0], "C": [0,0,0,0]}})"),
              HasSubstr("control_points.B is missing"));
  EXPECT_THAT(error(R"({"format": "odori-spline/1", "t0_s": 0, "knot_period_s": 0.2, "joints": ["A"], "control_points": {"A": [0,0,0]}})"),
              HasSubstr("control_points.A has 3 points, needs >= 4"));
  EXPECT_THAT(error(R"({"format": "odori-spline/1", "t0_s": 0, "knot_period_s": 0.2, "joints": ["A", "B"], "control_points": {"A": [0,0,0,0], "B": [0,0,0,0,0]}})"),
              HasSubstr("control_points.B has 5 points, A has 4"));
  EXPECT_THAT(error(R"({"format": "odori-spline/1", "t0_s": 0, "knot_period_s": 0.2, "joints": ["A"], "control_points": {"A": [0,"x",0,0]}})"),
              HasSubstr("control_points.A[1] must be a finite number"));
  EXPECT_THAT([] { ReadSplineJson("/nonexistent/spline.json"); },
              ThrowsMessage<SplineFormatError>(HasSubstr("/nonexistent/spline.json: cannot read")));
}

}  // namespace
}  // namespace odori
