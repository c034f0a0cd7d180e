// The real `odori` binary on bad input: exit status 2 with one message naming
// the file, the key or line, and the rule (DESIGN.md §3); nothing left behind
// that looks like a finished run.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace odori {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr int kExitPass = 0;
constexpr int kExitBadInput = 2;

struct Outcome {
  int status = -1;
  std::string output;  // stdout and stderr
};

Outcome RunOdori(const std::string& args) {
  const std::string command = std::string(ODORI_BINARY) + " " + args + " 2>&1";
  Outcome outcome;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return outcome;
  std::array<char, 4096> buffer;
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) outcome.output.append(buffer.data(), n);
  const int raw = pclose(pipe);
  outcome.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return outcome;
}

class CliExitCodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("odori_cli_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  // `odori run` of a config written here, results into dir_/out
  Outcome Run(const std::string& yaml, const std::string& extra = "") {
    return RunOdori("run " + Write("exp.yaml", yaml) + " --no-render --out " + (dir_ / "out").string() + " " + extra);
  }
  // Nothing in dir_ looks like (or is) a results directory.
  void ExpectNoResults() {
    for (const auto& entry : fs::directory_iterator(dir_))
      EXPECT_THAT(entry.path().filename().string(), Not(HasSubstr("out"))) << "left behind: " << entry.path();
  }
  fs::path dir_;
};

TEST_F(CliExitCodeTest, HelpExitsZero) {
  const Outcome o = RunOdori("--help");
  EXPECT_EQ(o.status, kExitPass);
  EXPECT_THAT(o.output, HasSubstr("odori run EXPERIMENT.yaml"));
}

TEST_F(CliExitCodeTest, UsageErrorsExitTwo) {
  Outcome o = RunOdori("");
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.output, HasSubstr("missing command"));
  o = RunOdori("dance");
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.output, HasSubstr("unknown command 'dance'"));
  o = RunOdori("run x.yaml --fast");
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.output, HasSubstr("unknown option --fast"));
}

TEST_F(CliExitCodeTest, MissingConfigFile) {
  const Outcome o = RunOdori("run " + (dir_ / "absent.yaml").string());
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.output, HasSubstr("absent.yaml: cannot read the experiment config"));
}

TEST_F(CliExitCodeTest, BadYamlNamesTheLine) {
  const Outcome o = Run("name: x\nfit: {knot_period_s: 0.2\n");
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.output, HasSubstr("exp.yaml:3:1: YAML syntax error"));
  ExpectNoResults();
}

TEST_F(CliExitCodeTest, UnknownKeyNamesTheKeyPath) {
  const Outcome o = Run("name: x\nfit:\n  colour: red\n");
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.output, HasSubstr("exp.yaml:3: unknown key fit.colour"));
  ExpectNoResults();
}

TEST_F(CliExitCodeTest, OutOfRangeAndUnknownSetKey) {
  Outcome o = Run("fit: {limits: {velocity: {scale: -0.8}}}\n");
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.output, HasSubstr("exp.yaml:1: fit.limits.velocity.scale = -0.8 must be in (0, 2]"));
  o = Run("name: x\n", "--set fit.limits.speed=1");
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.output, HasSubstr("--set fit.limits.speed=1: unknown key fit.limits.speed"));
  ExpectNoResults();
}

TEST_F(CliExitCodeTest, UnknownJointOfTheModel) {
  const Outcome o = Run("fit: {joints: [RARM_JOINT9]}\n");
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.output, HasSubstr("fit.joints: RARM_JOINT9 is not a joint of"));
  ExpectNoResults();
}

TEST_F(CliExitCodeTest, UnknownCameraIsBadConfig) {
  const std::string config = Write("exp.yaml", "render: {camera: nope}\n");
  const Outcome o = RunOdori("run " + config + " --out " + (dir_ / "out").string());
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.output, HasSubstr("render.camera = 'nope' is not a camera"));
  ExpectNoResults();
}

TEST_F(CliExitCodeTest, BrokenBvhIsBadInputAndLeavesNoResults) {
  Write("broken.bvh", "HIERARCHY\nROOT hip\n{\n  OFFSET 0 0\n");
  const Outcome o = Run("motion: {source: broken.bvh}\n");
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.output, HasSubstr("broken.bvh"));
  EXPECT_THAT(o.output, HasSubstr("motion input error"));
  ExpectNoResults();
}

TEST_F(CliExitCodeTest, BrokenModelIsBadInput) {
  Write("model.xml", "<mujoco><worldbody><body></worldbody></mujoco>\n");
  const Outcome o = Run("model: model.xml\n");
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.output, HasSubstr("model error"));
  EXPECT_THAT(o.output, HasSubstr("model.xml"));
  ExpectNoResults();
}

TEST_F(CliExitCodeTest, RetargetCommand) {
  Outcome o = RunOdori("retarget " + (dir_ / "absent.bvh").string() + " --out " + (dir_ / "r").string());
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.output, HasSubstr("absent.bvh:0: cannot read the BVH clip (no such file)"));
  o = RunOdori("retarget builtin:demo --out " + (dir_ / "r").string());
  EXPECT_EQ(o.status, kExitPass) << o.output;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "r" / "reference_raw.csv"));
  std::ifstream in(dir_ / "r" / "retarget.json");
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(json, HasSubstr("\"format\": \"odori-retarget/1\""));
  EXPECT_THAT(json, HasSubstr("\"RARM_JOINT3\""));
}

TEST_F(CliExitCodeTest, RenderOfSomethingThatIsNotAResultsDirectory) {
  const Outcome o = RunOdori("render " + dir_.string());
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.output, HasSubstr("not a finished run (config.resolved.yaml is missing)"));
}

TEST_F(CliExitCodeTest, ModelInfo) {
  Outcome o = RunOdori("model-info models/hrp2_upper.xml");
  EXPECT_EQ(o.status, kExitPass) << o.output;
  EXPECT_THAT(o.output, HasSubstr("RARM_JOINT3"));
  o = RunOdori("model-info " + (dir_ / "absent.xml").string());
  EXPECT_EQ(o.status, kExitBadInput);
  EXPECT_THAT(o.output, HasSubstr("absent.xml"));
}

}  // namespace
}  // namespace odori
