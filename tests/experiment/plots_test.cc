#include "experiment/plots.h"

#include <unistd.h>

#include <filesystem>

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

}  // namespace
}  // namespace odori
