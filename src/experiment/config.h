// ExperimentConfig: one experiment YAML file read strictly into documented
// structs with defaults (STYLE.md §9). Unknown keys, wrong types, NaN and
// out-of-range values are errors naming the file (and line), the key path,
// the value and the rule, e.g.
//   experiments/salsa.yaml:7: fit.limits.velocity.scale = -0.8 must be in (0, 2]
//
// Path rule: a relative path written in a config (model, scene,
// motion.source, motion.dialect_file) resolves against the directory of the
// config file; a `--set` value resolves the same way; the defaults (model,
// scene) resolve against the odori source root (ODORI_SOURCE_DIR).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "base/error.h"
#include "fit/fit_options.h"
#include "fit/refine.h"
#include "render/render_replay.h"
#include "sim/replay.h"

namespace odori {

// Bad config (file, key, value, rule). Callers map it to exit status 2.
class ConfigError : public InputError {
 public:
  explicit ConfigError(const std::string& message) : InputError("config error", message) {}
};

inline constexpr char kBuiltinDemo[] = "builtin:demo";

struct MotionConfig {
  std::string source = kBuiltinDemo;  // motion.source as written
  std::string source_path;            // resolved absolute path; empty for builtin:demo
  double trim_start_s = 0.0;          // motion.trim_start_s [s], >= 0
  std::optional<double> duration_s;   // motion.duration_s [s]; nullopt = whole clip
  std::string dialect_file;           // motion.dialect_file, resolved; empty = detect
  double hand_opening_rad = 0.0;      // motion.hand_opening_rad [rad]
};

struct RenderConfig {
  bool enabled = true;    // render.enabled
  RenderOptions options;  // width, height, fps, camera, skeleton (draw_skeleton)
};

// What --quick does: the first duration_s of the clip, rendered small.
struct QuickConfig {
  double duration_s = 4.0;  // quick.duration_s [s]
  int width = 320;          // quick.width [px]
  int height = 240;         // quick.height [px]
};

struct ReportConfig {
  // report.plot_joints: joints plotted in plots/ (thesis figs 6.2-6.7)
  std::vector<std::string> plot_joints = {"RARM_JOINT0", "RARM_JOINT1", "RARM_JOINT2", "RARM_JOINT3"};
};

struct ExperimentConfig {
  std::string origin;        // the config file as named on the command line
  std::string base_dir;      // absolute directory relative paths resolve against
  std::string name;          // name; default: the file's stem. [A-Za-z0-9_.-]+
  std::string description;   // description
  bool expect_pass = true;   // expect: pass | fail
  std::string model;         // model, resolved absolute path
  std::string scene;         // scene, resolved absolute path
  MotionConfig motion;
  FitOptions fit;            // fit.*
  RefineOptions refine;      // refine.*
  ReplayOptions replay;      // replay.*
  RenderConfig render;       // render.*
  QuickConfig quick;         // quick.*
  ReportConfig report;       // report.*
};

// One `--set key=value` (value parsed as YAML; relative paths resolve
// against the config file's directory, like values written in it).
struct ConfigOverride {
  std::string key;    // dotted path, e.g. "fit.limits.velocity.scale"
  std::string value;  // YAML text, e.g. "0.8", "null", "[RARM_JOINT0]"
};

// Parses "key=value". @throws ConfigError when there is no '=' or no key.
ConfigOverride ParseOverride(const std::string& text);

// Reads `path`, applies `overrides` in order, validates everything.
// @throws ConfigError (missing file, bad YAML with its line, unknown key,
// wrong type, NaN/inf, out of range, an unknown --set key).
ExperimentConfig LoadConfig(const std::string& path, const std::vector<ConfigOverride>& overrides = {});

// The text of a config-like file (a regular file of at most 1 MiB), read
// bounded; `what` names it in messages. @throws ConfigError naming `path`.
std::string ReadConfigText(const std::string& path, const std::string& what);

// The same from YAML text; `origin` names it in messages and `base_dir`
// is where its relative paths resolve.
ExperimentConfig ParseConfig(const std::string& yaml_text, const std::string& origin, const std::string& base_dir,
                             const std::vector<ConfigOverride>& overrides = {});

// Every field, defaults filled in, paths absolute (config.resolved.yaml).
// ParseConfig of this text gives back an equal config.
std::string ResolvedConfigYaml(const ExperimentConfig& config);

// Every dotted key the config accepts, in file order, with its default and
// unit (the README's config reference is checked against this list).
struct ConfigKeyDoc {
  std::string key;
  std::string default_value;  // as YAML text
  std::string doc;            // meaning, unit and rule
};
std::vector<ConfigKeyDoc> ConfigReference();

// odori's source root (ODORI_SOURCE_DIR), where default model/scene live.
std::string SourceRoot();

}  // namespace odori
