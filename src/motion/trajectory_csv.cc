#include "motion/trajectory_csv.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "motion/motion_error.h"

namespace odori {
namespace {

constexpr double kTimeTolerance = 1e-6;     // [s] uniform-sampling check
constexpr double kRateSnapRelative = 1e-9;  // snap the rate to a whole micro-hertz
constexpr double kRateSnapUnit = 1e-6;      // [Hz]

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  for (char c : line) {
    if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

[[noreturn]] void Fail(const std::string& origin, int line, const std::string& what) {
  throw MotionInputError(origin + ":" + std::to_string(line) + ": " + what);
}

double ParseField(const std::string& field, const std::string& origin, int line, const std::string& column) {
  double value = 0.0;
  const char* first = field.data();
  const char* last = first + field.size();
  auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last || field.empty()) {
    Fail(origin, line, "non-numeric value '" + field + "' in column " + column + " (expected a number)");
  }
  if (!std::isfinite(value))
    Fail(origin, line, "value '" + field + "' in column " + column + " is NaN or infinity");
  return value;
}

}  // namespace

void WriteTrajectoryCsv(const JointTrajectory& trajectory, std::ostream& out) {
  out << "time_s";
  for (const std::string& name : trajectory.joint_names) out << ',' << name;
  out << '\n';
  char buffer[32];
  for (int k = 0; k < trajectory.num_samples(); ++k) {
    std::snprintf(buffer, sizeof(buffer), "%.17g", trajectory.time(k));
    out << buffer;
    for (int j = 0; j < trajectory.num_joints(); ++j) {
      std::snprintf(buffer, sizeof(buffer), "%.17g", trajectory.angles(k, j));
      out << ',' << buffer;
    }
    out << '\n';
  }
}

JointTrajectory ParseTrajectoryCsv(std::istream& in, const std::string& origin) {
  std::string line;
  if (!std::getline(in, line)) Fail(origin, 1, "empty file, expected the header 'time_s,<joint names>'");
  std::vector<std::string> header = SplitCsvLine(line);
  if (header.empty() || header[0] != "time_s") {
    Fail(origin, 1, "the header must start with 'time_s', found '" + header[0] + "'");
  }
  JointTrajectory trajectory;
  trajectory.joint_names.assign(header.begin() + 1, header.end());
  for (size_t j = 0; j < trajectory.joint_names.size(); ++j) {
    if (trajectory.joint_names[j].empty())
      Fail(origin, 1, "empty joint name in header column " + std::to_string(j + 2));
    for (size_t i = 0; i < j; ++i)
      if (trajectory.joint_names[i] == trajectory.joint_names[j])
        Fail(origin, 1, "duplicate joint '" + trajectory.joint_names[j] + "' in the header");
  }
  const size_t columns = header.size();

  // rows: time and angles
  std::vector<double> times;
  std::vector<double> values;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> fields = SplitCsvLine(line);
    if (fields.size() != columns) {
      Fail(origin, line_number,
           "row has " + std::to_string(fields.size()) + " fields, the header has " + std::to_string(columns));
    }
    times.push_back(ParseField(fields[0], origin, line_number, "time_s"));
    for (size_t j = 1; j < columns; ++j)
      values.push_back(ParseField(fields[j], origin, line_number, header[j]));
  }
  if (times.empty()) Fail(origin, line_number, "no rows after the header (expected at least one sample)");

  // uniform sampling: t0 and rate from the times
  const int n = static_cast<int>(times.size());
  trajectory.t0_s = times[0];
  if (n > 1) {
    const double span = times[n - 1] - times[0];
    if (!(span > 0.0))
      Fail(origin, 2,
           "times must increase (first " + std::to_string(times[0]) + " s, last " +
               std::to_string(times[n - 1]) + " s)");
    double rate = (n - 1) / span;
    const double snapped = std::round(rate / kRateSnapUnit) * kRateSnapUnit;
    if (std::abs(rate - snapped) <= kRateSnapRelative * rate) rate = snapped;
    trajectory.rate_hz = rate;
    for (int k = 0; k < n; ++k) {
      if (std::abs(times[k] - trajectory.time(k)) > kTimeTolerance) {
        Fail(origin, k + 2,
             "time " + std::to_string(times[k]) + " s is off the uniform grid t0 + k / " +
                 std::to_string(rate) + " Hz");
      }
    }
  }
  trajectory.angles.resize(n, static_cast<int>(columns - 1));
  for (int k = 0; k < n; ++k)
    for (size_t j = 0; j + 1 < columns; ++j)
      trajectory.angles(k, static_cast<int>(j)) = values[k * (columns - 1) + j];
  return trajectory;
}

JointTrajectory ReadTrajectoryCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw MotionInputError(path + ":0: cannot open the file for reading");
  return ParseTrajectoryCsv(in, path);
}

}  // namespace odori
