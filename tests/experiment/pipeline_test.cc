// The whole pipeline on the built-in demo (real retarget, Ceres fit, MuJoCo
// replay, matplotlib plots; no render): the files of DESIGN.md §3 exist, the
// index lists the run, and two runs give the same bytes apart from timings.
#include "experiment/pipeline.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiment/spline_json.h"

namespace odori {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class PipelineTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(fs::temp_directory_path() / ("odori_pipeline_test_" + std::to_string(::getpid())));
    fs::remove_all(*root_);
    // a short, cheap demo run: 1.5 s of clip, one refinement level
    ExperimentConfig config = LoadConfig("experiments/demo.yaml", {ParseOverride("motion.duration_s=1.5"),
                                                                    ParseOverride("refine.levels=1")});
    ApplyRunModes(config, false, true);
    for (const char* name : {"a", "b"}) {
      RunOptions options;
      options.out_dir = (*root_ / name).string();
      outcomes_[name[0] - 'a'] = new RunOutcome(RunExperiment(config, options));
    }
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
    delete outcomes_[0];
    delete outcomes_[1];
  }
  static fs::path* root_;
  static RunOutcome* outcomes_[2];
};
fs::path* PipelineTest::root_ = nullptr;
RunOutcome* PipelineTest::outcomes_[2] = {nullptr, nullptr};

TEST_F(PipelineTest, WritesEveryResultFileAndRenamesWhenComplete) {
  const fs::path dir = *root_ / "a";
  EXPECT_EQ(outcomes_[0]->results_dir, dir.string());
  for (const char* file : {"summary.json", "spline.json", "reference_raw.csv", "reference.csv", "dynamics.csv",
                           "replay.csv", "config.resolved.yaml", "retarget.json", "plots/RARM_JOINT0.png",
                           "plots/RARM_JOINT3.png"})
    EXPECT_TRUE(fs::is_regular_file(dir / file)) << file;
  for (const auto& entry : fs::directory_iterator(*root_))
    EXPECT_THAT(entry.path().filename().string(), ::testing::Not(HasSubstr(".tmp-")));
  EXPECT_FALSE(fs::exists(dir / "video.mp4"));  // --no-render
}

TEST_F(PipelineTest, SummaryAgreesWithTheOutcomeAndHasEveryTiming) {
  const nlohmann::json s = nlohmann::json::parse(Slurp(*root_ / "a" / "summary.json"));
  EXPECT_EQ(s["verdict"], outcomes_[0]->pass ? "pass" : "fail");
  EXPECT_EQ(s["reasons"].size(), outcomes_[0]->reasons.size());
  for (const char* stage : {"retarget", "fit", "refine", "replay", "render", "report", "total"})
    EXPECT_TRUE(s["timings_s"][stage].is_number()) << stage;
  EXPECT_EQ(s["limits"].size(), 19u);  // 18 joints and the self-collision limit
  EXPECT_TRUE(s["limits"]["collision"]["min_distance_m"].is_number());  // every joint of the model is certified
  EXPECT_EQ(s["fit"]["solver"], "ipopt");  // the default
  // the spline covers the reference and every joint of it
  const CubicSpline spline = ReadSplineJson((*root_ / "a" / "spline.json").string());
  EXPECT_EQ(spline.num_joints(), 18);
  EXPECT_GE(spline.end_time_s(), 1.5 - 1e-9);
}

TEST_F(PipelineTest, ResolvedConfigReproducesTheRun) {
  const ExperimentConfig back = LoadConfig((*root_ / "a" / "config.resolved.yaml").string());
  EXPECT_EQ(back.name, "demo");
  ASSERT_TRUE(back.motion.duration_s.has_value());
  EXPECT_EQ(*back.motion.duration_s, 1.5);
  EXPECT_EQ(back.refine.levels, 1);
  EXPECT_FALSE(back.render.enabled);
}

TEST_F(PipelineTest, TwoRunsGiveTheSameBytesApartFromTimings) {
  for (const char* file : {"spline.json", "reference_raw.csv", "reference.csv", "dynamics.csv", "replay.csv",
                           "config.resolved.yaml", "retarget.json", "plots/RARM_JOINT0.png"})
    EXPECT_EQ(Slurp(*root_ / "a" / file), Slurp(*root_ / "b" / file)) << file;
  nlohmann::json a = nlohmann::json::parse(Slurp(*root_ / "a" / "summary.json"));
  nlohmann::json b = nlohmann::json::parse(Slurp(*root_ / "b" / "summary.json"));
  a.erase("timings_s");
  b.erase("timings_s");
  EXPECT_EQ(a.dump(), b.dump());
}

TEST_F(PipelineTest, IndexListsBothRuns) {
  ASSERT_FALSE(outcomes_[1]->index_path.empty());
  const std::string index = Slurp(outcomes_[1]->index_path);
  EXPECT_THAT(index, HasSubstr("| [a](a/) |"));
  EXPECT_THAT(index, HasSubstr("| [b](b/) |"));
  EXPECT_THAT(index, HasSubstr("(a/plots/RARM_JOINT0.png)"));
}

}  // namespace
}  // namespace odori
