// YAML as odori's strict readers (configs, sweeps, the joint order) take it:
// parsed with syntax errors at their line and column, values quoted back in
// messages as written.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace odori {

// The document in `text`. @throws ConfigError "<origin>:<line>:<col>: YAML
// syntax error: ..." (ConfigError is declared in experiment/config.h), and
// the ConfigError of RequireUtf8Scalars.
YAML::Node ParseYamlText(const std::string& text, const std::string& origin);

// Every key and value of `node` must be UTF-8 text once its escapes are
// decoded: a UTF-8 file can still spell the escapes "\N" (U+0085) and "\_"
// (U+00A0), which yaml-cpp 0.7 decodes to the single bytes 0x85 and 0xa0,
// not to UTF-8. @throws ConfigError "<origin>:<line>: ..." (without the
// line when `with_line` is false: a --set value is one line of its own).
void RequireUtf8Scalars(const YAML::Node& node, const std::string& origin, bool with_line = true);

// `node` as one line of YAML ("null" for a missing or null node), for messages.
std::string YamlFlowText(const YAML::Node& node);

// "<origin>:<line>" of `node`, or `origin` when the node has no position.
std::string YamlWhere(const std::string& origin, const YAML::Node& node);

}  // namespace odori
