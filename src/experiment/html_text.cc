#include "experiment/html_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "experiment/number_format.h"

namespace odori {
namespace html {

std::string Escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string UrlPath(std::string_view path) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const char c : path) {
    const unsigned char u = static_cast<unsigned char>(c);
    const bool keep = (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || (u >= '0' && u <= '9') ||
                      u == '-' || u == '.' || u == '_' || u == '~' || u == '/';
    if (keep) {
      out += c;
    } else {
      out += '%';
      out += kHex[u >> 4];
      out += kHex[u & 15];
    }
  }
  return out;
}

std::string SortKey(double value) {
  if (std::isinf(value)) return value > 0 ? "Infinity" : "-Infinity";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

std::string RatioCell(double ratio, bool met, std::string_view title) {
  const std::string level = !met ? "over" : ratio >= 0.9 ? "near" : "ok";
  const double width = std::isnan(ratio) ? 0.0 : 100.0 * std::clamp(ratio, 0.0, 1.0);
  const std::string text = std::isinf(ratio) ? "∞" : FormatFixed(ratio, 3);
  std::string cell = "<td class=\"n " + level + "\" data-v=\"" + SortKey(ratio) + "\"";
  if (!title.empty()) cell += " title=\"" + Escape(title) + "\"";
  return cell + "><span class=\"bar\"><span style=\"width:" + FormatFixed(width, 1) + "%\"></span></span>" + text +
         "</td>";
}

std::string OffCell(std::string_view text) {
  return "<td class=\"n off\" data-v=\"\">" + std::string(text) + "</td>";
}

}  // namespace html
}  // namespace odori
