// Issue 13's demo check through the whole pipeline: the demo's right finger
// goes into the left palm at 6.41 s. With the self-collision limit (the
// demo's 1 cm) the replay passes that moment with no contact; with
// fit.limits.collision.margin_m=null it stops there with a self-contact of
// the two palms. 7 s of the clip, level 0, no render.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiment/pipeline.h"

namespace odori {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

nlohmann::json RunDemo(const std::string& margin, const std::string& out) {
  ExperimentConfig config = LoadConfig(
      "experiments/demo.yaml", {ParseOverride("motion.duration_s=7"), ParseOverride("refine.levels=0"),
                                ParseOverride("fit.limits.collision.margin_m=" + margin)});
  ApplyRunModes(config, false, true);
  RunOptions options;
  options.out_dir = out;
  const RunOutcome outcome = RunExperiment(config, options);
  std::ifstream in(fs::path(out) / "summary.json");
  nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_EQ(outcome.pass, summary["verdict"] == "pass");
  return summary;
}

class DemoCollisionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("odori_demo_collision_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(DemoCollisionTest, TheLimitKeepsThePalmsApartAndTheReplayCompletes) {
  const nlohmann::json s = RunDemo("0.01", (root_ / "on").string());
  EXPECT_EQ(s["verdict"], "pass") << s["reasons"].dump();
  EXPECT_TRUE(s["replay"]["completed"].get<bool>());
  EXPECT_TRUE(s["replay"]["contacts"].empty()) << s["replay"]["contacts"].dump();
  EXPECT_TRUE(s["limits"]["collision"]["met"].get<bool>());
  EXPECT_GE(s["limits"]["collision"]["min_distance_m"].get<double>(), 0.01 - 1e-6);
}

TEST_F(DemoCollisionTest, WithoutTheLimitTheReplayStopsAtTheSelfContact) {
  const nlohmann::json s = RunDemo("null", (root_ / "off").string());
  EXPECT_EQ(s["verdict"], "fail");
  const nlohmann::json& stop = s["replay"]["stop"];
  EXPECT_EQ(stop["reason"], "self-contact") << stop.dump();
  const std::string bodies = stop["body1"].get<std::string>() + " " + stop["body2"].get<std::string>();
  EXPECT_THAT(bodies, HasSubstr("RARM_LINK5"));
  EXPECT_THAT(bodies, HasSubstr("LARM_LINK5"));
  EXPECT_NEAR(stop["time_s"].get<double>(), 6.41, 0.05);
  EXPECT_THAT(s["reasons"].dump(), HasSubstr("self-contact"));
  // at level 0 the reference passes the palms 2 mm apart: closer than the
  // servo's tracking error keeps them
  EXPECT_LT(s["limits"]["collision"]["min_distance_m"].get<double>(), 0.01);
}

}  // namespace
}  // namespace odori
