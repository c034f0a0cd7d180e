#include "experiment/csv_table.h"

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "experiment/number_format.h"

namespace odori {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path ScratchFile(const std::string& name) {
  return fs::temp_directory_path() / ("odori_csv_test_" + std::to_string(::getpid()) + "_" + name);
}

TEST(NumberFormatTest, ShortestRoundTrip) {
  EXPECT_EQ(FormatNumber(0.2), "0.2");
  EXPECT_EQ(FormatNumber(1e-9), "1e-09");
  EXPECT_EQ(FormatNumber(-3.0), "-3");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::stod(FormatNumber(third)), third);
  EXPECT_EQ(FormatNumber(std::nan("")), "nan");
}

TEST(CsvTableTest, RoundTripIsBitExact) {
  CsvTable table;
  table.columns = {"time_s", "RARM_JOINT0_cmd", "RARM_JOINT0_act"};
  table.values.resize(3, 3);
  table.values << 0.0, 1.0 / 3.0, -2.5e-7, 0.005, 0.1 + 0.2, 3.141592653589793, 0.01, -0.0, 1e300;
  const fs::path path = ScratchFile("rt.csv");
  WriteCsv(table, path.string());
  const CsvTable back = ReadCsv(path.string());
  fs::remove(path);
  EXPECT_EQ(back.columns, table.columns);
  ASSERT_EQ(back.values.rows(), 3);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(back.values(r, c), table.values(r, c)) << r << "," << c;
  EXPECT_EQ(back.Column("RARM_JOINT0_act"), 2);
  EXPECT_EQ(back.Column("absent"), -1);
}

TEST(CsvTableTest, BadFilesNameFileAndLine) {
  const fs::path path = ScratchFile("bad.csv");
  std::ofstream(path) << "time_s,a\n0,1\n0.005,x\n";
  EXPECT_THAT([&] { ReadCsv(path.string()); },
              ::testing::ThrowsMessage<CsvError>(HasSubstr(path.string() + ":3: field 'x' is not a number")));
  std::ofstream(path) << "time_s,a\n0,1,2\n";
  EXPECT_THAT([&] { ReadCsv(path.string()); }, ::testing::ThrowsMessage<CsvError>(HasSubstr(":2: 3 fields, header has 2")));
  fs::remove(path);
  EXPECT_THAT([&] { ReadCsv(path.string()); }, ::testing::ThrowsMessage<CsvError>(HasSubstr("cannot read")));
}

TEST(CsvTableTest, WriteRejectsMismatchedHeader) {
  CsvTable table;
  table.columns = {"a"};
  table.values = Eigen::MatrixXd::Zero(1, 2);
  EXPECT_THROW(WriteCsv(table, ScratchFile("x.csv").string()), std::invalid_argument);
}

}  // namespace
}  // namespace odori
