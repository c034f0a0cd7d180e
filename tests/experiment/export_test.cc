// odori export (issue #16): a real results directory of the built-in demo
// (1 s, no render) exported as an hrpsys-base .pos and a whole-body CSV,
// read back by a reader written here the way hrpsys-base's
// interpolator::load reads (whitespace-separated numbers), and compared with
// reference.csv at every 5 ms step; the joint order, the refusal of a failing
// run, --force, and every bad input by its message.
#include "experiment/export_command.h"
#include "experiment/joint_order.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiment/config.h"
#include "experiment/csv_table.h"
#include "experiment/hrpsys_pattern.h"
#include "experiment/pipeline.h"
#include "experiment/results_dir.h"
#include "experiment/spline_json.h"

namespace odori {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// .pos vs reference.csv: both are the shortest round-trip text of the same
// spline evaluated at the same times, so they agree exactly; 1e-9 rad states
// the guarantee (far below a servo's resolution).
constexpr double kAngleTolerance = 1e-9;  // [rad]
constexpr double kTimeTolerance = 1e-12;  // [s]
constexpr int kWholeBodyJoints = 30;      // HRP-2 No.14, models/hrp2_joint_order.yaml

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void Spit(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// A .pos read as hrpsys-base's interpolator::load reads it: a time, then
// `dim` numbers, repeated until end of file. Stricter than that reader, each
// line must hold exactly 1 + dim numbers and nothing else.
struct PosFile {
  std::vector<double> time_s;
  std::vector<std::vector<double>> q;  // per line, dim angles [rad]
};
PosFile ReadPos(const fs::path& path, int dim) {
  PosFile pos;
  std::ifstream in(path);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream fields(line);
    double t = 0.0;
    if (!(fields >> t)) {
      ADD_FAILURE() << path << ":" << number << ": no time: '" << line << "'";
      return pos;
    }
    std::vector<double> q(static_cast<size_t>(dim));
    for (double& v : q)
      if (!(fields >> v)) {
        ADD_FAILURE() << path << ":" << number << ": fewer than " << dim << " angles";
        return pos;
      }
    std::string rest;
    if (fields >> rest) ADD_FAILURE() << path << ":" << number << ": more than " << dim << " angles ('" << rest << "')";
    pos.time_s.push_back(t);
    pos.q.push_back(q);
  }
  return pos;
}

// Joint-order YAML text for the given (name, pose) list.
std::string OrderYaml(const std::vector<std::pair<std::string, double>>& joints, int num_joints = -1) {
  std::string text = "robot: test\nnum_joints: " + std::to_string(num_joints < 0 ? joints.size() : num_joints) + "\njoints:\n";
  for (const auto& [name, pose] : joints) text += "  - {name: " + name + ", pose_rad: " + std::to_string(pose) + "}\n";
  return text;
}

// Runs `args` through the shell, returns the exit status and stderr.
std::pair<int, std::string> Shell(const std::string& command, const fs::path& err_file) {
  const int status = std::system((command + " 2>" + err_file.string()).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, Slurp(err_file)};
}

class ExportTest : public ::testing::Test {
 protected:
  // one cheap real run for the whole suite: 1 s of the demo, no refinement,
  // no render, no plots
  static void SetUpTestSuite() {
    root_ = new fs::path(fs::temp_directory_path() / ("odori_export_test_" + std::to_string(::getpid())));
    fs::remove_all(*root_);
    ExperimentConfig config =
        LoadConfig("experiments/demo.yaml", {ParseOverride("motion.duration_s=1.0"), ParseOverride("refine.levels=0")});
    ApplyRunModes(config, false, true);
    RunOptions options;
    options.out_dir = (*root_ / "run").string();
    options.write_index = false;
    options.plots = false;
    outcome_ = new RunOutcome(RunExperiment(config, options));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
    delete outcome_;
  }

  fs::path Run() const { return *root_ / "run"; }
  // A fresh output directory for this test.
  fs::path Out(const std::string& name) const {
    const fs::path dir = *root_ / ("out_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                   "_" + name);
    fs::remove_all(dir);
    return dir;
  }
  // A copy of the run whose summary.json `edit` changes.
  fs::path CopyWithSummary(const std::string& name, const std::function<void(nlohmann::json&)>& edit) const {
    const fs::path dir = Out(name);
    fs::copy(Run(), dir, fs::copy_options::recursive);
    nlohmann::json j = nlohmann::json::parse(Slurp(dir / "summary.json"));
    edit(j);
    Spit(dir / "summary.json", j.dump(2));
    return dir;
  }
  ExportOutcome Export(const fs::path& results, const std::string& format, const fs::path& out, bool force = false,
                       const std::string& order = "") const {
    ExportCommandOptions options;
    options.results_dir = results.string();
    options.format = format;
    options.out_dir = out.string();
    options.force = force;
    options.joint_order = order;
    return RunExportCommand(options);
  }
  std::string ExportError(const fs::path& results, const std::string& format = "hrpsys",
                          const std::string& order = "") const {
    try {
      Export(results, format, Out("unused"), false, order);
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no ConfigError for " << results;
    return "";
  }

  static fs::path* root_;
  static RunOutcome* outcome_;
};
fs::path* ExportTest::root_ = nullptr;
RunOutcome* ExportTest::outcome_ = nullptr;

TEST_F(ExportTest, TheRunPassesCertified) {
  // the round trips below need a passing, certified run to export
  ASSERT_TRUE(outcome_->pass) << (outcome_->reasons.empty() ? "" : outcome_->reasons[0]);
  const nlohmann::json s = nlohmann::json::parse(Slurp(Run() / "summary.json"));
  EXPECT_EQ(s["verdict"], "pass");
  EXPECT_TRUE(s["certificate"]["all_met"].get<bool>());
}

TEST_F(ExportTest, PosMatchesReferenceCsvAtEveryStep) {
  const fs::path out = Out("pos");
  const ExportOutcome outcome = Export(Run(), "hrpsys", out);
  ASSERT_TRUE(outcome.exported);
  EXPECT_FALSE(outcome.forced);
  EXPECT_TRUE(outcome.reasons.empty());
  ASSERT_EQ(outcome.files, std::vector<std::string>{(out / "demo.pos").string()});
  // only the .pos: no companion file, no temporary left
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);

  // one line per reference sample, the same times and upper-body angles
  const CsvTable reference = ReadCsv((Run() / "reference.csv").string());
  const JointOrder order = LoadJointOrder(DefaultJointOrderPath());
  const PosFile pos = ReadPos(out / "demo.pos", kWholeBodyJoints);
  ASSERT_EQ(static_cast<Eigen::Index>(pos.time_s.size()), reference.values.rows());
  EXPECT_EQ(reference.values.rows(), 201);  // 1 s at 5 ms, both ends
  for (Eigen::Index k = 0; k < reference.values.rows(); ++k) {
    const size_t row = static_cast<size_t>(k);
    EXPECT_NEAR(pos.time_s[row], reference.values(k, 0), kTimeTolerance) << "line " << k + 1;
    EXPECT_NEAR(pos.time_s[row], static_cast<double>(k) * 0.005, kTimeTolerance) << "line " << k + 1;
    for (size_t c = 1; c < reference.columns.size(); ++c) {
      const int column = order.Index(reference.columns[c]);
      ASSERT_GE(column, 0) << reference.columns[c];
      EXPECT_NEAR(pos.q[row][static_cast<size_t>(column)], reference.values(k, static_cast<Eigen::Index>(c)),
                  kAngleTolerance)
          << reference.columns[c] << " at line " << k + 1;
    }
  }
}

TEST_F(ExportTest, PosColumnsFollowTheYamlOrderAndPoses) {
  // the default order: legs hold the half-sitting pose, the rest is the spline
  const fs::path out = Out("default");
  ASSERT_TRUE(Export(Run(), "hrpsys", out).exported);
  const JointOrder order = LoadJointOrder(DefaultJointOrderPath());
  const CubicSpline spline = ReadSplineJson((Run() / "spline.json").string());
  const PosFile pos = ReadPos(out / "demo.pos", kWholeBodyJoints);
  ASSERT_FALSE(pos.time_s.empty());
  int held = 0;
  for (size_t line = 0; line < pos.time_s.size(); line += 17) {
    for (size_t c = 0; c < order.joints.size(); ++c) {
      const int j = spline.JointIndex(order.joints[c].name);
      const double expected = j >= 0 ? spline.Value(j, pos.time_s[line]) : order.joints[c].pose_rad;
      EXPECT_NEAR(pos.q[line][c], expected, kAngleTolerance) << order.joints[c].name << " at line " << line + 1;
      if (line == 0 && j < 0) ++held;
    }
  }
  EXPECT_EQ(held, 12);  // the two legs

  // a shuffled order with odd poses: the columns move with it
  std::vector<std::pair<std::string, double>> joints = {{"LLEG_JOINT3", 0.25}, {"RARM_JOINT3", 9.0}, {"X_EXTRA", -0.5}};
  for (const std::string& name : spline.joint_names())
    if (name != "RARM_JOINT3") joints.emplace_back(name, 7.0);
  std::reverse(joints.begin() + 3, joints.end());
  const fs::path yaml = Out("order.yaml");
  Spit(yaml, OrderYaml(joints));
  const fs::path shuffled = Out("shuffled");
  ASSERT_TRUE(Export(Run(), "hrpsys", shuffled, false, yaml.string()).exported);
  const PosFile p = ReadPos(shuffled / "demo.pos", static_cast<int>(joints.size()));
  ASSERT_EQ(p.time_s.size(), pos.time_s.size());
  const double t = p.time_s[100];
  EXPECT_EQ(p.q[100][0], 0.25);
  EXPECT_EQ(p.q[100][2], -0.5);
  EXPECT_NEAR(p.q[100][1], spline.Value(spline.JointIndex("RARM_JOINT3"), t), kAngleTolerance);
  for (size_t c = 3; c < joints.size(); ++c)
    EXPECT_NEAR(p.q[100][c], spline.Value(spline.JointIndex(joints[c].first), t), kAngleTolerance) << joints[c].first;
}

TEST_F(ExportTest, DefaultJointOrderIsTheHrp2WholeBody) {
  const JointOrder order = LoadJointOrder(DefaultJointOrderPath());
  ASSERT_EQ(order.joints.size(), static_cast<size_t>(kWholeBodyJoints));
  std::vector<std::string> expected;
  for (const char* limb : {"RLEG", "LLEG"})
    for (int i = 0; i < 6; ++i) expected.push_back(std::string(limb) + "_JOINT" + std::to_string(i));
  for (const char* name : {"CHEST_JOINT0", "CHEST_JOINT1", "HEAD_JOINT0", "HEAD_JOINT1"}) expected.push_back(name);
  for (const char* limb : {"RARM", "LARM"})
    for (int i = 0; i < 7; ++i) expected.push_back(std::string(limb) + "_JOINT" + std::to_string(i));
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(order.joints[i].name, expected[i]) << i;
  // half-sitting legs: hip pitch -26 deg, knee 50 deg, ankle pitch -24 deg
  for (int leg = 0; leg < 2; ++leg) {
    EXPECT_EQ(order.joints[static_cast<size_t>(leg * 6 + 2)].pose_rad, -0.453786);
    EXPECT_EQ(order.joints[static_cast<size_t>(leg * 6 + 3)].pose_rad, 0.872665);
    EXPECT_EQ(order.joints[static_cast<size_t>(leg * 6 + 4)].pose_rad, -0.418879);
  }
}

TEST_F(ExportTest, CsvHoldsTheSameSamplesWithAHeader) {
  const fs::path out = Out("csv");
  const ExportOutcome outcome = Export(Run(), "csv", out);
  ASSERT_TRUE(outcome.exported);
  ASSERT_EQ(outcome.files, std::vector<std::string>{(out / "demo.wholebody.csv").string()});
  const CsvTable csv = ReadCsv((out / "demo.wholebody.csv").string());
  const JointOrder order = LoadJointOrder(DefaultJointOrderPath());
  ASSERT_EQ(csv.columns.size(), order.joints.size() + 1);
  EXPECT_EQ(csv.columns[0], "time_s");
  for (size_t c = 0; c < order.joints.size(); ++c) EXPECT_EQ(csv.columns[c + 1], order.joints[c].name);

  // the same numbers as the .pos
  const fs::path pos_dir = Out("pos");
  ASSERT_TRUE(Export(Run(), "hrpsys", pos_dir).exported);
  const PosFile pos = ReadPos(pos_dir / "demo.pos", kWholeBodyJoints);
  ASSERT_EQ(static_cast<Eigen::Index>(pos.time_s.size()), csv.values.rows());
  for (Eigen::Index k = 0; k < csv.values.rows(); ++k) {
    EXPECT_EQ(csv.values(k, 0), pos.time_s[static_cast<size_t>(k)]);
    for (Eigen::Index c = 1; c < csv.values.cols(); ++c)
      EXPECT_EQ(csv.values(k, c), pos.q[static_cast<size_t>(k)][static_cast<size_t>(c - 1)]) << csv.columns[c];
  }
}

TEST_F(ExportTest, SameInputGivesTheSameBytes) {
  const fs::path a = Out("a"), b = Out("b");
  ASSERT_TRUE(Export(Run(), "hrpsys", a).exported);
  ASSERT_TRUE(Export(Run(), "hrpsys", b).exported);
  EXPECT_EQ(Slurp(a / "demo.pos"), Slurp(b / "demo.pos"));
  // re-exporting into the same directory replaces the file with equal bytes
  const std::string first = Slurp(a / "demo.pos");
  ASSERT_TRUE(Export(Run(), "hrpsys", a).exported);
  EXPECT_EQ(Slurp(a / "demo.pos"), first);
}

TEST_F(ExportTest, RefusesAFailingRunAndWritesNothing) {
  const fs::path failing = CopyWithSummary("failing", [](nlohmann::json& j) {
    j["verdict"] = "fail";
    j["reasons"] = {"servo stop: RARM_JOINT3 tracking error 0.0500 rad > threshold 0.0485 rad at t=0.420 s"};
  });
  const fs::path out = Out("out");
  const ExportOutcome outcome = Export(failing, "hrpsys", out);
  EXPECT_FALSE(outcome.exported);
  EXPECT_FALSE(outcome.forced);
  ASSERT_EQ(outcome.reasons.size(), 1u);
  EXPECT_THAT(outcome.reasons[0], HasSubstr("servo stop: RARM_JOINT3"));
  EXPECT_TRUE(outcome.files.empty());
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ExportTest, RefusesAnUncertifiedRunEvenWithVerdictPass) {
  const fs::path uncertified = CopyWithSummary("uncertified", [](nlohmann::json& j) {
    j["certificate"]["all_met"] = false;
    j["certificate"]["violations"] = nlohmann::json::array(
        {{{"subject", "RARM_JOINT0"}, {"kind", "velocity"}, {"peak", 4.2}, {"limit", 4.17044}, {"ratio", 1.00709},
          {"time_s", 0.3}, {"text", "RARM_JOINT0 velocity 1.00709x limit at t=0.300 s"}}});
  });
  const ExportOutcome outcome = Export(uncertified, "csv", Out("out"));
  EXPECT_FALSE(outcome.exported);
  ASSERT_EQ(outcome.reasons.size(), 1u);
  EXPECT_EQ(outcome.reasons[0], "limit not certified: RARM_JOINT0 velocity 1.00709x limit at t=0.300 s");

  // all_met false without a violation listed is still refused
  const fs::path unmet = CopyWithSummary("unmet", [](nlohmann::json& j) { j["certificate"]["all_met"] = false; });
  const ExportOutcome second = Export(unmet, "hrpsys", Out("out2"));
  EXPECT_FALSE(second.exported);
  ASSERT_EQ(second.reasons.size(), 1u);
  EXPECT_THAT(second.reasons[0], HasSubstr("certificate.all_met = false"));
}

TEST_F(ExportTest, ForceExportsAFailingRunAndMarksIt) {
  const fs::path failing = CopyWithSummary("failing", [](nlohmann::json& j) {
    j["verdict"] = "fail";
    j["reasons"] = {"self-contact: RARM_LINK5 with LARM_LINK5 at t=0.640 s"};
  });
  std::map<std::string, fs::path> outs;
  for (const char* format : {"hrpsys", "csv"}) {
    const fs::path out = outs[format] = Out(format);
    const ExportOutcome outcome = Export(failing, format, out, /*force=*/true);
    ASSERT_TRUE(outcome.exported) << format;
    EXPECT_TRUE(outcome.forced);
    EXPECT_THAT(outcome.reasons, ::testing::ElementsAre(HasSubstr("self-contact")));
    ASSERT_EQ(outcome.files.size(), 2u);
    const fs::path note = out / "demo.NOT_CERTIFIED.txt";
    EXPECT_EQ(outcome.files[0], note.string());
    const std::string text = Slurp(note);
    EXPECT_THAT(text, HasSubstr("NOT CERTIFIED"));
    EXPECT_THAT(text, HasSubstr("self-contact: RARM_LINK5 with LARM_LINK5"));
    EXPECT_THAT(text, HasSubstr(failing.string()));
  }
  // the pattern itself stays numbers only (hrpsys's reader cannot skip a comment)
  const PosFile pos = ReadPos(outs["hrpsys"] / "demo.pos", kWholeBodyJoints);
  EXPECT_EQ(pos.time_s.size(), 201u);
  EXPECT_EQ(ReadCsv((outs["csv"] / "demo.wholebody.csv").string()).values.rows(), 201);
  // and a passing run is not marked
  const fs::path clean = Out("clean");
  ASSERT_TRUE(Export(Run(), "hrpsys", clean, /*force=*/true).exported);
  EXPECT_FALSE(fs::exists(clean / "demo.NOT_CERTIFIED.txt"));
}

TEST_F(ExportTest, BadResultsDirectoriesAreConfigErrors) {
  // a missing directory, a file in its place
  const fs::path missing = *root_ / "no_such_run";
  EXPECT_THAT(ExportError(missing), HasSubstr(missing.string() + ": no such directory"));
  const fs::path file = Out("file");
  Spit(file, "x");
  EXPECT_THAT(ExportError(file), HasSubstr(file.string() + ": is not a directory"));

  // each results file missing
  for (const char* name : {"spline.json", "summary.json", "reference.csv"}) {
    const fs::path dir = CopyWithSummary(std::string("without_") + name, [](nlohmann::json&) {});
    fs::remove(dir / name);
    EXPECT_THAT(ExportError(dir), HasSubstr((dir / name).string() + ": missing")) << name;
  }

  // malformed files
  const fs::path bad_spline = CopyWithSummary("bad_spline", [](nlohmann::json&) {});
  Spit(bad_spline / "spline.json", "{\"format\": \"odori-spline/1\", \"t0_s\": 0.0}");
  EXPECT_THAT(ExportError(bad_spline), HasSubstr((bad_spline / "spline.json").string() + ": knot_period_s must be a number"));
  Spit(bad_spline / "spline.json", "not json");
  EXPECT_THAT(ExportError(bad_spline), HasSubstr((bad_spline / "spline.json").string() + ": not JSON"));

  const fs::path bad_summary = CopyWithSummary("bad_summary", [](nlohmann::json& j) { j["verdict"] = "maybe"; });
  EXPECT_THAT(ExportError(bad_summary),
              HasSubstr((bad_summary / "summary.json").string() + ": verdict = \"maybe\" must be \"pass\" or \"fail\""));
  const fs::path no_certificate = CopyWithSummary("no_certificate", [](nlohmann::json& j) { j.erase("certificate"); });
  EXPECT_THAT(ExportError(no_certificate), HasSubstr("summary.json: certificate must be an object"));
  const fs::path bad_name = CopyWithSummary("bad_name", [](nlohmann::json& j) { j["name"] = "../up"; });
  EXPECT_THAT(ExportError(bad_name), HasSubstr("summary.json: name = \"../up\" must be a run name"));

  // a reference.csv that is not the spline's (longer than it)
  const fs::path long_reference = CopyWithSummary("long_reference", [](nlohmann::json&) {});
  CsvTable reference = ReadCsv((long_reference / "reference.csv").string());
  reference.values.col(0) *= 2.0;
  WriteCsv(reference, (long_reference / "reference.csv").string());
  EXPECT_THAT(ExportError(long_reference), HasSubstr("reference.csv: covers [0, 2] s but"));
}

TEST_F(ExportTest, UnknownFormatIsAConfigError) {
  EXPECT_THAT(ExportError(Run(), "bvh"), HasSubstr("--format bvh: unknown export format (known: hrpsys, csv)"));
}

TEST_F(ExportTest, OutDirThatIsAFileIsRefusedAndOtherFilesAreKept) {
  const fs::path file = Out("file");
  Spit(file, "mine");
  EXPECT_THROW(
      {
        try {
          Export(Run(), "hrpsys", file);
        } catch (const OutputDirError& e) {
          EXPECT_THAT(e.what(), HasSubstr(file.string() + ": exists and is not a directory"));
          throw;
        }
      },
      OutputDirError);
  EXPECT_EQ(Slurp(file), "mine");

  // an existing directory keeps everything that is not ours; nested dirs are created
  const fs::path dir = Out("dir");
  fs::create_directories(dir);
  Spit(dir / "notes.txt", "keep");
  ASSERT_TRUE(Export(Run(), "hrpsys", dir).exported);
  EXPECT_EQ(Slurp(dir / "notes.txt"), "keep");
  ASSERT_TRUE(Export(Run(), "csv", dir / "a" / "b").exported);
  EXPECT_TRUE(fs::is_regular_file(dir / "a" / "b" / "demo.wholebody.csv"));
}

TEST_F(ExportTest, ASplineJointTheOrderLacksIsAnErrorNamingIt) {
  const CubicSpline spline = ReadSplineJson((Run() / "spline.json").string());
  std::vector<std::pair<std::string, double>> joints;
  for (const std::string& name : spline.joint_names())
    if (name != "LARM_JOINT4") joints.emplace_back(name, 0.0);
  const fs::path yaml = Out("order.yaml");
  Spit(yaml, OrderYaml(joints));
  EXPECT_THAT(ExportError(Run(), "hrpsys", yaml.string()),
              HasSubstr(yaml.string() + ": joint LARM_JOINT4 of " + (Run() / "spline.json").string() +
                        " is not in the joint order"));
  // a missing YAML
  EXPECT_THAT(ExportError(Run(), "hrpsys", (*root_ / "none.yaml").string()),
              HasSubstr("none.yaml: cannot read the joint order (no such file)"));
}

// ---- the joint-order YAML -----------------------------------------------

std::string OrderError(const std::string& text) {
  try {
    ParseJointOrder(text, "order.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return "";
}

TEST(JointOrderTest, ReadsNamesPosesAndLines) {
  const JointOrder order = ParseJointOrder(OrderYaml({{"A", 0.5}, {"B", -1.25}}), "order.yaml");
  ASSERT_EQ(order.joints.size(), 2u);
  EXPECT_EQ(order.robot, "test");
  EXPECT_EQ(order.joints[1].name, "B");
  EXPECT_EQ(order.joints[1].pose_rad, -1.25);
  EXPECT_EQ(order.joints[1].line, 5);
  EXPECT_EQ(order.Index("B"), 1);
  EXPECT_EQ(order.Index("C"), -1);
}

TEST(JointOrderTest, DuplicateJointIsAnError) {
  EXPECT_THAT(OrderError(OrderYaml({{"A", 0.0}, {"B", 0.0}, {"A", 1.0}})),
              HasSubstr("order.yaml:6: joints[2].name = A is listed twice (first on line 4)"));
  // a key twice (yaml-cpp keeps both) is an error too
  EXPECT_THAT(OrderError(OrderYaml({{"A", 0.0}}) + "robot: again\n"),
              HasSubstr("order.yaml:5: robot appears twice (first on line 1)"));
  EXPECT_THAT(OrderError("robot: r\nnum_joints: 1\njoints:\n  - {name: A, pose_rad: 0, pose_rad: 1}\n"),
              HasSubstr("order.yaml:4: joints[0].pose_rad appears twice"));
}

TEST(JointOrderTest, MissingJointAgainstNumJointsIsAnError) {
  EXPECT_THAT(OrderError(OrderYaml({{"A", 0.0}, {"B", 0.0}}, 3)),
              HasSubstr("order.yaml:2: num_joints = 3 but joints lists 2"));
}

TEST(JointOrderTest, UnknownKeysAreErrors) {
  EXPECT_THAT(OrderError(OrderYaml({{"A", 0.0}}) + "legs: 2\n"),
              HasSubstr("order.yaml:5: legs is an unknown key (known: robot, num_joints, joints)"));
  EXPECT_THAT(OrderError("robot: r\nnum_joints: 1\njoints:\n  - {name: A, pose_rad: 0, pose_deg: 0}\n"),
              HasSubstr("order.yaml:4: joints[0].pose_deg is an unknown key (known: name, pose_rad)"));
}

TEST(JointOrderTest, MissingKeysAreErrors) {
  EXPECT_THAT(OrderError("robot: r\njoints:\n  - {name: A, pose_rad: 0}\n"), HasSubstr("order.yaml:1: num_joints is missing"));
  EXPECT_THAT(OrderError("robot: r\nnum_joints: 1\njoints:\n  - {name: A}\n"),
              HasSubstr("order.yaml:4: joints[0].pose_rad is missing"));
}

TEST(JointOrderTest, NonNumbersAreErrors) {
  EXPECT_THAT(OrderError("robot: r\nnum_joints: 1\njoints:\n  - {name: A, pose_rad: half}\n"),
              HasSubstr("order.yaml:4: joints[0].pose_rad = half must be a finite number [rad]"));
  EXPECT_THAT(OrderError("robot: r\nnum_joints: 1\njoints:\n  - {name: A, pose_rad: \"0.5\"}\n"),
              HasSubstr("joints[0].pose_rad = 0.5 must be a finite number"));
  EXPECT_THAT(OrderError("robot: r\nnum_joints: 1\njoints:\n  - {name: A, pose_rad: .nan}\n"),
              HasSubstr("joints[0].pose_rad = .nan must be a finite number"));
  EXPECT_THAT(OrderError("robot: r\nnum_joints: 1.5\njoints:\n  - {name: A, pose_rad: 0}\n"),
              HasSubstr("order.yaml:2: num_joints = 1.5 must be a positive integer"));
}

TEST(JointOrderTest, BadShapesAreErrors) {
  EXPECT_THAT(OrderError("- a\n- b\n"), HasSubstr("order.yaml: must be a YAML map"));
  EXPECT_THAT(OrderError("robot: r\nnum_joints: 1\njoints: []\n"), HasSubstr("joints must be a non-empty list"));
  EXPECT_THAT(OrderError("robot: r\nnum_joints: 1\njoints:\n  - A\n"), HasSubstr("joints[0] = A must be {name, pose_rad}"));
  EXPECT_THAT(OrderError("robot: r\nnum_joints: 1\njoints:\n  - {name: 'A B', pose_rad: 0}\n"),
              HasSubstr("joints[0].name = A B must be a joint name"));
  EXPECT_THAT(OrderError("robot: [r\n"), HasSubstr("order.yaml:"));
  EXPECT_THAT(OrderError("robot: [r\n"), HasSubstr("YAML syntax error"));
}

// ---- the .pos text ------------------------------------------------------

TEST(HrpsysPosTextTest, OneLinePerSampleTimeThenAngles) {
  WholeBodySamples samples;
  samples.time_s = {0.0, 0.005, 0.01};
  samples.joint_names = {"A", "B"};
  samples.angles.resize(3, 2);
  samples.angles << 0.1, -0.453786, 1e-17, -0.0, 0.1 + 0.2, 2.0;
  EXPECT_EQ(HrpsysPosText(samples), "0 0.1 -0.453786\n0.005 1e-17 -0\n0.01 0.30000000000000004 2\n");
}

TEST(HrpsysPosTextTest, NumbersRoundTrip) {
  WholeBodySamples samples;
  samples.joint_names = {"A"};
  samples.angles.resize(50, 1);
  for (int k = 0; k < 50; ++k) {
    samples.time_s.push_back(k / 200.0);
    samples.angles(k, 0) = std::sin(0.37 * k) / 3.0;
  }
  std::istringstream in(HrpsysPosText(samples));
  for (int k = 0; k < 50; ++k) {
    double t = 0.0, q = 0.0;
    ASSERT_TRUE(in >> t >> q);
    EXPECT_EQ(t, samples.time_s[static_cast<size_t>(k)]);
    EXPECT_EQ(q, samples.angles(k, 0));
  }
}

TEST(HrpsysPosTextTest, RejectsWhatWouldHangOrMisleadThePlayer) {
  WholeBodySamples samples;
  samples.time_s = {0.0, 0.005};
  samples.joint_names = {"A"};
  samples.angles.resize(2, 1);
  samples.angles << 0.0, std::nan("");
  EXPECT_THROW(HrpsysPosText(samples), std::invalid_argument);
  samples.angles << 0.0, 1.0;
  samples.time_s = {0.0, 0.0};
  EXPECT_THROW(HrpsysPosText(samples), std::invalid_argument);
  samples.time_s = {0.0};
  EXPECT_THROW(HrpsysPosText(samples), std::invalid_argument);
}

// ---- the real binary ----------------------------------------------------

// the odori this build made (tests/experiment/CMakeLists.txt builds it first)
fs::path OdoriBinary() { return ODORI_BINARY; }

TEST_F(ExportTest, BinaryExitCodes) {
  const fs::path odori = OdoriBinary();
  ASSERT_TRUE(fs::is_regular_file(odori)) << odori << " is not built";
  const fs::path err = Out("stderr.txt");
  const std::string bin = odori.string();

  // exported: 0, the file path on stdout
  const fs::path out = Out("bin");
  auto [ok, ok_err] = Shell(bin + " export " + Run().string() + " --format hrpsys --out " + out.string() + " >/dev/null", err);
  EXPECT_EQ(ok, 0) << ok_err;
  EXPECT_TRUE(fs::is_regular_file(out / "demo.pos"));

  // refused: 1, naming the reason; --force: 0 and marked
  const fs::path failing = CopyWithSummary("failing", [](nlohmann::json& j) {
    j["verdict"] = "fail";
    j["reasons"] = {"replay did not complete"};
  });
  auto [refused, refused_err] =
      Shell(bin + " export " + failing.string() + " --format csv --out " + Out("refused").string(), err);
  EXPECT_EQ(refused, 1);
  EXPECT_THAT(refused_err, HasSubstr("odori: refused: replay did not complete"));
  const fs::path forced_out = Out("forced");
  auto [forced, forced_err] =
      Shell(bin + " export " + failing.string() + " --format csv --out " + forced_out.string() + " --force >/dev/null", err);
  EXPECT_EQ(forced, 0) << forced_err;
  EXPECT_THAT(forced_err, HasSubstr("replay did not complete"));
  EXPECT_TRUE(fs::is_regular_file(forced_out / "demo.NOT_CERTIFIED.txt"));
  EXPECT_TRUE(fs::is_regular_file(forced_out / "demo.wholebody.csv"));

  // bad input: 2
  auto [missing, missing_err] =
      Shell(bin + " export " + (*root_ / "nope").string() + " --format hrpsys --out " + Out("x").string(), err);
  EXPECT_EQ(missing, 2);
  EXPECT_THAT(missing_err, HasSubstr("no such directory"));
}

}  // namespace
}  // namespace odori
