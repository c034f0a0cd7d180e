// SweepSpec: one SWEEP.yaml read strictly (the rules of the run configs:
// unknown keys, wrong types and empty lists are errors naming the file, line
// and key), and its cells: every experiment config x the cartesian product
// of the grid's values, each cell one `odori run` with `--set key=value`.
//
//   name: thesis_grid                 # default: the file's stem
//   description: ...
//   experiments: [../salsa/defaults_lead.yaml, ../salsa/defaults_follow.yaml]
//   grid:                             # dotted config key: values (YAML)
//     fit.limits.velocity.scale: [0.7, 0.8, 0.9]
//     fit.limits.torque.scale: [null, 1.0, 1.5]
//   set: {refine.levels: 0}           # applied to every cell
//
// Experiment paths resolve against the sweep file's directory; grid and set
// values are `--set` values of each experiment, so a relative path in them
// resolves against that experiment's directory (config.h).
#pragma once

#include <string>
#include <vector>

#include "experiment/config.h"

namespace odori {

struct SweepAxis {
  std::string key;                  // dotted config key
  std::vector<std::string> values;  // YAML text of each value, in file order
};

struct SweepSpec {
  std::string origin;                    // the sweep file as named
  std::string name;                      // [A-Za-z0-9_.-]+
  std::string description;
  std::vector<std::string> experiments;  // absolute paths, in file order
  std::vector<SweepAxis> axes;           // grid, in file order
  std::vector<ConfigOverride> set;       // set, in file order
};

struct SweepCell {
  std::string name;                     // its results directory's name, unique in the sweep
  std::string experiment;               // absolute path of the run config
  std::vector<std::string> values;      // one per axis (YAML text)
  std::vector<ConfigOverride> overrides;  // spec.set, then the axis values, then the command line's --set
};

// At most this many cells: a sweep is a study, not a search.
inline constexpr size_t kMaxSweepCells = 10000;

// @throws ConfigError naming the file (and line) and the rule.
SweepSpec LoadSweepSpec(const std::string& path);
SweepSpec ParseSweepSpec(const std::string& yaml_text, const std::string& origin, const std::string& base_dir);

// The cells in order: experiments outermost, then the axes as written (the
// last axis varies fastest). `extra` (the command line's --set) comes last
// in every cell; a key of the grid may not be set there.
// @throws ConfigError for a --set on a grid key, too many cells, or two
// cells with one name.
std::vector<SweepCell> ExpandCells(const SweepSpec& spec, const std::vector<ConfigOverride>& extra = {});

}  // namespace odori
