#include "motion/trajectory_csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "motion/retarget.h"

namespace odori {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string ErrorOf(const std::string& text) {
  std::istringstream in(text);
  try {
    ParseTrajectoryCsv(in, "ref.csv");
  } catch (const MotionInputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrajectoryCsvTest, RoundTripsExactly) {
  std::mt19937 rng(3);
  std::normal_distribution<double> angle(0.0, 1.0);
  JointTrajectory t;
  t.joint_names = {"RARM_JOINT0", "RARM_JOINT1", "HEAD_JOINT0"};
  t.angles.resize(1001, 3);
  for (int k = 0; k < 1001; ++k)
    for (int j = 0; j < 3; ++j) t.angles(k, j) = angle(rng) / 3.0 + (j == 2 ? 1e-300 : 0.0);
  t.angles(5, 1) = -0.0;
  t.angles(6, 1) = 1e-310;  // subnormal
  std::stringstream buffer;
  WriteTrajectoryCsv(t, buffer);
  EXPECT_EQ(buffer.str().substr(0, 42), "time_s,RARM_JOINT0,RARM_JOINT1,HEAD_JOINT0");
  const JointTrajectory back = ParseTrajectoryCsv(buffer, "mem.csv");
  EXPECT_EQ(back.joint_names, t.joint_names);
  EXPECT_EQ(back.t0_s, t.t0_s);
  EXPECT_EQ(back.rate_hz, t.rate_hz);
  ASSERT_EQ(back.angles.rows(), t.angles.rows());
  for (int k = 0; k < 1001; ++k)
    for (int j = 0; j < 3; ++j) ASSERT_EQ(back.angles(k, j), t.angles(k, j)) << k << " " << j;
}

TEST(TrajectoryCsvTest, BadInput) {
  EXPECT_THAT(ErrorOf(""), AllOf(HasSubstr("ref.csv:1:"), HasSubstr("empty file")));
  EXPECT_THAT(ErrorOf("t,A\n0,1\n"), AllOf(HasSubstr("ref.csv:1:"), HasSubstr("must start with 'time_s'")));
  EXPECT_THAT(ErrorOf("time_s,A,A\n"), AllOf(HasSubstr("ref.csv:1:"), HasSubstr("duplicate joint 'A'")));
  EXPECT_THAT(ErrorOf("time_s,A\n"), AllOf(HasSubstr("no rows")));
  EXPECT_THAT(ErrorOf("time_s,A\n0,1\n0.005,1,2\n"),
              AllOf(HasSubstr("ref.csv:3:"), HasSubstr("3 fields, the header has 2")));
  EXPECT_THAT(ErrorOf("time_s,A\n0,abc\n"),
              AllOf(HasSubstr("ref.csv:2:"), HasSubstr("non-numeric value 'abc' in column A")));
  EXPECT_THAT(ErrorOf("time_s,A\n0,nan\n"), AllOf(HasSubstr("ref.csv:2:"), HasSubstr("NaN or infinity")));
  EXPECT_THAT(ErrorOf("time_s,A\n0,1\n0.005,1\n0.02,1\n"),
              AllOf(HasSubstr("ref.csv:3:"), HasSubstr("off the uniform grid")));
  EXPECT_THAT(ErrorOf("time_s,A\n0,1\n0,1\n"), AllOf(HasSubstr("times must increase")));
}

TEST(TrajectoryCsvTest, ReadsFromFileAndReportsMissingFile) {
  EXPECT_THAT(
      [] {
        try {
          ReadTrajectoryCsv("no/such.csv");
        } catch (const MotionInputError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      AllOf(HasSubstr("no/such.csv"), HasSubstr("cannot open")));
}

}  // namespace
}  // namespace odori
