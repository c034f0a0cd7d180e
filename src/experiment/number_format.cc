#include "experiment/number_format.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace odori {

std::string FormatNumber(double value) {
  // non-finite values have no JSON/YAML number form; spell them out
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string FormatFixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

}  // namespace odori
