// YAML as odori's strict readers (configs, sweeps, the joint order) take it:
// parsed with syntax errors at their line and column, values quoted back in
// messages as written.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace odori {

// The document in `text`. @throws ConfigError "<origin>:<line>:<col>: YAML
// syntax error: ..." (ConfigError is declared in experiment/config.h).
YAML::Node ParseYamlText(const std::string& text, const std::string& origin);

// `node` as one line of YAML ("null" for a missing or null node), for messages.
std::string YamlFlowText(const YAML::Node& node);

// "<origin>:<line>" of `node`, or `origin` when the node has no position.
std::string YamlWhere(const std::string& origin, const YAML::Node& node);

}  // namespace odori
