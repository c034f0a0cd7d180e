#include "experiment/plots.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace odori {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::AllOf;
using ::testing::ThrowsMessage;

// The real plots.py on a directory without inputs: an internal error that
// carries python's own message (the pipeline test covers the success path).
TEST(PlotsTest, FailureCarriesPythonStderr) {
  const fs::path dir = fs::temp_directory_path() / ("odori_plots_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_THAT([&] { RunPlots(dir.string()); },
              ThrowsMessage<PlotError>(AllOf(HasSubstr("plots.py failed (exit status 1)"), HasSubstr("summary.json"))));
  EXPECT_FALSE(fs::exists(dir / ".plots.log"));
  fs::remove_all(dir);
}

TEST(PlotsTest, MissingScriptIsAnError) {
  EXPECT_THAT([] { RunPlots(fs::temp_directory_path().string(), "/nonexistent/plots.py"); },
              ThrowsMessage<PlotError>(HasSubstr("/nonexistent/plots.py")));
}

// The pipeline draws the plots while it renders: a script it never waits for
// (the render threw) is stopped and reaped at once, its log removed.
TEST(PlotsTest, AScriptLeftRunningIsStoppedWithItsOwner) {
  const fs::path dir = fs::temp_directory_path() / ("odori_plots_bg_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path script = dir / "slow.py";
  std::ofstream(script) << "import time\ntime.sleep(60)\n";
  const fs::path log = dir / ".slow.log";
  const auto start = std::chrono::steady_clock::now();
  {
    PythonScript slow({script.string()}, log.string(), "slow");
    EXPECT_TRUE(fs::exists(log));
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  EXPECT_FALSE(fs::exists(log));
  // and one that is waited for reports its failure after the fact
  std::ofstream(dir / "fails.py") << "import sys\nsys.stderr.write('no plot today')\nsys.exit(4)\n";
  PythonScript fails({(dir / "fails.py").string()}, (dir / ".fails.log").string(), "fails");
  EXPECT_THAT([&] { fails.Finish(); },
              ThrowsMessage<PlotError>(AllOf(HasSubstr("fails: "), HasSubstr("exit status 4"), HasSubstr("no plot today"))));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace odori
