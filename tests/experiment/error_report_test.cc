// ReportError: one line per failure, and the exit status of DESIGN.md §3
// decided by the error's type alone (no message is inspected).
#include "experiment/error_report.h"

#include <new>
#include <sstream>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "experiment/config.h"
#include "experiment/csv_table.h"
#include "experiment/plots.h"
#include "experiment/results_dir.h"
#include "experiment/spline_json.h"
#include "experiment/sweep_slurm.h"
#include "motion/motion_error.h"
#include "render/render_error.h"
#include "robot/robot_model.h"

namespace odori {
namespace {

struct Reported {
  int status;
  std::string line;
};

template <typename E>
Reported Report(const E& error) {
  std::ostringstream out;
  const int status = ReportError(std::make_exception_ptr(error), out);
  return {status, out.str()};
}

TEST(ReportErrorTest, EveryInputErrorIsExitTwoWithItsLabel) {
  EXPECT_EQ(Report(ConfigError("a.yaml:3: fit.knot_period_s = 0 must be in (0, 5]")).line,
            "odori: config error: a.yaml:3: fit.knot_period_s = 0 must be in (0, 5]\n");
  EXPECT_EQ(Report(ConfigError("x")).status, 2);
  EXPECT_EQ(Report(ModelError("m.xml: no such file")).line, "odori: model error: m.xml: no such file\n");
  EXPECT_EQ(Report(ModelError("x")).status, 2);
  EXPECT_EQ(Report(MotionInputError("clip.bvh:4: bad")).line, "odori: motion input error: clip.bvh:4: bad\n");
  EXPECT_EQ(Report(MotionInputError("x")).status, 2);
  EXPECT_EQ(Report(OutputDirError("x")).status, 2);
  EXPECT_EQ(Report(CsvError("r.csv:2: bad")).line, "odori: input error: r.csv:2: bad\n");
  EXPECT_EQ(Report(CsvError("x")).status, 2);
  EXPECT_EQ(Report(SplineFormatError("x")).status, 2);
  // they all share the base, so the CLI catches one type
  const InputError& base = ConfigError("x");
  EXPECT_EQ(base.exit_status(), kExitBadInput);
}

TEST(ReportErrorTest, ToolFailuresAreExitThree) {
  EXPECT_EQ(Report(PlotError("x")).status, 3);
  EXPECT_THAT(Report(PlotError("x")).line, ::testing::StartsWith("odori: internal error (plots:"));
  EXPECT_EQ(Report(SlurmError("x")).status, 3);
  EXPECT_THAT(Report(SlurmError("x")).line, ::testing::StartsWith("odori: internal error (slurm:"));
}

TEST(ReportErrorTest, RenderErrorsSayWhetherTheInputOrTheMachineFailed) {
  EXPECT_EQ(Report(RenderError(RenderErrorKind::kBadInput, "render.camera = 'x'")).status, 2);
  EXPECT_EQ(Report(RenderError(RenderErrorKind::kBadInput, "c")).line, "odori: render config error: c\n");
  EXPECT_EQ(Report(RenderError("ffmpeg exited 1")).status, 3);
  EXPECT_THAT(Report(RenderError("ffmpeg exited 1")).line, ::testing::StartsWith("odori: internal error (render:"));
}

TEST(ReportErrorTest, AnythingElseIsABugOfOdori) {
  const Reported logic = Report(std::logic_error("index 7 out of range"));
  EXPECT_EQ(logic.status, 3);
  EXPECT_THAT(logic.line, ::testing::HasSubstr("internal error (a bug in odori"));
  EXPECT_THAT(logic.line, ::testing::HasSubstr("index 7 out of range"));
  EXPECT_EQ(Report(std::bad_alloc()).status, 3);
  EXPECT_THAT(Report(std::bad_alloc()).line, ::testing::HasSubstr("out of memory"));
  std::ostringstream out;
  EXPECT_EQ(ReportError(std::make_exception_ptr(42), out), 3);
  EXPECT_THAT(out.str(), ::testing::HasSubstr("unknown exception"));
}

TEST(ReportErrorTest, InputBytesDoNotReachTheTerminalRaw) {
  const Reported r = Report(ConfigError("name = \x1b[31mred"));
  EXPECT_EQ(r.line.find('\x1b'), std::string::npos);
  EXPECT_EQ(r.status, 2);
}

}  // namespace
}  // namespace odori
