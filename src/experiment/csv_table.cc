#include "experiment/csv_table.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "experiment/number_format.h"

namespace odori {

int CsvTable::Column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

void WriteCsv(const CsvTable& table, const std::string& path) {
  if (table.values.cols() != static_cast<Eigen::Index>(table.columns.size()))
    throw std::invalid_argument("WriteCsv " + path + ": " + std::to_string(table.columns.size()) + " names for " +
                                std::to_string(table.values.cols()) + " columns");
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  // header, then one row per sample
  for (size_t c = 0; c < table.columns.size(); ++c) out << (c ? "," : "") << table.columns[c];
  out << '\n';
  for (Eigen::Index r = 0; r < table.values.rows(); ++r) {
    for (Eigen::Index c = 0; c < table.values.cols(); ++c) out << (c ? "," : "") << FormatNumber(table.values(r, c));
    out << '\n';
  }
  if (!out) throw std::runtime_error(path + ": write failed");
}

CsvTable ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CsvError(path + ": cannot read (no such file)");
  CsvTable table;
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw CsvError(path + ":1: missing header row");
  {
    std::stringstream header(line);
    std::string name;
    while (std::getline(header, name, ',')) table.columns.push_back(name);
  }
  // rows: every field a number, every row as wide as the header
  std::vector<std::vector<double>> rows;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) {
      char* end = nullptr;
      const double v = std::strtod(field.c_str(), &end);
      if (field.empty() || end != field.c_str() + field.size())
        throw CsvError(path + ":" + std::to_string(line_number) + ": field '" + field + "' is not a number");
      row.push_back(v);
    }
    if (row.size() != table.columns.size())
      throw CsvError(path + ":" + std::to_string(line_number) + ": " + std::to_string(row.size()) + " fields, header has " +
                     std::to_string(table.columns.size()));
    rows.push_back(std::move(row));
  }
  table.values.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(table.columns.size()));
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t c = 0; c < rows[r].size(); ++c) table.values(r, c) = rows[r][c];
  return table;
}

}  // namespace odori
