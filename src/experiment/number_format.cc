#include "experiment/number_format.h"

#include "fit/value_rule.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace odori {

std::string FormatNumber(double value) { return ShortestText(value); }

std::string FormatFixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

}  // namespace odori
