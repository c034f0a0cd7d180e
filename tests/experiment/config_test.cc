#include "experiment/config.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace odori {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A scratch directory with one config file (and whatever files a test adds).
class ConfigFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("odori_config_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "sub");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& relative, const std::string& text) {
    const fs::path p = dir_ / relative;
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

// Parses text as if it were the file "exp/test.yaml" in the source root.
ExperimentConfig Parse(const std::string& text, const std::vector<ConfigOverride>& overrides = {}) {
  return ParseConfig(text, "exp/test.yaml", SourceRoot(), overrides);
}

// The ConfigError message of parsing `text`, or "" when it parses.
std::string ErrorOf(const std::string& text, const std::vector<ConfigOverride>& overrides = {}) {
  try {
    Parse(text, overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigTest, AnEmptyConfigIsAnError) {
  // an empty file is more likely a mistake than a wish for the demo
  for (const char* text : {"", "\n\n", "# only a comment\n", "---\n"})
    EXPECT_THAT(ErrorOf(text), HasSubstr("exp/test.yaml: the config is empty")) << text;
  EXPECT_THAT(ErrorOf("", {ParseOverride("refine.levels=1")}), HasSubstr("the config is empty"));
}

TEST(ConfigTest, InputLimits) {
  EXPECT_THAT(ErrorOf("motion: {duration_s: 1e10}"), HasSubstr("motion.duration_s = 1e10 must be in [0.015, 86400]"));
  EXPECT_THAT(ErrorOf("motion: {duration_s: 0.001}"), HasSubstr("must be in [0.015, 86400]"));
  EXPECT_EQ(ErrorOf("motion: {duration_s: 0.015}"), "");
  EXPECT_THAT(ErrorOf("quick: {duration_s: 1e7}"), HasSubstr("quick.duration_s = 1e7 must be in [0.015, 86400]"));
  EXPECT_THAT(ErrorOf("motion: {trim_start_s: 1e300}"), HasSubstr("must be in [0, 86400]"));
  EXPECT_THAT(ErrorOf("description: \"caf\xe9\"\n"), HasSubstr("exp/test.yaml:1: the config is not UTF-8 text"));
  EXPECT_THAT(ErrorOf("{}", {ParseOverride("description=caf\xe9")}), HasSubstr("is not UTF-8 text"));
  // UTF-8 text whose escape yaml-cpp decodes to bytes that are not UTF-8:
  // \N (U+0085) and \_ (U+00A0) come out as the single bytes 0x85 and 0xa0
  // (the fuzzer's find: the resolved config then failed its own check)
  EXPECT_THAT(ErrorOf("name: ok\ndescription: \"a\\Nb\"\n"),
              HasSubstr("exp/test.yaml:2: a string decodes to bytes that are not UTF-8 text"));
  EXPECT_THAT(ErrorOf("fit:\n  joints: [\"RARM\\_JOINT0\"]\n"), HasSubstr("exp/test.yaml:2: a string decodes"));
  EXPECT_THAT(ErrorOf("{}", {ParseOverride("description=\"\\N\"")}),
              HasSubstr("--set description=\"\\N\": a string decodes to bytes that are not UTF-8"));
  EXPECT_THAT(ErrorOf("name: x\n" + std::string(1 << 20, '#')), HasSubstr("larger than the cap of 1048576 bytes"));
  std::string intervals = "fit: {hand: {intervals_s: [";
  for (int i = 0; i < 1001; ++i) intervals += "[" + std::to_string(i) + ", " + std::to_string(i) + ".5], ";
  EXPECT_THAT(ErrorOf(intervals + "]}}"), HasSubstr("fit.hand.intervals_s has 1001 intervals, more than the cap of 1000"));
}

TEST(ConfigTest, AnEmptyMapGivesDocumentedDefaults) {
  const ExperimentConfig c = Parse("{}");
  EXPECT_EQ(c.name, "test");
  EXPECT_TRUE(c.expect_pass);
  EXPECT_EQ(c.model, (fs::path(SourceRoot()) / "models/hrp2_upper.xml").lexically_normal().string());
  EXPECT_EQ(c.scene, (fs::path(SourceRoot()) / "scenes/stage.xml").lexically_normal().string());
  EXPECT_EQ(c.motion.source, kBuiltinDemo);
  EXPECT_TRUE(c.motion.source_path.empty());
  EXPECT_EQ(c.fit.solver, SolverKind::kIpopt);
  EXPECT_EQ(c.fit.knot_period_s, 0.2);
  ASSERT_TRUE(c.fit.limits.angle_buffer_rad.has_value());
  EXPECT_EQ(*c.fit.limits.angle_buffer_rad, 0.0873);
  EXPECT_FALSE(c.fit.limits.acceleration_limit.has_value());
  EXPECT_EQ(c.refine.levels, 2);
  EXPECT_EQ(c.replay.stop_fraction_of_range, 0.02);
  EXPECT_FALSE(c.replay.stop_rad.has_value());
  EXPECT_TRUE(c.render.enabled);
  EXPECT_EQ(c.render.options.width, 640);
  EXPECT_EQ(c.quick.duration_s, 4.0);
  EXPECT_EQ(c.report.plot_joints.size(), 4u);
}

TEST(ConfigTest, ReadsEveryKindOfField) {
  const ExperimentConfig c = Parse(R"(
name: salsa-0.8
description: "fig. 6.3"
expect: fail
motion: {trim_start_s: 0.05, duration_s: 3.5, hand_opening_rad: 0.2}
fit:
  solver: thesis
  knot_period_s: 0.1
  joints: [RARM_JOINT0, RARM_JOINT3]
  limits:
    angle_buffer_rad: null
    velocity: {scale: 0.8, mode: thesis}
    acceleration: {limit: 50}
    torque: {scale: null, samples: knots}
  hand: {weight: 2, intervals_s: [[1, 2.5], [3, 4]]}
  thesis: {del: 0.002, max_allowable: 7}
refine: {levels: 0, error_threshold_rad: 0.05, density: false, min_window_control_points: 8}
replay: {physics_dt_s: 0.0005, interpolation: hold, stop_threshold: {fraction_of_range: 0.01, rad: 0.2}, self_collision: false}
render: {enabled: false, width: 320, height: 200, fps: 25, camera: side, skeleton: false}
quick: {duration_s: 2, width: 160, height: 120}
report: {plot_joints: [LARM_JOINT3]}
)");
  EXPECT_EQ(c.name, "salsa-0.8");
  EXPECT_EQ(c.description, "fig. 6.3");
  EXPECT_FALSE(c.expect_pass);
  EXPECT_EQ(c.motion.trim_start_s, 0.05);
  EXPECT_EQ(*c.motion.duration_s, 3.5);
  EXPECT_EQ(c.motion.hand_opening_rad, 0.2);
  EXPECT_EQ(c.fit.solver, SolverKind::kThesis);
  EXPECT_EQ(c.fit.knot_period_s, 0.1);
  EXPECT_EQ(c.fit.joints, (std::vector<std::string>{"RARM_JOINT0", "RARM_JOINT3"}));
  EXPECT_FALSE(c.fit.limits.angle_buffer_rad.has_value());
  EXPECT_EQ(*c.fit.limits.velocity_scale, 0.8);
  EXPECT_EQ(c.fit.limits.velocity_mode, VelocityMode::kThesis);
  EXPECT_EQ(*c.fit.limits.acceleration_limit, 50.0);
  EXPECT_FALSE(c.fit.limits.torque_scale.has_value());
  EXPECT_EQ(c.fit.limits.torque_samples, TorqueSamples::kKnots);
  EXPECT_EQ(c.fit.hand.weight, 2.0);
  ASSERT_EQ(c.fit.hand.intervals_s.size(), 2u);
  EXPECT_EQ(c.fit.hand.intervals_s[0], std::make_pair(1.0, 2.5));
  EXPECT_EQ(c.fit.thesis.del, 0.002);
  EXPECT_EQ(c.fit.thesis.max_allowable, 7);
  EXPECT_EQ(c.refine.levels, 0);
  EXPECT_EQ(c.refine.error_threshold_rad, 0.05);
  EXPECT_FALSE(c.refine.density);
  EXPECT_EQ(c.refine.min_window_control_points, 8);
  EXPECT_EQ(c.replay.physics_dt_s, 0.0005);
  EXPECT_EQ(c.replay.interpolation, CommandInterpolation::kHold);
  EXPECT_EQ(c.replay.stop_fraction_of_range, 0.01);
  EXPECT_EQ(*c.replay.stop_rad, 0.2);
  EXPECT_FALSE(c.replay.self_collision);
  EXPECT_FALSE(c.render.enabled);
  EXPECT_EQ(c.render.options.width, 320);
  EXPECT_EQ(c.render.options.height, 200);
  EXPECT_EQ(c.render.options.fps, 25.0);
  EXPECT_EQ(c.render.options.camera, "side");
  EXPECT_FALSE(c.render.options.draw_skeleton);
  EXPECT_EQ(c.quick.duration_s, 2.0);
  EXPECT_EQ(c.quick.width, 160);
  EXPECT_EQ(c.report.plot_joints, std::vector<std::string>{"LARM_JOINT3"});
}

TEST(ConfigTest, OutOfRangeNamesFileLineKeyValueAndRule) {
  EXPECT_EQ(ErrorOf("name: x\nfit:\n  limits:\n    velocity:\n      scale: -0.8\n"),
            "exp/test.yaml:5: fit.limits.velocity.scale = -0.8 must be in (0, 2]");
  EXPECT_THAT(ErrorOf("fit: {knot_period_s: 0}"), HasSubstr("fit.knot_period_s = 0 must be in (0, 5]"));
  EXPECT_THAT(ErrorOf("refine: {levels: 9}"), HasSubstr("refine.levels = 9 must be an integer in [0, 4]"));
  EXPECT_THAT(ErrorOf("motion: {trim_start_s: -1}"), HasSubstr("motion.trim_start_s = -1 must be in [0, 86400]"));
  EXPECT_THAT(ErrorOf("render: {width: 2}"), HasSubstr("render.width = 2 must be an integer in [16, 4096]"));
  EXPECT_THAT(ErrorOf("replay: {stop_threshold: {fraction_of_range: 0}}"),
              HasSubstr("replay.stop_threshold.fraction_of_range = 0 must be in (0, 1]"));
}

TEST(ConfigTest, NanAndInfinityAreRejected) {
  EXPECT_THAT(ErrorOf("fit: {limits: {torque: {scale: .nan}}}"),
              HasSubstr("fit.limits.torque.scale = .nan must be a finite number"));
  EXPECT_THAT(ErrorOf("fit: {knot_period_s: .inf}"), HasSubstr("fit.knot_period_s = .inf must be a finite number"));
}

TEST(ConfigTest, WrongTypesAreRejected) {
  EXPECT_THAT(ErrorOf("fit: {knot_period_s: fast}"), HasSubstr("fit.knot_period_s = fast must be a number"));
  EXPECT_THAT(ErrorOf("fit: {knot_period_s: null}"), HasSubstr("fit.knot_period_s = null must be a number"));
  EXPECT_THAT(ErrorOf("fit: {knot_period_s: [1]}"), HasSubstr("fit.knot_period_s = [1] must be a number"));
  EXPECT_THAT(ErrorOf("refine: {levels: 1.5}"), HasSubstr("refine.levels = 1.5 must be an integer"));
  EXPECT_THAT(ErrorOf("refine: {density: maybe}"), HasSubstr("refine.density = maybe must be true or false"));
  EXPECT_THAT(ErrorOf("refine: {keep_performed_level: 2}"),
              HasSubstr("refine.keep_performed_level = 2 must be true or false"));
  EXPECT_THAT(ErrorOf("fit: 3"), HasSubstr("fit = 3 must be a map with keys solver, knot_period_s"));
  EXPECT_THAT(ErrorOf("fit: {limits: {torque: null}}"), HasSubstr("fit.limits.torque = null must be a map"));
  EXPECT_THAT(ErrorOf("fit: {joints: RARM_JOINT0}"), HasSubstr("fit.joints = RARM_JOINT0 must be a list of joint names"));
  EXPECT_THAT(ErrorOf("fit: {joints: [A, A]}"), HasSubstr("must not repeat A"));
  EXPECT_THAT(ErrorOf("fit: {hand: {intervals_s: [[2, 1]]}}"),
              HasSubstr("fit.hand.intervals_s = [[2, 1]] must be a list of [start, end] pairs"));
  EXPECT_THAT(ErrorOf("- a\n- b\n"), HasSubstr("exp/test.yaml: the config must be a YAML map"));
}

TEST(ConfigTest, SelfContactStopsIsABoolDefaultingToTrue) {
  EXPECT_TRUE(Parse("{}").replay.self_contact_stops);
  EXPECT_TRUE(ReplayOptions().self_contact_stops);
  EXPECT_FALSE(Parse("replay: {self_contact_stops: false}").replay.self_contact_stops);
  EXPECT_TRUE(Parse("replay: {self_collision: false, self_contact_stops: true}").replay.self_contact_stops);
  EXPECT_FALSE(Parse("{}", {ParseOverride("replay.self_contact_stops=false")}).replay.self_contact_stops);
  EXPECT_EQ(ErrorOf("replay:\n  self_contact_stops: sometimes\n"),
            "exp/test.yaml:2: replay.self_contact_stops = sometimes must be true or false");
  EXPECT_THAT(ErrorOf("replay: {self_contact_stops: 1.5}"),
              HasSubstr("replay.self_contact_stops = 1.5 must be true or false"));
  // the resolved config writes it and reads it back
  const std::string text = ResolvedConfigYaml(Parse("replay: {self_contact_stops: false}"));
  EXPECT_THAT(text, HasSubstr("self_contact_stops: false"));
  EXPECT_FALSE(ParseConfig(text, "config.resolved.yaml", "/nonexistent-dir").replay.self_contact_stops);
}

TEST(ConfigTest, EnumsListTheirChoices) {
  EXPECT_THAT(ErrorOf("fit: {solver: lbfgs}"), HasSubstr("fit.solver = lbfgs must be one of alm|ipopt|thesis|none"));
  EXPECT_THAT(ErrorOf("fit: {limits: {velocity: {mode: half}}}"),
              HasSubstr("fit.limits.velocity.mode = half must be one of exact|thesis"));
  EXPECT_THAT(ErrorOf("expect: maybe"), HasSubstr("exp/test.yaml:1: expect = maybe must be pass or fail"));
  EXPECT_THAT(ErrorOf("replay: {interpolation: cubic}"), HasSubstr("must be one of linear|hold"));
  EXPECT_THAT(ErrorOf("refine: {refit_solver: thesis}"),
              HasSubstr("refine.refit_solver = thesis must be one of auto|alm|ipopt"));
}

TEST(ConfigTest, RefitSolverDefaultsToAutoAndRoundTrips) {
  EXPECT_EQ(Parse("name: x").refine.refit_solver, RefineOptions::RefitSolver::kAuto);
  const ExperimentConfig c = Parse("refine: {refit_solver: alm}");
  EXPECT_EQ(c.refine.refit_solver, RefineOptions::RefitSolver::kAlm);
  const std::string text = ResolvedConfigYaml(c);
  EXPECT_THAT(text, HasSubstr("refit_solver: alm"));
  EXPECT_EQ(ParseConfig(text, "config.resolved.yaml", "/nonexistent-dir").refine.refit_solver,
            RefineOptions::RefitSolver::kAlm);
}

TEST(ConfigTest, UnknownKeysNameTheKeyPathAndTheKnownKeys) {
  EXPECT_EQ(ErrorOf("name: x\nfit:\n  limits:\n    velocity:\n      scal: 0.8\n"),
            "exp/test.yaml:5: unknown key fit.limits.velocity.scal (known keys under fit.limits.velocity: scale, mode)");
  EXPECT_THAT(ErrorOf("colour: red"), HasSubstr("exp/test.yaml:1: unknown key colour (known keys: name, description"));
}

TEST(ConfigTest, DuplicateKeysAndSyntaxErrorsAreRejected) {
  EXPECT_THAT(ErrorOf("name: a\nname: b\n"), HasSubstr("exp/test.yaml:2: key name appears twice"));
  EXPECT_THAT(ErrorOf("fit: {knot_period_s: 0.2\n"), HasSubstr("exp/test.yaml:2:1: YAML syntax error"));
}

TEST(ConfigTest, NameMustBeUsableAsDirectory) {
  EXPECT_THAT(ErrorOf("name: ../x"), HasSubstr("name = ../x must use only letters, digits"));
  EXPECT_THAT(ErrorOf("name: \"\""), HasSubstr("must not be empty"));
}

TEST(ConfigTest, BuiltinSourceMustBeTheDemo) {
  EXPECT_THAT(ErrorOf("motion: {source: 'builtin:other'}"),
              HasSubstr("motion.source = builtin:other must be builtin:demo or a BVH file"));
}

TEST_F(ConfigFileTest, RelativePathsResolveAgainstTheConfigDirectory) {
  Write("clip.bvh", "HIERARCHY\n");
  const std::string path = Write("sub/exp.yaml", "motion: {source: ../clip.bvh}\nmodel: ../model.xml\n");
  Write("model.xml", "<mujoco/>\n");
  const ExperimentConfig c = LoadConfig(path);
  EXPECT_EQ(c.motion.source_path, (dir_ / "clip.bvh").string());
  EXPECT_EQ(c.model, (dir_ / "model.xml").string());
  EXPECT_EQ(c.name, "exp");
}

TEST_F(ConfigFileTest, MissingSourceNamesKeyAndResolvedPath) {
  const std::string path = Write("sub/exp.yaml", "motion:\n  source: ../nope.bvh\n");
  try {
    LoadConfig(path);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ":2: motion.source = ../nope.bvh must name an existing BVH file"));
    EXPECT_THAT(e.what(), HasSubstr((dir_ / "nope.bvh").string()));
  }
}

TEST_F(ConfigFileTest, MissingConfigFileIsAConfigError) {
  try {
    LoadConfig((dir_ / "absent.yaml").string());
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("absent.yaml: cannot read the experiment config"));
  }
}

TEST(OverrideTest, ParsesKeyValue) {
  const ConfigOverride o = ParseOverride("fit.limits.velocity.scale=0.8");
  EXPECT_EQ(o.key, "fit.limits.velocity.scale");
  EXPECT_EQ(o.value, "0.8");
  EXPECT_EQ(ParseOverride("a=b=c").value, "b=c");
  EXPECT_THAT([] { ParseOverride("fit.solver"); }, ::testing::ThrowsMessage<ConfigError>(HasSubstr("must be key=value")));
  EXPECT_THAT([] { ParseOverride("=3"); }, ::testing::ThrowsMessage<ConfigError>(HasSubstr("must be key=value")));
}

TEST(OverrideTest, SetsDottedPathsWithYamlValues) {
  const ExperimentConfig c = Parse("fit: {limits: {velocity: {scale: 0.9}}}",
                                   {ParseOverride("fit.limits.velocity.scale=0.7"), ParseOverride("fit.joints=[RARM_JOINT3]"),
                                    ParseOverride("fit.limits.torque.scale=null"), ParseOverride("refine.levels=0"),
                                    ParseOverride("replay.stop_threshold={rad: 0.2}"), ParseOverride("name=other")});
  EXPECT_EQ(*c.fit.limits.velocity_scale, 0.7);
  EXPECT_EQ(c.fit.joints, std::vector<std::string>{"RARM_JOINT3"});
  EXPECT_FALSE(c.fit.limits.torque_scale.has_value());
  EXPECT_EQ(c.refine.levels, 0);
  EXPECT_EQ(*c.replay.stop_rad, 0.2);
  EXPECT_EQ(c.name, "other");
}

TEST(OverrideTest, LaterOverridesWin) {
  const ExperimentConfig c = Parse("{}", {ParseOverride("refine.levels=1"), ParseOverride("refine.levels=2")});
  EXPECT_EQ(c.refine.levels, 2);
}

TEST(OverrideTest, UnknownKeyIsAnError) {
  EXPECT_EQ(ErrorOf("{}", {ParseOverride("fit.limits.velocity.scal=1")}),
            "exp/test.yaml: --set fit.limits.velocity.scal=1: unknown key fit.limits.velocity.scal (known keys under "
            "fit.limits.velocity: scale, mode)");
  EXPECT_THAT(ErrorOf("{}", {ParseOverride("colour=red")}), HasSubstr("--set colour=red: unknown key colour"));
}

TEST(OverrideTest, BadValuesNameTheSetFlag) {
  EXPECT_EQ(ErrorOf("{}", {ParseOverride("fit.knot_period_s=0")}),
            "exp/test.yaml: --set fit.knot_period_s=0: fit.knot_period_s = 0 must be in (0, 5]");
  EXPECT_THAT(ErrorOf("{}", {ParseOverride("fit.joints=[a")}), HasSubstr("--set fit.joints=[a: value is not valid YAML"));
}

TEST_F(ConfigFileTest, OverridePathsResolveLikeConfigValues) {
  Write("sub/clip.bvh", "HIERARCHY\n");
  const std::string path = Write("sub/exp.yaml", "name: x\n");
  const ExperimentConfig c = LoadConfig(path, {ParseOverride("motion.source=clip.bvh")});
  EXPECT_EQ(c.motion.source_path, (dir_ / "sub/clip.bvh").string());
}

TEST(ResolvedConfigTest, RoundTripsEveryField) {
  const ExperimentConfig c = Parse(R"(
name: rt
description: "a: b"
expect: fail
fit: {solver: thesis, knot_period_s: 0.1, joints: [RARM_JOINT0], limits: {angle_buffer_rad: null, acceleration: {limit: 50}},
      hand: {intervals_s: [[0.5, 1.25]]}}
replay: {stop_threshold: {rad: 0.2}}
motion: {duration_s: 1.5}
)");
  const std::string text = ResolvedConfigYaml(c);
  const ExperimentConfig back = ParseConfig(text, "config.resolved.yaml", "/nonexistent-dir");
  EXPECT_EQ(ResolvedConfigYaml(back), text);
  EXPECT_EQ(back.name, "rt");
  EXPECT_EQ(back.description, "a: b");
  EXPECT_FALSE(back.expect_pass);
  EXPECT_EQ(back.model, c.model);
  EXPECT_EQ(back.fit.knot_period_s, 0.1);
  EXPECT_FALSE(back.fit.limits.angle_buffer_rad.has_value());
  EXPECT_EQ(*back.fit.limits.acceleration_limit, 50.0);
  EXPECT_EQ(back.fit.hand.intervals_s, c.fit.hand.intervals_s);
  EXPECT_EQ(*back.replay.stop_rad, 0.2);
  EXPECT_EQ(*back.motion.duration_s, 1.5);
  EXPECT_THAT(text, HasSubstr("  limits:\n    angle_buffer_rad: null\n"));
}

TEST(ResolvedConfigTest, ReferenceListsEveryKeyWithDefault) {
  const std::vector<ConfigKeyDoc> docs = ConfigReference();
  std::map<std::string, std::string> defaults;
  for (const ConfigKeyDoc& d : docs) defaults[d.key] = d.default_value;
  EXPECT_EQ(defaults.at("fit.knot_period_s"), "0.2");
  EXPECT_EQ(defaults.at("fit.limits.acceleration.limit"), "null");
  EXPECT_EQ(defaults.at("fit.solver"), "ipopt");
  EXPECT_EQ(defaults.at("render.camera"), "\"front\"");
  EXPECT_EQ(defaults.at("replay.stop_threshold.fraction_of_range"), "0.02");
  EXPECT_EQ(defaults.count("report.plot_joints"), 1u);
}

TEST(ResolvedConfigTest, ReadmeDocumentsEveryKeyWithItsDefault) {
  // tests run from the repo root
  std::ifstream in("README.md");
  ASSERT_TRUE(in) << "README.md not found from " << fs::current_path();
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const ConfigKeyDoc& d : ConfigReference()) {
    std::string value = d.default_value;
    EXPECT_THAT(readme, HasSubstr("| `" + d.key + "` | `" + value + "` |")) << "README config reference lacks " << d.key;
  }
}

}  // namespace
}  // namespace odori

namespace odori {
namespace {

// The fit's options have one rule set (fit/fit_options.h FitOptionRules):
// the config reader rejects exactly what FitOptions::Validate rejects, with
// the same rule text, for every fit.* key a config can set.
TEST(FitOptionRulesTest, ConfigAndValidateApplyTheSameRule) {
  std::set<std::string> config_keys;
  for (const ConfigKeyDoc& doc : ConfigReference()) config_keys.insert(doc.key);
  int checked = 0;
  for (const FitOptionRule& r : FitOptionRules()) {
    if (!config_keys.count(r.key)) continue;
    ++checked;
    // a value just outside the rule, on whichever side it is bounded
    const bool upper = std::isfinite(r.rule.hi);
    const double outside = upper ? r.rule.hi + 1.0 : r.rule.lo - 1.0;
    const std::string value = ShortestText(outside);
    const std::string rule_text = value + " " + r.rule.Text();
    EXPECT_THAT(ErrorOf("{}", {ParseOverride(std::string(r.key) + "=" + value)}),
                HasSubstr(std::string(r.key) + " = " + rule_text))
        << r.key;
    // Validate says the same of the same value
    ExperimentConfig config = Parse("{}");
    FitOptions options = config.fit;
    const std::string key = r.key;
    if (key == "fit.knot_period_s") options.knot_period_s = outside;
    else if (key == "fit.limits.angle_buffer_rad") options.limits.angle_buffer_rad = outside;
    else if (key == "fit.limits.velocity.scale") options.limits.velocity_scale = outside;
    else if (key == "fit.limits.acceleration.limit") options.limits.acceleration_limit = outside;
    else if (key == "fit.limits.torque.scale") options.limits.torque_scale = outside;
    else if (key == "fit.limits.torque.servo_error_fraction") options.limits.servo_error_fraction = outside;
    else if (key == "fit.limits.collision.margin_m") options.limits.collision_margin_m = outside;
    else if (key == "fit.hand.weight") options.hand.weight = outside;
    else if (key == "fit.thesis.del") options.thesis.del = outside;
    else if (key == "fit.thesis.max_allowable") options.thesis.max_allowable = static_cast<int>(outside);
    else ADD_FAILURE() << "the test does not set " << key;
    ASSERT_EQ(r.get(options), outside) << key;
    try {
      options.Validate();
      ADD_FAILURE() << key << " = " << value << " passed Validate";
    } catch (const FitOptionError& e) {
      EXPECT_EQ(e.key(), key);
      EXPECT_EQ(std::string(e.what()), key + " = " + rule_text);
    }
  }
  EXPECT_EQ(checked, 10);  // every numeric fit.* key of the config
  // and the defaults pass both
  EXPECT_NO_THROW(Parse("{}").fit.Validate());
}

TEST(FitOptionRulesTest, ValidateRejectsNonFiniteValuesAndBadTorqueCaps) {
  FitOptions options;
  options.limits.acceleration_limit = std::numeric_limits<double>::infinity();  // (0, inf) still excludes inf
  EXPECT_THROW(options.Validate(), FitOptionError);
  options.limits.acceleration_limit = std::nan("");
  EXPECT_THROW(options.Validate(), FitOptionError);
  options.limits.acceleration_limit.reset();
  options.limits.torque_cap_nm = {10.0, 0.0};
  try {
    options.Validate();
    ADD_FAILURE() << "a zero torque cap passed";
  } catch (const FitOptionError& e) {
    EXPECT_THAT(e.what(), HasSubstr("torque cap of model joint 1 = 0 N m must be > 0"));
  }
}

}  // namespace
}  // namespace odori
