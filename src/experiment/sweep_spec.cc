#include "experiment/sweep_spec.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "experiment/yaml_text.h"
#include "motion/text_encoding.h"

namespace odori {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const std::string& origin, const YAML::Node& node, const std::string& message) {
  throw ConfigError(YamlWhere(origin, node) + ": " + message);
}

std::string Scalar(const std::string& origin, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) Fail(origin, node, key + " must be a string");
  return node.Scalar();
}

bool IsNameChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
}

// A value as a directory-name fragment: [A-Za-z0-9_.-], others as '_'.
std::string NameFragment(const std::string& text) {
  std::string out;
  for (char c : text) out += IsNameChar(c) ? c : '_';
  return out;
}

// The last two segments of a dotted key: velocity.scale, torque.scale.
std::string ShortKey(const std::string& key) {
  const size_t last = key.rfind('.');
  if (last == std::string::npos || last == 0) return key;
  const size_t before = key.rfind('.', last - 1);
  return before == std::string::npos ? key : key.substr(before + 1);
}

}  // namespace

SweepSpec ParseSweepSpec(const std::string& yaml_text, const std::string& origin, const std::string& base_dir) {
  if (const size_t bad = FirstInvalidUtf8(yaml_text); bad != std::string::npos)
    throw ConfigError(origin + ": the sweep is not UTF-8 text (byte " + std::to_string(bad) + " breaks it)");
  const YAML::Node root = ParseYamlText(yaml_text, origin);
  if (!root.IsDefined() || root.IsNull()) throw ConfigError(origin + ": the sweep is empty (it needs experiments)");
  if (!root.IsMap()) throw ConfigError(origin + ": the sweep must be a YAML map (name, experiments, grid, set)");

  SweepSpec spec;
  spec.origin = origin;
  spec.name = fs::path(origin).stem().string();
  bool has_experiments = false;
  for (const auto& entry : root) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : YamlFlowText(entry.first);
    const YAML::Node& value = entry.second;
    if (key == "name") {
      spec.name = Scalar(origin, value, "name");
    } else if (key == "description") {
      spec.description = Scalar(origin, value, "description");
    } else if (key == "experiments") {
      if (!value.IsSequence() || value.size() == 0)
        Fail(origin, value, "experiments must be a non-empty list of experiment configs");
      for (const YAML::Node& item : value) {
        const std::string path = Scalar(origin, item, "experiments entry");
        const fs::path resolved = fs::path(path).is_absolute() ? fs::path(path) : fs::path(base_dir) / path;
        if (!fs::is_regular_file(resolved))
          Fail(origin, item, "experiments: " + path + " is not a file (paths resolve against the sweep's folder)");
        spec.experiments.push_back(resolved.lexically_normal().string());
      }
      has_experiments = true;
    } else if (key == "grid") {
      if (!value.IsMap()) Fail(origin, value, "grid must be a map of config key: [values]");
      for (const auto& axis : value) {
        SweepAxis a;
        a.key = Scalar(origin, axis.first, "grid key");
        if (!axis.second.IsSequence() || axis.second.size() == 0)
          Fail(origin, axis.second, "grid." + a.key + " must be a non-empty list of values");
        std::set<std::string> seen;
        for (const YAML::Node& v : axis.second) {
          a.values.push_back(YamlFlowText(v));
          if (!seen.insert(a.values.back()).second)
            Fail(origin, v, "grid." + a.key + ": the value " + a.values.back() + " is listed twice");
        }
        spec.axes.push_back(a);
      }
    } else if (key == "set") {
      if (!value.IsMap()) Fail(origin, value, "set must be a map of config key: value");
      for (const auto& s : value) spec.set.push_back({Scalar(origin, s.first, "set key"), YamlFlowText(s.second)});
    } else {
      Fail(origin, entry.first, "unknown key " + key + " (known keys: name, description, experiments, grid, set)");
    }
  }
  if (!has_experiments) throw ConfigError(origin + ": experiments is missing (a list of experiment configs)");
  if (spec.name.empty() || !std::all_of(spec.name.begin(), spec.name.end(), IsNameChar))
    throw ConfigError(origin + ": name = " + spec.name + " must match [A-Za-z0-9_.-]+");
  for (const ConfigOverride& s : spec.set)
    for (const SweepAxis& a : spec.axes)
      if (s.key == a.key) throw ConfigError(origin + ": set." + s.key + " is also a grid key");
  return spec;
}

SweepSpec LoadSweepSpec(const std::string& path) {
  const std::string text = ReadConfigText(path, "sweep");
  return ParseSweepSpec(text, path, fs::absolute(path).parent_path().string());
}

std::vector<SweepCell> ExpandCells(const SweepSpec& spec, const std::vector<ConfigOverride>& extra) {
  for (const ConfigOverride& o : extra)
    for (const SweepAxis& a : spec.axes)
      if (o.key == a.key)
        throw ConfigError(spec.origin + ": --set " + o.key + "=" + o.value + ": " + o.key +
                          " is a grid key of the sweep; change the grid instead");
  double count = static_cast<double>(spec.experiments.size());
  for (const SweepAxis& a : spec.axes) count *= static_cast<double>(a.values.size());
  if (count > static_cast<double>(kMaxSweepCells))
    throw ConfigError(spec.origin + ": the sweep has " + std::to_string(static_cast<long long>(count)) +
                      " cells, more than the cap of " + std::to_string(kMaxSweepCells));

  std::vector<SweepCell> cells;
  std::set<std::string> names;
  for (const std::string& experiment : spec.experiments) {
    std::vector<size_t> index(spec.axes.size(), 0);
    while (true) {
      SweepCell cell;
      cell.experiment = experiment;
      cell.name = NameFragment(fs::path(experiment).stem().string());
      cell.overrides = spec.set;
      for (size_t a = 0; a < spec.axes.size(); ++a) {
        const std::string& value = spec.axes[a].values[index[a]];
        cell.values.push_back(value);
        cell.overrides.push_back({spec.axes[a].key, value});
        cell.name += "__" + ShortKey(spec.axes[a].key) + "=" + NameFragment(value);
      }
      cell.overrides.insert(cell.overrides.end(), extra.begin(), extra.end());
      if (!names.insert(cell.name).second)
        throw ConfigError(spec.origin + ": two cells would share the results directory " + cell.name +
                          " (two experiments with one file stem, or values that differ only in punctuation)");
      cells.push_back(cell);
      // the next index, the last axis fastest
      size_t a = spec.axes.size();
      while (a > 0 && ++index[a - 1] == spec.axes[a - 1].values.size()) index[--a] = 0;
      if (a == 0) break;
    }
  }
  return cells;
}

}  // namespace odori
