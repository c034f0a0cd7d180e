#include "experiment/results_index.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace odori {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(ResultsIndexTest, OneRowPerFinishedRunWithPeakRatios) {
  const fs::path root = fs::temp_directory_path() / ("odori_index_test_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "b_run" / "plots");
  fs::create_directories(root / "a_run");
  fs::create_directories(root / "c_run.tmp-123");  // unfinished: no summary
  std::ofstream(root / "a_run" / "summary.json") << R"({"verdict": "pass", "expect": "pass",
    "fit": {"rms_error_rad": 0.01234},
    "limits": {"J0": {"angle": 0.5, "velocity": 0.99, "acceleration": null, "torque": 0.2},
               "J1": {"angle": 0.7, "velocity": 0.25, "acceleration": null, "torque": 0.9},
               "collision": {"min_distance_m": 0.01234, "margin_m": 0.01, "met": true}},
    "replay": {"completed": true, "stop": null, "error_ratio": {"J0": 0.1, "J1": 0.3}}})";
  std::ofstream(root / "a_run" / "contact_sheet.png") << "png";
  std::ofstream(root / "b_run" / "summary.json") << R"({"verdict": "fail", "expect": "fail",
    "fit": {"rms_error_rad": 0.1}, "limits": {"J0": {"angle": 1.2, "velocity": 1.5, "acceleration": null, "torque": null},
               "collision": {"min_distance_m": -0.004, "margin_m": null, "met": true}},
    "replay": {"completed": false, "stop": {"time_s": 1.235, "joint": "J0"}, "error_ratio": {"J0": 1.01}}})";
  std::ofstream(root / "b_run" / "plots" / "RARM_JOINT0.png") << "png";

  const std::string md = ResultsIndexMarkdown(root.string());
  EXPECT_THAT(md, HasSubstr("| [a_run](a_run/) | pass | **pass** | 0.0123 | 0.700 | 0.990 | — | 0.900 | 12.3 (≥ 10.0) | 0.300 | none | "
                            "[![a_run](a_run/contact_sheet.png)](a_run/) |"));
  EXPECT_THAT(md, HasSubstr("| [b_run](b_run/) | fail | **fail** | 0.1000 | 1.200 | 1.500 | — | — | -4.0 | 1.010 | J0 at 1.235 s | "
                            "[![b_run](b_run/plots/RARM_JOINT0.png)](b_run/) |"));
  EXPECT_THAT(md, Not(HasSubstr("c_run")));
  EXPECT_LT(md.find("a_run"), md.find("b_run"));

  const std::string written = WriteResultsIndex(root.string());
  std::ifstream in(written);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, md);
  // a self-contact stop names both links
  fs::create_directories(root / "d_run");
  std::ofstream(root / "d_run" / "summary.json") << R"({"verdict": "fail", "expect": "fail",
    "replay": {"completed": false, "stop": {"time_s": 6.412, "joint": "", "reason": "self-contact",
               "body1": "RARM_LINK5", "body2": "LARM_LINK5"}, "error_ratio": {}}})";
  EXPECT_THAT(ResultsIndexMarkdown(root.string()), HasSubstr("| self-contact RARM_LINK5–LARM_LINK5 at 6.412 s |"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace odori
