// CsvTable: a numeric table with a header row (time_s + named columns), the
// format of reference_raw.csv, reference.csv, dynamics.csv and replay.csv.
// Numbers use the shortest round-trip text, so files are deterministic.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "base/error.h"

namespace odori {

// A CSV file that cannot be read (names the file, the line and the rule).
class CsvError : public InputError {
 public:
  explicit CsvError(const std::string& message) : InputError("input error", message) {}
};

struct CsvTable {
  std::vector<std::string> columns;  // header names, e.g. "time_s", "RARM_JOINT0_cmd"
  Eigen::MatrixXd values;            // rows x columns.size()

  // Index of the column `name`, or -1.
  int Column(const std::string& name) const;
};

// Writes `table` to `path`. @throws std::runtime_error when it cannot write.
void WriteCsv(const CsvTable& table, const std::string& path);

// Reads a file written by WriteCsv. @throws CsvError (file, line, rule) on a
// missing file, a ragged row or a non-number.
CsvTable ReadCsv(const std::string& path);

}  // namespace odori
