#include "experiment/yaml_text.h"

#include "experiment/config.h"

namespace odori {

YAML::Node ParseYamlText(const std::string& text, const std::string& origin) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(origin + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": YAML syntax error: " + e.msg);
  }
}

std::string YamlFlowText(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "null";
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out.SetNullFormat(YAML::LowerNull);
  out << YAML::Flow << node;
  return out.c_str();
}

std::string YamlWhere(const std::string& origin, const YAML::Node& node) {
  if (node.IsDefined() && !node.Mark().is_null()) return origin + ":" + std::to_string(node.Mark().line + 1);
  return origin;
}

}  // namespace odori
