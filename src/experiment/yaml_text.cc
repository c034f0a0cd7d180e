#include "experiment/yaml_text.h"

#include <vector>

#include "experiment/config.h"
#include "motion/text_encoding.h"

namespace odori {

YAML::Node ParseYamlText(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(origin + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": YAML syntax error: " + e.msg);
  }
  RequireUtf8Scalars(root, origin);
  return root;
}

void RequireUtf8Scalars(const YAML::Node& node, const std::string& origin, bool with_line) {
  // iterative: a deeply nested document must not exhaust the stack here
  std::vector<YAML::Node> pending{node};
  while (!pending.empty()) {
    const YAML::Node n = pending.back();
    pending.pop_back();
    if (n.IsScalar()) {
      if (!IsValidUtf8(n.Scalar()))
        throw ConfigError((with_line ? YamlWhere(origin, n) : origin) + ": a string decodes to bytes that are not UTF-8 text (yaml-cpp "
                          "decodes the escapes \\N and \\_ to single bytes; write the character itself)");
    } else if (n.IsSequence()) {
      for (const YAML::Node& item : n) pending.push_back(item);
    } else if (n.IsMap()) {
      for (const auto& item : n) {
        pending.push_back(item.first);
        pending.push_back(item.second);
      }
    }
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
