// ValueRule: the interval a numeric option must lie in, printed as its rule
// ("must be in (0, 2]", "must be >= 0"). Shared by the config reader and
// FitOptions::Validate, so each option has one rule. Header-only: the config
// library uses it without linking the fit.
#pragma once

#include <charconv>
#include <cmath>
#include <limits>
#include <string>

namespace odori {

// The shortest decimal text that reads back as `v` ("0.03", "1e-06");
// "nan", "inf", "-inf" for the non-finite (they have no JSON/YAML number).
inline std::string ShortestText(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, result.ptr);
}

struct ValueRule {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  bool integer = false;  // a count: closed, finite bounds

  // NaN is never inside; infinities only where the interval reaches them.
  bool Contains(double v) const {
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    if (hi_open ? !(v < hi) : !(v <= hi)) return false;
    return true;
  }
  // "must be in (0, 2]", "must be > 0", "must be finite",
  // "must be an integer in [1, 100000]"
  std::string Text() const {
    if (integer)
      return "must be an integer in [" + std::to_string(static_cast<long long>(lo)) + ", " +
             std::to_string(static_cast<long long>(hi)) + "]";
    if (hi == kInf && lo == -kInf) return "must be finite";
    if (hi == kInf) return std::string("must be ") + (lo_open ? "> " : ">= ") + ShortestText(lo);
    if (lo == -kInf) return std::string("must be ") + (hi_open ? "< " : "<= ") + ShortestText(hi);
    return std::string("must be in ") + (lo_open ? "(" : "[") + ShortestText(lo) + ", " + ShortestText(hi) +
           (hi_open ? ")" : "]");
  }
};

inline ValueRule Positive(double hi = ValueRule::kInf) { return ValueRule{0.0, hi, true, false}; }
inline ValueRule NonNegative(double hi = ValueRule::kInf) { return ValueRule{0.0, hi, false, false}; }
inline ValueRule IntegerIn(long long lo, long long hi) {
  return ValueRule{static_cast<double>(lo), static_cast<double>(hi), false, false, true};
}

}  // namespace odori
