#include "experiment/config.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "experiment/number_format.h"
#include "experiment/yaml_text.h"
#include "motion/joint_trajectory.h"
#include "motion/text_encoding.h"

namespace odori {
namespace {

namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();
// A config is a page of YAML: 1 MiB holds any real one, and caps what a
// hostile file can make yaml-cpp allocate (README "Reliability").
constexpr std::uintmax_t kMaxConfigBytes = 1 << 20;
// The shortest duration that leaves kMinMotionSamples at 200 Hz [s].
constexpr double kMinDurationSeconds = (kMinMotionSamples - 1) / kControlRateHz;

// Where a value came from: the file (with line) or the --set that wrote it.
struct Context {
  std::string origin;    // config file as named
  std::string base_dir;  // absolute
  std::vector<std::pair<std::string, std::string>> overrides;  // key, "--set key=value"
};

std::string FlowText(const YAML::Node& node) { return YamlFlowText(node); }

std::string Where(const Context& ctx, const std::string& path, const YAML::Node& node) {
  // the last --set covering this key wins, as it did when applied
  for (auto it = ctx.overrides.rbegin(); it != ctx.overrides.rend(); ++it) {
    const std::string& key = it->first;
    if (path == key || path.rfind(key + ".", 0) == 0 || key.rfind(path + ".", 0) == 0)
      return ctx.origin + ": " + it->second;
  }
  if (node.IsDefined() && !node.Mark().is_null()) return ctx.origin + ":" + std::to_string(node.Mark().line + 1);
  return ctx.origin;
}

[[noreturn]] void Fail(const Context& ctx, const std::string& path, const YAML::Node& node, const std::string& rule) {
  throw ConfigError(Where(ctx, path, node) + ": " + path + " = " + FlowText(node) + " " + rule);
}

// A closed/open interval rule (fit/value_rule.h), printed like "(0, 2]" or "> 0".
using Range = ValueRule;

double ReadDouble(const YAML::Node& node, const Context& ctx, const std::string& path, const Range& range) {
  if (!node.IsScalar()) Fail(ctx, path, node, "must be a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    Fail(ctx, path, node, "must be a number");
  }
  if (!std::isfinite(value)) Fail(ctx, path, node, "must be a finite number (null disables a limit where allowed)");
  if (!range.Contains(value)) Fail(ctx, path, node, range.Text());
  return value;
}

int ReadInt(const YAML::Node& node, const Context& ctx, const std::string& path, int lo, int hi) {
  if (!node.IsScalar()) Fail(ctx, path, node, "must be an integer");
  long long value = 0;
  try {
    value = node.as<long long>();
  } catch (const YAML::Exception&) {
    Fail(ctx, path, node, "must be an integer");
  }
  if (value < lo || value > hi)
    Fail(ctx, path, node, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(value);
}

bool ReadBool(const YAML::Node& node, const Context& ctx, const std::string& path) {
  if (!node.IsScalar()) Fail(ctx, path, node, "must be true or false");
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    Fail(ctx, path, node, "must be true or false");
  }
}

std::string ReadString(const YAML::Node& node, const Context& ctx, const std::string& path) {
  if (!node.IsScalar()) Fail(ctx, path, node, "must be a string");
  return node.Scalar();
}

std::string Resolve(const std::string& base_dir, const std::string& value) {
  fs::path p(value);
  if (p.is_relative()) p = fs::path(base_dir) / p;
  return p.lexically_normal().string();
}

// Why `path` is not a readable regular file ("" when it is).
std::string NotARegularFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) return "no such file";
  if (fs::is_directory(status)) return "it is a directory";
  if (!fs::is_regular_file(status)) return "not a regular file";
  return "";
}

// The resolved path must exist as a file and, since results name it in
// JSON, be UTF-8.
void CheckInputFile(const Context& ctx, const std::string& path, const YAML::Node& n, const std::string& what,
                    const std::string& resolved) {
  if (!IsValidUtf8(resolved))
    Fail(ctx, path, n, "must be a path in UTF-8 (the resolved path " + resolved + " is not)");
  const std::string why = NotARegularFile(resolved);
  if (!why.empty())
    Fail(ctx, path, n, "must name an existing " + what + " (resolved against the config's directory: " + resolved +
                           ": " + why + ")");
}

// One config key: how to read it, how to write it back.
struct Field {
  std::string path;
  std::string default_text;  // for the reference; empty = from the default config
  std::string doc;
  std::function<void(const YAML::Node&, const Context&, ExperimentConfig&)> read;
  std::function<void(YAML::Emitter&, const ExperimentConfig&)> write;
};

void EmitNumber(YAML::Emitter& out, double v) { out << FormatNumber(v); }
void EmitOptional(YAML::Emitter& out, const std::optional<double>& v) {
  if (v)
    EmitNumber(out, *v);
  else
    out << YAML::Null;
}
void EmitString(YAML::Emitter& out, const std::string& s) { out << YAML::DoubleQuoted << s; }

template <typename Get>
Field DoubleField(const std::string& path, Get get, Range range, const std::string& doc) {
  Field f;
  f.path = path;
  f.doc = doc + "; " + range.Text();
  f.read = [=](const YAML::Node& n, const Context& ctx, ExperimentConfig& c) { get(c) = ReadDouble(n, ctx, path, range); };
  f.write = [=](YAML::Emitter& out, const ExperimentConfig& c) { EmitNumber(out, get(c)); };
  return f;
}

template <typename Get>
Field OptionalDoubleField(const std::string& path, Get get, Range range, const std::string& doc) {
  Field f;
  f.path = path;
  f.doc = doc + "; " + range.Text() + ", or null";
  f.read = [=](const YAML::Node& n, const Context& ctx, ExperimentConfig& c) {
    if (n.IsNull())
      get(c) = std::nullopt;
    else
      get(c) = ReadDouble(n, ctx, path, range);
  };
  f.write = [=](YAML::Emitter& out, const ExperimentConfig& c) { EmitOptional(out, get(c)); };
  return f;
}

template <typename Get>
Field IntField(const std::string& path, Get get, int lo, int hi, const std::string& doc) {
  Field f;
  f.path = path;
  f.doc = doc + "; integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  f.read = [=](const YAML::Node& n, const Context& ctx, ExperimentConfig& c) { get(c) = ReadInt(n, ctx, path, lo, hi); };
  f.write = [=](YAML::Emitter& out, const ExperimentConfig& c) { out << get(c); };
  return f;
}

template <typename Get>
Field BoolField(const std::string& path, Get get, const std::string& doc) {
  Field f;
  f.path = path;
  f.doc = doc + "; true or false";
  f.read = [=](const YAML::Node& n, const Context& ctx, ExperimentConfig& c) { get(c) = ReadBool(n, ctx, path); };
  f.write = [=](YAML::Emitter& out, const ExperimentConfig& c) { out << (get(c) ? "true" : "false"); };
  return f;
}

template <typename Get>
Field StringField(const std::string& path, Get get, const std::string& doc,
                  std::function<std::string(const std::string&)> check = nullptr) {
  Field f;
  f.path = path;
  f.doc = doc;
  f.read = [=](const YAML::Node& n, const Context& ctx, ExperimentConfig& c) {
    std::string value = ReadString(n, ctx, path);
    if (check) {
      const std::string rule = check(value);
      if (!rule.empty()) Fail(ctx, path, n, rule);
    }
    get(c) = value;
  };
  f.write = [=](YAML::Emitter& out, const ExperimentConfig& c) { EmitString(out, get(c)); };
  return f;
}

template <typename E, typename Get>
Field EnumField(const std::string& path, Get get, std::vector<std::pair<std::string, E>> names, const std::string& doc) {
  std::string choices;
  for (const auto& [name, value] : names) choices += (choices.empty() ? "" : "|") + name;
  Field f;
  f.path = path;
  f.doc = doc + "; one of " + choices;
  f.read = [=](const YAML::Node& n, const Context& ctx, ExperimentConfig& c) {
    const std::string text = n.IsScalar() ? n.Scalar() : std::string();
    for (const auto& [name, value] : names) {
      if (name == text) {
        get(c) = value;
        return;
      }
    }
    Fail(ctx, path, n, "must be one of " + choices);
  };
  f.write = [=](YAML::Emitter& out, const ExperimentConfig& c) {
    for (const auto& [name, value] : names)
      if (value == get(c)) out << name;
  };
  return f;
}

// A path value: resolved against the config's directory, must exist when
// `must_exist`; `builtin` (e.g. "builtin:demo") passes through unresolved.
template <typename Get>
Field PathField(const std::string& path, Get get, const std::string& default_text, const std::string& doc,
                bool must_exist, bool allow_empty) {
  Field f;
  f.path = path;
  f.default_text = default_text;
  f.doc = doc;
  f.read = [=](const YAML::Node& n, const Context& ctx, ExperimentConfig& c) {
    const std::string value = ReadString(n, ctx, path);
    if (value.empty()) {
      if (!allow_empty) Fail(ctx, path, n, "must be a file path");
      get(c) = "";
      return;
    }
    const std::string resolved = Resolve(ctx.base_dir, value);
    if (must_exist) CheckInputFile(ctx, path, n, "file", resolved);
    if (!IsValidUtf8(resolved)) Fail(ctx, path, n, "must be a path in UTF-8 (the resolved path " + resolved + " is not)");
    get(c) = resolved;
  };
  f.write = [=](YAML::Emitter& out, const ExperimentConfig& c) { EmitString(out, get(c)); };
  return f;
}

template <typename Get>
Field StringListField(const std::string& path, Get get, const std::string& doc) {
  Field f;
  f.path = path;
  f.doc = doc;
  f.read = [=](const YAML::Node& n, const Context& ctx, ExperimentConfig& c) {
    if (!n.IsSequence()) Fail(ctx, path, n, "must be a list of joint names");
    std::vector<std::string> values;
    std::set<std::string> seen;
    for (const YAML::Node& item : n) {
      if (!item.IsScalar() || item.Scalar().empty()) Fail(ctx, path, n, "must be a list of joint names");
      if (!seen.insert(item.Scalar()).second) Fail(ctx, path, n, "must not repeat " + item.Scalar());
      values.push_back(item.Scalar());
    }
    get(c) = values;
  };
  f.write = [=](YAML::Emitter& out, const ExperimentConfig& c) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const std::string& s : get(c)) out << s;
    out << YAML::EndSeq;
  };
  return f;
}

Field IntervalsField() {
  const std::string path = "fit.hand.intervals_s";
  Field f;
  f.path = path;
  f.doc = "time intervals [s] where the hand term (thesis eq. 5.2) is on, a list of at most 1000 [start, end] with "
          "0 <= start < end; [] = off";
  f.read = [=](const YAML::Node& n, const Context& ctx, ExperimentConfig& c) {
    constexpr size_t kMaxIntervals = 1000;  // a dance has a handful; each costs a pass over the samples
    const std::string rule = "must be a list of [start, end] pairs with 0 <= start < end [s]";
    if (!n.IsSequence()) Fail(ctx, path, n, rule);
    if (n.size() > kMaxIntervals)
      throw ConfigError(Where(ctx, path, n) + ": " + path + " has " + std::to_string(n.size()) +
                        " intervals, more than the cap of 1000");
    std::vector<std::pair<double, double>> values;
    for (const YAML::Node& item : n) {
      if (!item.IsSequence() || item.size() != 2) Fail(ctx, path, n, rule);
      double a = 0.0, b = 0.0;
      try {
        a = item[0].as<double>();
        b = item[1].as<double>();
      } catch (const YAML::Exception&) {
        Fail(ctx, path, n, rule);
      }
      if (!std::isfinite(a) || !std::isfinite(b) || a < 0.0 || !(a < b)) Fail(ctx, path, n, rule);
      values.emplace_back(a, b);
    }
    c.fit.hand.intervals_s = values;
  };
  f.write = [](YAML::Emitter& out, const ExperimentConfig& c) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const auto& [a, b] : c.fit.hand.intervals_s) {
      out << YAML::Flow << YAML::BeginSeq;
      EmitNumber(out, a);
      EmitNumber(out, b);
      out << YAML::EndSeq;
    }
    out << YAML::EndSeq;
  };
  return f;
}

std::string CheckName(const std::string& name) {
  if (name.empty()) return "must not be empty";
  for (char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' ||
                    ch == '-' || ch == '.';
    if (!ok) return "must use only letters, digits, '_', '-' and '.' (it names the results directory)";
  }
  if (name == "." || name == "..") return "must not be . or ..";
  return "";
}

std::string CheckNonEmpty(const std::string& s) { return s.empty() ? "must not be empty" : ""; }

// The whole schema, in file order (ResolvedConfigYaml writes this order).
const std::vector<Field>& Fields() {
  static const std::vector<Field> fields = [] {
    std::vector<Field> v;
    v.push_back(StringField("name", [](auto& c) -> auto& { return c.name; },
                            "experiment name, names the results directory; default: the config file's stem", CheckName));
    v.back().default_text = "<file stem>";
    v.push_back(StringField("description", [](auto& c) -> auto& { return c.description; },
                            "what the experiment reproduces (figure or claim)"));
    v.push_back(BoolField("expect", [](auto& c) -> auto& { return c.expect_pass; }, "expected verdict"));
    // expect is spelled pass|fail, not a bool: replace reader and writer
    v.back().doc = "expected verdict; pass or fail";
    v.back().read = [](const YAML::Node& n, const Context& ctx, ExperimentConfig& c) {
      const std::string text = n.IsScalar() ? n.Scalar() : "";
      if (text == "pass")
        c.expect_pass = true;
      else if (text == "fail")
        c.expect_pass = false;
      else
        Fail(ctx, "expect", n, "must be pass or fail");
    };
    v.back().write = [](YAML::Emitter& out, const ExperimentConfig& c) { out << (c.expect_pass ? "pass" : "fail"); };
    v.push_back(PathField("model", [](auto& c) -> auto& { return c.model; }, "models/hrp2_upper.xml (source root)",
                          "HRP-2 MJCF model", true, false));
    v.push_back(PathField("scene", [](auto& c) -> auto& { return c.scene; }, "scenes/stage.xml (source root)",
                          "MJCF scene for rendering (includes the model)", false, false));
    {
      Field f;
      f.path = "motion.source";
      f.default_text = kBuiltinDemo;
      f.doc = "builtin:demo or a BVH file";
      f.read = [](const YAML::Node& n, const Context& ctx, ExperimentConfig& c) {
        const std::string value = ReadString(n, ctx, "motion.source");
        if (value == kBuiltinDemo) {
          c.motion.source = value;
          c.motion.source_path.clear();
          return;
        }
        if (value.rfind("builtin:", 0) == 0) Fail(ctx, "motion.source", n, "must be builtin:demo or a BVH file");
        if (value.empty()) Fail(ctx, "motion.source", n, "must be builtin:demo or a BVH file");
        const std::string resolved = Resolve(ctx.base_dir, value);
        CheckInputFile(ctx, "motion.source", n, "BVH file", resolved);
        c.motion.source = value;
        c.motion.source_path = resolved;
      };
      f.write = [](YAML::Emitter& out, const ExperimentConfig& c) {
        EmitString(out, c.motion.source_path.empty() ? c.motion.source : c.motion.source_path);
      };
      v.push_back(f);
    }
    v.push_back(DoubleField("motion.trim_start_s", [](auto& c) -> auto& { return c.motion.trim_start_s; },
                            NonNegative(kMaxMotionSeconds), "lead-in dropped from the clip [s]"));
    v.push_back(OptionalDoubleField("motion.duration_s", [](auto& c) -> auto& { return c.motion.duration_s; },
                                    Range{kMinDurationSeconds, kMaxMotionSeconds},
                                    "seconds of clip used after the trim, at least 4 samples [s]; null = whole clip"));
    v.push_back(PathField("motion.dialect_file", [](auto& c) -> auto& { return c.motion.dialect_file; }, "\"\"",
                          "YAML joint->segment mapping of the BVH skeleton; \"\" = detect", true, true));
    v.push_back(DoubleField("motion.hand_opening_rad", [](auto& c) -> auto& { return c.motion.hand_opening_rad; },
                            Range{-1.0, 1.0}, "the hands (JOINT6) are held at this angle [rad]"));
    v.push_back(EnumField<SolverKind>("fit.solver", [](auto& c) -> auto& { return c.fit.solver; },
                                      {{"alm", SolverKind::kAlm}, {"ipopt", SolverKind::kIpopt}, {"thesis", SolverKind::kThesis}, {"none", SolverKind::kNone}},
                                      "alm = augmented Lagrangian over Ceres, ipopt = IPOPT's interior point on the same problem, thesis = the thesis's per-period "
                                      "projection (ch. 5.2), none = raw retargeted motion (negative control)"));
    v.push_back(DoubleField("fit.knot_period_s", [](auto& c) -> auto& { return c.fit.knot_period_s; }, FitOptionRuleOf("fit.knot_period_s"),
                            "knot period T of the level-0 spline [s]"));
    v.push_back(StringListField("fit.joints", [](auto& c) -> auto& { return c.fit.joints; },
                                "joints optimized; [] = every joint but the hands (JOINT6)"));
    v.push_back(OptionalDoubleField("fit.limits.angle_buffer_rad",
                                    [](auto& c) -> auto& { return c.fit.limits.angle_buffer_rad; },
                                    FitOptionRuleOf("fit.limits.angle_buffer_rad"),
                                    "control points kept inside [lower + buffer, upper - buffer] [rad]; null = no angle limit"));
    v.push_back(OptionalDoubleField("fit.limits.velocity.scale",
                                    [](auto& c) -> auto& { return c.fit.limits.velocity_scale; },
                                    FitOptionRuleOf("fit.limits.velocity.scale"),
                                    "|q̇| <= scale x the model's velocity limit; null = no velocity limit"));
    v.push_back(EnumField<VelocityMode>("fit.limits.velocity.mode", [](auto& c) -> auto& { return c.fit.limits.velocity_mode; },
                                        {{"exact", VelocityMode::kExact}, {"thesis", VelocityMode::kThesis}},
                                        "exact = true span peak; thesis = begin and middle of each span only (peak <= 1.25x)"));
    v.push_back(OptionalDoubleField("fit.limits.acceleration.limit",
                                    [](auto& c) -> auto& { return c.fit.limits.acceleration_limit; },
                                    FitOptionRuleOf("fit.limits.acceleration.limit"),
                                    "|q̈| <= limit for every joint [rad/s^2]; null = no acceleration limit"));
    v.push_back(OptionalDoubleField("fit.limits.torque.scale", [](auto& c) -> auto& { return c.fit.limits.torque_scale; },
                                    FitOptionRuleOf("fit.limits.torque.scale"), "|τ| <= scale x the model's effort limit, τ by mj_inverse; null = no torque limit"));
    v.push_back(OptionalDoubleField("fit.limits.torque.servo_error_fraction",
                                    [](auto& c) -> auto& { return c.fit.limits.servo_error_fraction; },
                                    FitOptionRuleOf("fit.limits.torque.servo_error_fraction"),
                                    "caps each joint's torque limit at fraction x kp x the replay's stop threshold, the torque "
                                    "the PD servo delivers within that share of the threshold; null = effort only (thesis)"));
    v.push_back(EnumField<TorqueSamples>("fit.limits.torque.samples",
                                         [](auto& c) -> auto& { return c.fit.limits.torque_samples; },
                                         {{"all", TorqueSamples::kAll}, {"knots", TorqueSamples::kKnots}},
                                         "all = every 200 Hz sample; knots = span starts only, as the thesis did"));
    v.push_back(OptionalDoubleField("fit.limits.collision.margin_m",
                                    [](auto& c) -> auto& { return c.fit.limits.collision_margin_m; },
                                    FitOptionRuleOf("fit.limits.collision.margin_m"),
                                    "every geom pair MuJoCo can collide (contype/conaffinity, parent-child, <exclude>) keeps a "
                                    "signed distance >= margin at every 200 Hz sample [m]; null = no collision limit"));
    v.push_back(DoubleField("fit.hand.weight", [](auto& c) -> auto& { return c.fit.hand.weight; }, FitOptionRuleOf("fit.hand.weight"),
                            "w of the hand term, thesis eq. (5.2)"));
    v.push_back(IntervalsField());
    v.push_back(DoubleField("fit.thesis.del", [](auto& c) -> auto& { return c.fit.thesis.del; }, FitOptionRuleOf("fit.thesis.del"),
                            "thesis solver: step of p2 per force-search iteration [rad]"));
    v.push_back(IntField("fit.thesis.max_allowable", [](auto& c) -> auto& { return c.fit.thesis.max_allowable; }, static_cast<int>(FitOptionRuleOf("fit.thesis.max_allowable").lo),
                         static_cast<int>(FitOptionRuleOf("fit.thesis.max_allowable").hi),
                         "thesis solver: iterations allowed with |F| not decreasing (maxAllowable)"));
    v.push_back(IntField("refine.levels", [](auto& c) -> auto& { return c.refine.levels; }, 0, 4,
                         "hierarchical refinement levels (thesis ch. 5.3-5.6); 0 = off"));
    v.push_back(DoubleField("refine.error_threshold_rad", [](auto& c) -> auto& { return c.refine.error_threshold_rad; },
                            Positive(), "error detector thErr, thesis eq. (5.23) [rad]"));
    v.push_back(BoolField("refine.density", [](auto& c) -> auto& { return c.refine.density; },
                          "run the density detector (thesis ch. 5.4)"));
    v.push_back(BoolField("refine.keep_performed_level", [](auto& c) -> auto& { return c.refine.keep_performed_level; },
                          "where the finest level's replay fails, keep the finest level HRP-2 performs"));
    v.push_back(IntField("refine.min_window_control_points",
                         [](auto& c) -> auto& { return c.refine.min_window_control_points; }, 4, 1000,
                         "fewest control points re-optimized per window (thesis ch. 5.6)"));
    v.push_back(EnumField<RefineOptions::RefitSolver>(
        "refine.refit_solver", [](auto& c) -> auto& { return c.refine.refit_solver; },
        {{"auto", RefineOptions::RefitSolver::kAuto}, {"alm", RefineOptions::RefitSolver::kAlm}, {"ipopt", RefineOptions::RefitSolver::kIpopt}},
        "who re-fits the windows of an alm or ipopt fit: auto = the fit's solver, alm = alm without torque, torque "
        "blended back, ipopt = ipopt with torque optimized"));
    v.push_back(IntField("refine.refit_iterations", [](auto& c) -> auto& { return c.refine.refit_iterations; }, 1,
                         100000, "IPOPT iterations an ipopt refit may take over all its passes; what it leaves "
                                 "broken is blended back"));
    v.push_back(DoubleField("replay.physics_dt_s", [](auto& c) -> auto& { return c.replay.physics_dt_s; }, Positive(0.005),
                            "MuJoCo physics time step [s]"));
    v.push_back(EnumField<CommandInterpolation>(
        "replay.interpolation", [](auto& c) -> auto& { return c.replay.interpolation; },
        {{"linear", CommandInterpolation::kLinear}, {"hold", CommandInterpolation::kHold}},
        "servo command between 200 Hz samples"));
    v.push_back(DoubleField("replay.stop_threshold.fraction_of_range",
                            [](auto& c) -> auto& { return c.replay.stop_fraction_of_range; }, Positive(1.0),
                            "servo stop when |commanded - actual| > fraction x the joint's range"));
    v.push_back(OptionalDoubleField("replay.stop_threshold.rad", [](auto& c) -> auto& { return c.replay.stop_rad; },
                                    Positive(), "absolute stop threshold [rad] (hrpsys: 0.2); overrides the fraction; null = off"));
    v.push_back(BoolField("replay.self_collision", [](auto& c) -> auto& { return c.replay.self_collision; },
                          "arms collide with torso, head and each other"));
    v.push_back(BoolField("replay.self_contact_stops", [](auto& c) -> auto& { return c.replay.self_contact_stops; },
                          "a contact between two links of the robot stops the replay (reason self-contact); false = only logged in replay.contacts"));
    v.push_back(BoolField("replay.velocity_feedforward", [](auto& c) -> auto& { return c.replay.velocity_feedforward; },
                          "the servo's D term acts on the velocity error (true) or on -q̇ alone (false)"));
    v.push_back(BoolField("render.enabled", [](auto& c) -> auto& { return c.render.enabled; },
                          "render frames, video.mp4 and contact_sheet.png (--no-render turns it off)"));
    v.push_back(IntField("render.width", [](auto& c) -> auto& { return c.render.options.width; }, 16, 4096, "frame width [px]"));
    v.push_back(IntField("render.height", [](auto& c) -> auto& { return c.render.options.height; }, 16, 4096, "frame height [px]"));
    v.push_back(DoubleField("render.fps", [](auto& c) -> auto& { return c.render.options.fps; }, Positive(240.0),
                            "video frame rate [1/s]"));
    v.push_back(StringField("render.camera", [](auto& c) -> auto& { return c.render.options.camera; },
                            "a named camera of the scene", CheckNonEmpty));
    v.push_back(BoolField("render.skeleton", [](auto& c) -> auto& { return c.render.options.draw_skeleton; },
                          "draw the retargeted human (robot-scaled arms, orange) beside the robot"));
    v.push_back(DoubleField("quick.duration_s", [](auto& c) -> auto& { return c.quick.duration_s; },
                            Range{kMinDurationSeconds, kMaxMotionSeconds},
                            "--quick: seconds of clip used, at least 4 samples [s]"));
    v.push_back(IntField("quick.width", [](auto& c) -> auto& { return c.quick.width; }, 16, 4096, "--quick: frame width [px]"));
    v.push_back(IntField("quick.height", [](auto& c) -> auto& { return c.quick.height; }, 16, 4096, "--quick: frame height [px]"));
    v.push_back(StringListField("report.plot_joints", [](auto& c) -> auto& { return c.report.plot_joints; },
                                "joints plotted in plots/ (angle, velocity, acceleration, torque vs time)"));
    return v;
  }();
  return fields;
}

const std::map<std::string, const Field*>& FieldsByPath() {
  static const std::map<std::string, const Field*> by_path = [] {
    std::map<std::string, const Field*> m;
    for (const Field& f : Fields()) m[f.path] = &f;
    return m;
  }();
  return by_path;
}

// Every intermediate map path ("fit", "fit.limits", ...).
const std::set<std::string>& MapPaths() {
  static const std::set<std::string> paths = [] {
    std::set<std::string> s;
    for (const Field& f : Fields()) {
      for (size_t dot = f.path.find('.'); dot != std::string::npos; dot = f.path.find('.', dot + 1))
        s.insert(f.path.substr(0, dot));
    }
    return s;
  }();
  return paths;
}

// The keys directly under `prefix` ("" = top level), for error hints.
std::string ChildKeys(const std::string& prefix) {
  std::vector<std::string> keys;
  const std::string lead = prefix.empty() ? "" : prefix + ".";
  for (const Field& f : Fields()) {
    if (f.path.rfind(lead, 0) != 0) continue;
    const std::string rest = f.path.substr(lead.size());
    const std::string child = rest.substr(0, rest.find('.'));
    if (std::find(keys.begin(), keys.end(), child) == keys.end()) keys.push_back(child);
  }
  std::string text;
  for (const std::string& k : keys) text += (text.empty() ? "" : ", ") + k;
  return text;
}

void Walk(const YAML::Node& map, const std::string& prefix, const Context& ctx, ExperimentConfig& config) {
  std::set<std::string> seen;
  for (const auto& item : map) {
    const YAML::Node& key_node = item.first;
    const std::string key = key_node.IsScalar() ? key_node.Scalar() : FlowText(key_node);
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (!seen.insert(key).second)
      throw ConfigError(Where(ctx, path, key_node) + ": key " + path + " appears twice");
    const auto field = FieldsByPath().find(path);
    if (field != FieldsByPath().end()) {
      field->second->read(item.second, ctx, config);
    } else if (MapPaths().count(path)) {
      if (!item.second.IsMap()) Fail(ctx, path, item.second, "must be a map with keys " + ChildKeys(path));
      Walk(item.second, path, ctx, config);
    } else {
      throw ConfigError(Where(ctx, path, key_node) + ": unknown key " + path + " (known keys" +
                        (prefix.empty() ? "" : " under " + prefix) + ": " + ChildKeys(prefix) + ")");
    }
  }
}

ExperimentConfig DefaultConfig() {
  ExperimentConfig c;
  c.model = (fs::path(SourceRoot()) / "models" / "hrp2_upper.xml").lexically_normal().string();
  c.scene = (fs::path(SourceRoot()) / "scenes" / "stage.xml").lexically_normal().string();
  return c;
}

bool IsKnownKey(const std::string& key) { return FieldsByPath().count(key) || MapPaths().count(key); }

// Writes `value` at dotted `key` into the tree, creating maps on the way.
void SetAtPath(YAML::Node& root, const std::string& key, const YAML::Node& value) {
  YAML::Node cur = root;
  size_t start = 0;
  while (true) {
    const size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (dot == std::string::npos) {
      cur[part] = value;
      return;
    }
    if (!cur[part].IsMap()) cur[part] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = cur[part];
    cur.reset(next);
    start = dot + 1;
  }
}

}  // namespace

std::string SourceRoot() {
#ifdef ODORI_SOURCE_DIR
  return ODORI_SOURCE_DIR;
#else
  return ".";
#endif
}

ConfigOverride ParseOverride(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set " + text + ": must be key=value with a dotted key, e.g. fit.limits.velocity.scale=0.8");
  return ConfigOverride{text.substr(0, eq), text.substr(eq + 1)};
}

ExperimentConfig ParseConfig(const std::string& yaml_text, const std::string& origin, const std::string& base_dir,
                             const std::vector<ConfigOverride>& overrides) {
  Context ctx;
  ctx.origin = origin;
  ctx.base_dir = fs::absolute(base_dir).lexically_normal().string();

  if (yaml_text.size() > kMaxConfigBytes)
    throw ConfigError(origin + ": the config is larger than the cap of " + std::to_string(kMaxConfigBytes) +
                      " bytes (1 MiB)");
  // text, not bytes: a non-UTF-8 value would surface only in summary.json
  if (const size_t bad = FirstInvalidUtf8(yaml_text); bad != std::string::npos) {
    const long line = 1 + static_cast<long>(std::count(yaml_text.begin(), yaml_text.begin() + bad, '\n'));
    throw ConfigError(origin + ":" + std::to_string(line) + ": the config is not UTF-8 text (byte " +
                      std::to_string(bad) + " breaks it)");
  }
  // parse the file: syntax errors carry their line
  YAML::Node root = ParseYamlText(yaml_text, origin);
  if (root.IsNull() || !root.IsDefined())
    throw ConfigError(origin + ": the config is empty (it needs at least a key; the demo is `motion: {source: " +
                      kBuiltinDemo + "}`)");
  if (!root.IsMap()) throw ConfigError(origin + ": the config must be a YAML map of keys (name, motion, fit, ...)");

  // apply --set overrides into the tree, in order
  for (const ConfigOverride& o : overrides) {
    const std::string text = "--set " + o.key + "=" + o.value;
    if (!IsValidUtf8(text)) throw ConfigError(origin + ": " + text + ": the value is not UTF-8 text");
    if (!IsKnownKey(o.key)) {
      const size_t dot = o.key.rfind('.');
      const std::string parent = dot == std::string::npos ? "" : o.key.substr(0, dot);
      throw ConfigError(origin + ": " + text + ": unknown key " + o.key + " (known keys" +
                        (MapPaths().count(parent) ? " under " + parent : "") + ": " +
                        ChildKeys(MapPaths().count(parent) ? parent : "") + ")");
    }
    YAML::Node value;
    try {
      value = o.value.empty() ? YAML::Node(YAML::NodeType::Null) : YAML::Load(o.value);
    } catch (const YAML::ParserException& e) {
      throw ConfigError(origin + ": " + text + ": value is not valid YAML: " + e.msg);
    }
    RequireUtf8Scalars(value, origin + ": " + text, false);
    SetAtPath(root, o.key, value);
    ctx.overrides.emplace_back(o.key, text);
  }

  // strict walk over the tree into the defaults
  ExperimentConfig config = DefaultConfig();
  config.origin = origin;
  config.base_dir = ctx.base_dir;
  config.name = fs::path(origin).stem().string();
  Walk(root, "", ctx, config);
  if (!CheckName(config.name).empty())
    throw ConfigError(origin + ": name = " + config.name + " " + CheckName(config.name) +
                      " (the default is the file's stem; set name explicitly)");
  return config;
}

std::string ReadConfigText(const std::string& path, const std::string& what) {
  const std::string why = NotARegularFile(path);
  if (!why.empty()) throw ConfigError(path + ": cannot read the " + what + " (" + why + ")");
  std::error_code ec;
  if (fs::file_size(path, ec) > kMaxConfigBytes)
    throw ConfigError(path + ": the config is larger than the cap of " + std::to_string(kMaxConfigBytes) +
                      " bytes (1 MiB); is it " + (what == "experiment config" ? "a config" : "the " + what) + "?");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot read the " + what + " (" + std::strerror(errno) + ")");
  std::string text(kMaxConfigBytes + 1, '\0');  // bounded: the size may change after the check
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > kMaxConfigBytes)
    throw ConfigError(path + ": the config is larger than the cap of " + std::to_string(kMaxConfigBytes) + " bytes");
  return text;
}

ExperimentConfig LoadConfig(const std::string& path, const std::vector<ConfigOverride>& overrides) {
  const std::string text = ReadConfigText(path, "experiment config");
  const std::string dir = fs::absolute(path).parent_path().string();
  return ParseConfig(text, path, dir, overrides);
}

std::string ResolvedConfigYaml(const ExperimentConfig& config) {
  YAML::Emitter out;
  out.SetNullFormat(YAML::LowerNull);
  out << YAML::Comment("odori config.resolved.yaml: every field, defaults filled in, paths absolute");
  out << YAML::BeginMap;
  // open and close nested maps as consecutive dotted paths share prefixes
  std::vector<std::string> open;
  for (const Field& f : Fields()) {
    std::vector<std::string> parts;
    for (size_t start = 0;;) {
      const size_t dot = f.path.find('.', start);
      parts.push_back(f.path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common]) ++common;
    while (open.size() > common) {
      out << YAML::EndMap;
      open.pop_back();
    }
    for (size_t i = common; i + 1 < parts.size(); ++i) {
      out << YAML::Key << parts[i] << YAML::Value << YAML::BeginMap;
      open.push_back(parts[i]);
    }
    out << YAML::Key << parts.back() << YAML::Value;
    f.write(out, config);
  }
  while (!open.empty()) {
    out << YAML::EndMap;
    open.pop_back();
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::vector<ConfigKeyDoc> ConfigReference() {
  std::vector<ConfigKeyDoc> docs;
  const ExperimentConfig defaults = DefaultConfig();
  for (const Field& f : Fields()) {
    std::string value = f.default_text;
    if (value.empty()) {
      YAML::Emitter out;
      out.SetNullFormat(YAML::LowerNull);
      out << YAML::Flow;
      f.write(out, defaults);
      value = out.c_str();
    }
    docs.push_back(ConfigKeyDoc{f.path, value, f.doc});
  }
  return docs;
}

}  // namespace odori
