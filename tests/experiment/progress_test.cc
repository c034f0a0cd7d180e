#include "experiment/progress.h"

#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace odori {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

TEST(ProgressTest, PlainLinesPerStageWithWeightedPercent) {
  std::ostringstream out;
  {
    Progress progress(out, false, {{"fit", 3}, {"replay", 1}});
    progress.Begin("fit");
    progress.Begin("replay");
    progress.Finish("verdict pass");
  }
  const std::string text = out.str();
  EXPECT_THAT(text, HasSubstr("odori: fit        0%"));
  EXPECT_THAT(text, HasSubstr("odori: replay    75%"));
  EXPECT_THAT(text, HasSubstr("odori: verdict pass in "));
  EXPECT_EQ(text.find('\r'), std::string::npos);  // no redraws in a log
}

TEST(ProgressTest, TerminalRedrawsOneLine) {
  std::ostringstream out;
  {
    Progress progress(out, true, {{"fit", 1}});
    progress.Begin("fit");
    EXPECT_THAT(progress.Line(), MatchesRegex("fit +0%  +[0-9.]+ s"));
    progress.Finish("done");
  }
  EXPECT_THAT(out.str(), HasSubstr("\rfit"));
  EXPECT_THAT(out.str(), HasSubstr("odori: done in "));
}

}  // namespace
}  // namespace odori
