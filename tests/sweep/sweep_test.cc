// The sweep file, its cells, the cell files of a sweep folder, sweep.csv
// and the Slurm script (no process is started here; tests/sweep/*.sh run
// the real sweeps).
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "experiment/results_dir.h"
#include "experiment/sweep_cells.h"
#include "experiment/sweep_report.h"
#include "experiment/sweep_slurm.h"
#include "experiment/sweep_spec.h"

namespace odori {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class SweepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("odori-sweep-test-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    Write("a.yaml", "name: a\n");
    Write("b.yaml", "name: b\n");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void Write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  SweepSpec Parse(const std::string& text) { return ParseSweepSpec(text, "s.yaml", dir_.string()); }
  fs::path dir_;
};

TEST_F(SweepTest, ParsesEveryKeyInOrder) {
  const SweepSpec spec = Parse(
      "name: grid\ndescription: d\nexperiments: [a.yaml, b.yaml]\n"
      "grid:\n  fit.limits.velocity.scale: [0.7, 0.8]\n  fit.limits.torque.scale: [null, 1.5]\n"
      "set: {refine.levels: 0, fit.joints: [RARM_JOINT0]}\n");
  EXPECT_EQ(spec.name, "grid");
  EXPECT_THAT(spec.experiments, ElementsAre((dir_ / "a.yaml").string(), (dir_ / "b.yaml").string()));
  ASSERT_EQ(spec.axes.size(), 2u);
  EXPECT_EQ(spec.axes[0].key, "fit.limits.velocity.scale");
  EXPECT_THAT(spec.axes[1].values, ElementsAre("null", "1.5"));
  ASSERT_EQ(spec.set.size(), 2u);
  EXPECT_EQ(spec.set[1].key, "fit.joints");
  EXPECT_EQ(spec.set[1].value, "[RARM_JOINT0]");
}

TEST_F(SweepTest, NameDefaultsToTheFileStem) {
  EXPECT_EQ(ParseSweepSpec("experiments: [a.yaml]\n", "dir/my_grid.yaml", dir_.string()).name, "my_grid");
}

TEST_F(SweepTest, CellsAreTheProductLastAxisFastest) {
  const SweepSpec spec = Parse(
      "experiments: [a.yaml, b.yaml]\ngrid:\n  fit.limits.velocity.scale: [0.7, 0.8, 0.9]\n"
      "  fit.limits.torque.scale: [null, 1.0]\nset: {refine.levels: 0}\n");
  const std::vector<SweepCell> cells = ExpandCells(spec, {{"replay.physics_dt_s", "0.001"}});
  ASSERT_EQ(cells.size(), 12u);
  EXPECT_EQ(cells[0].name, "a__velocity.scale=0.7__torque.scale=null");
  EXPECT_EQ(cells[1].name, "a__velocity.scale=0.7__torque.scale=1.0");
  EXPECT_EQ(cells[2].name, "a__velocity.scale=0.8__torque.scale=null");
  EXPECT_EQ(cells[6].name, "b__velocity.scale=0.7__torque.scale=null");
  EXPECT_EQ(cells[11].experiment, (dir_ / "b.yaml").string());
  // set first, then the axes, then the command line's --set
  ASSERT_EQ(cells[1].overrides.size(), 4u);
  EXPECT_EQ(cells[1].overrides[0].key, "refine.levels");
  EXPECT_EQ(cells[1].overrides[1].value, "0.7");
  EXPECT_EQ(cells[1].overrides[2].value, "1.0");
  EXPECT_EQ(cells[1].overrides[3].key, "replay.physics_dt_s");
}

TEST_F(SweepTest, NoGridIsOneCellPerExperiment) {
  const std::vector<SweepCell> cells = ExpandCells(Parse("experiments: [a.yaml, b.yaml]\n"));
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[0].name, "a");
  EXPECT_TRUE(cells[0].overrides.empty());
}

TEST_F(SweepTest, BadSweepFilesNameTheLineAndRule) {
  auto fails = [&](const std::string& text, const std::string& needle) {
    EXPECT_THAT([&] { Parse(text); }, ThrowsMessage<ConfigError>(HasSubstr(needle))) << text;
  };
  fails("", "s.yaml: the sweep is empty");
  fails("[a.yaml]\n", "must be a YAML map");
  fails("name: x\n", "experiments is missing");
  fails("experiments: []\n", "s.yaml:1: experiments must be a non-empty list");
  fails("experiments: [a.yaml]\nexperiment: [b.yaml]\n", "s.yaml:2: unknown key experiment");
  fails("experiments: [nope.yaml]\n", "s.yaml:1: experiments: nope.yaml is not a file");
  fails("experiments: [a.yaml]\ngrid: {fit.limits.velocity.scale: []}\n", "grid.fit.limits.velocity.scale must be a non-empty list");
  fails("experiments: [a.yaml]\ngrid: {fit.limits.velocity.scale: 0.8}\n", "must be a non-empty list");
  fails("experiments: [a.yaml]\ngrid: {fit.limits.velocity.scale: [0.8, 0.8]}\n", "the value 0.8 is listed twice");
  fails("experiments: [a.yaml]\ngrid: [x]\n", "grid must be a map");
  fails("experiments: [a.yaml]\nname: 'a b'\n", "name = a b must match");
  fails("experiments: [a.yaml]\ngrid: {refine.levels: [0, 1]}\nset: {refine.levels: 2}\n", "set.refine.levels is also a grid key");
  fails("experiments: [a.yaml\n", "s.yaml:2:1: YAML syntax error");
  fails("experiments: [a.yaml]\ndescription: \"\\xff\"\nx: \xff\n", "not UTF-8");
}

TEST_F(SweepTest, CommandLineMayNotSetAGridKey) {
  const SweepSpec spec = Parse("experiments: [a.yaml]\ngrid: {fit.limits.velocity.scale: [0.8]}\n");
  EXPECT_THAT([&] { ExpandCells(spec, {{"fit.limits.velocity.scale", "0.5"}}); },
              ThrowsMessage<ConfigError>(HasSubstr("is a grid key of the sweep")));
}

TEST_F(SweepTest, CellCapAndNameCollisions) {
  std::string values;
  for (int i = 0; i < 101; ++i) values += (i ? ", " : "") + std::to_string(i);
  const SweepSpec big = Parse("experiments: [a.yaml]\ngrid: {x.a: [" + values + "], x.b: [" + values + "]}\n");
  EXPECT_THAT([&] { ExpandCells(big); }, ThrowsMessage<ConfigError>(HasSubstr("10201 cells, more than the cap of 10000")));
  const SweepSpec clash = Parse("experiments: [a.yaml]\ngrid: {x.a: ['a b', 'a_b']}\n");
  EXPECT_THAT([&] { ExpandCells(clash); }, ThrowsMessage<ConfigError>(HasSubstr("two cells would share")));
}

TEST(ShellQuotedTest, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(ShellQuoted({"run", "a.yaml", "--set", "x.y=0.8"}), "run a.yaml --set x.y=0.8");
  EXPECT_EQ(ShellQuoted({"--set", "fit.joints=[A, B]"}), "--set 'fit.joints=[A, B]'");
  EXPECT_EQ(ShellQuoted({"it's"}), "'it'\\''s'");
  EXPECT_EQ(ShellQuoted({""}), "''");
}

TEST_F(SweepTest, FolderRefusesWhatOdoriDidNotWrite) {
  fs::create_directories(dir_ / "mine");
  Write("mine/notes.txt", "x");
  EXPECT_THAT([&] { SweepFolder::Open((dir_ / "mine").string(), SweepFolder::Mode::kCreate); },
              ThrowsMessage<OutputDirError>(HasSubstr("is not a sweep folder odori wrote")));
  EXPECT_THAT([&] { SweepFolder::Open((dir_ / "a.yaml").string(), SweepFolder::Mode::kCreate); },
              ThrowsMessage<OutputDirError>(HasSubstr("is not a folder")));
  EXPECT_THAT([&] { SweepFolder::Open((dir_ / "none").string(), SweepFolder::Mode::kMustExist); },
              ThrowsMessage<OutputDirError>(HasSubstr("no such sweep folder")));
  SweepFolder::Open((dir_ / "none").string(), SweepFolder::Mode::kCheckOnly);
  EXPECT_FALSE(fs::exists(dir_ / "none"));
  const SweepFolder folder = SweepFolder::Open((dir_ / "s").string(), SweepFolder::Mode::kCreate);
  EXPECT_TRUE(fs::is_regular_file(dir_ / "s" / kSweepMarker));
  SweepFolder::Open((dir_ / "s").string(), SweepFolder::Mode::kCreate);  // its own: opens again
}

TEST_F(SweepTest, CellStateFollowsItsFiles) {
  const SweepFolder folder = SweepFolder::Open((dir_ / "s").string(), SweepFolder::Mode::kCreate);
  SweepCell cell;
  cell.name = "c";
  cell.experiment = (dir_ / "a.yaml").string();
  cell.overrides = {{"fit.limits.velocity.scale", "0.8"}};
  const std::vector<std::string> command = folder.CellCommand("/bin/odori", cell, true, false);
  EXPECT_THAT(command, ElementsAre("/bin/odori", "run", cell.experiment, "--out", folder.CellDir("c"), "--set",
                                   "fit.limits.velocity.scale=0.8", "--quick"));
  EXPECT_EQ(folder.State("c", command).status, CellStatus::kPending);  // never started

  folder.MarkStarted("c", command);
  EXPECT_EQ(folder.State("c", command).status, CellStatus::kPending);  // running
  folder.MarkEnded("c", 0);
  const CellState unfinished = folder.State("c", command);
  EXPECT_EQ(unfinished.status, CellStatus::kPending);  // exit 0 but no results dir
  EXPECT_THAT(unfinished.message, HasSubstr("is not a finished results dir"));

  fs::create_directories(folder.CellDir("c"));
  std::ofstream(fs::path(folder.CellDir("c")) / kResultsMarker) << "x";
  std::ofstream(fs::path(folder.CellDir("c")) / "summary.json") << "{}";
  EXPECT_EQ(folder.State("c", command).status, CellStatus::kPass);
  folder.MarkEnded("c", 1);
  EXPECT_EQ(folder.State("c", command).status, CellStatus::kFail);
  // the same cell under another command line is stale
  const std::vector<std::string> other = folder.CellCommand("/bin/odori", cell, false, false);
  EXPECT_EQ(folder.State("c", other).status, CellStatus::kStale);
  // the program itself is not part of the record: a rebuilt odori resumes
  EXPECT_EQ(folder.State("c", folder.CellCommand("/elsewhere/odori", cell, true, false)).status, CellStatus::kFail);

  folder.MarkStarted("c", command);
  std::ofstream(folder.LogFile("c", "log")) << "odori: retarget [1/6]\nodori: config error: x.yaml: bad joint\n";
  folder.MarkEnded("c", 2);
  const CellState error = folder.State("c", command);
  EXPECT_EQ(error.status, CellStatus::kError);
  EXPECT_EQ(*error.exit_status, 2);
  EXPECT_EQ(error.message, "config error: x.yaml: bad joint");
  folder.MarkEnded("c", -9);
  EXPECT_EQ(folder.State("c", command).status, CellStatus::kError);
  // odori did not start: the shell's own line is the message
  std::ofstream(folder.LogFile("c", "log")) << "slurm_script: line 26: /bin/odori: Permission denied\n\n";
  folder.MarkEnded("c", 126);
  EXPECT_EQ(folder.State("c", command).message, "slurm_script: line 26: /bin/odori: Permission denied");
}

TEST_F(SweepTest, CsvQuotesAndLeavesMissingFiguresEmpty) {
  SweepSpec spec = Parse("experiments: [a.yaml]\ngrid: {fit.joints: ['[A, B]']}\n");
  SweepRow row;
  row.cell.name = "a__fit.joints=_A__B_";
  row.cell.experiment = (dir_ / "a.yaml").string();
  row.cell.values = {"[A, B]"};
  row.state.status = CellStatus::kError;
  row.state.exit_status = 2;
  row.state.message = "config error: \"x\", y";
  const std::string csv = SweepCsv(spec, {row});
  EXPECT_THAT(csv, HasSubstr("cell,experiment,fit.joints,status,exit_status,verdict,rms_error_rad"));
  EXPECT_THAT(csv, HasSubstr("a__fit.joints=_A__B_,a,\"[A, B]\",error,2,,,,"));
  EXPECT_THAT(csv, HasSubstr(",\"config error: \"\"x\"\", y\"\n"));

  SweepRow pass;
  pass.cell = row.cell;
  pass.state.status = CellStatus::kPass;
  pass.state.exit_status = 0;
  pass.digest.verdict = "pass";
  pass.digest.rms_error_rad = 0.125;
  pass.digest.peak_ratio["velocity"] = 1.0;
  pass.digest.self_distance_m = 0.0105;
  pass.digest.stop = "none";
  pass.digest.timings_s["total"] = 2.5;
  const std::string line = SweepCsv(spec, {pass}).substr(SweepCsv(spec, {pass}).find('\n') + 1);
  EXPECT_THAT(line, HasSubstr(",pass,0,pass,0.125,,,1,,,10.5,,,none,,2.5,"));
}

TEST_F(SweepTest, SlurmScriptIsValidBashWithOneTaskPerCell) {
  const SweepFolder folder = SweepFolder::Open((dir_ / "s").string(), SweepFolder::Mode::kCheckOnly);
  std::vector<LocalJob> jobs = {{"c0", {"/bin/odori", "run", "a.yaml", "--set", "fit.joints=[A, B]"}},
                                {"c1", {"/bin/odori", "run", "b.yaml"}}};
  const std::string script = SlurmScript(folder, "grid", jobs);
  EXPECT_THAT(script, HasSubstr("#SBATCH --array=0-1\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --job-name=odori-grid\n"));
  EXPECT_THAT(script, HasSubstr("  0) /bin/odori run a.yaml --set 'fit.joints=[A, B]' ;;\n"));
  EXPECT_THAT(script, HasSubstr("  1) /bin/odori run b.yaml ;;\n"));
  const fs::path path = dir_ / "t.sbatch";
  std::ofstream(path) << script;
  EXPECT_EQ(std::system(("bash -n " + path.string()).c_str()), 0);
  const SweepFolder spaced = SweepFolder::Open((dir_ / "a b").string(), SweepFolder::Mode::kCheckOnly);
  EXPECT_THAT([&] { SlurmScript(spaced, "grid", jobs); },
              ThrowsMessage<OutputDirError>(HasSubstr("needs a sweep folder path without spaces")));
}

}  // namespace
}  // namespace odori
