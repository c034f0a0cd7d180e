// FormatNumber: the shortest decimal text that reads back as the same double
// (std::to_chars), so CSV, JSON and YAML outputs are deterministic and exact.
#pragma once

#include <string>

namespace odori {

// Shortest round-trip text of `value`; "nan", "inf", "-inf" when not finite.
std::string FormatNumber(double value);

// `value` with `digits` decimals (printf %.*f), for tables read by people.
std::string FormatFixed(double value, int digits);

}  // namespace odori
