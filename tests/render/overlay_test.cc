#include "render/overlay.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace odori {
namespace {

using ::testing::HasSubstr;

TEST(OverlayTest, ShowsTimeClipAndVerdict) {
  const OverlayText text = MakeOverlayText(1.234, "salsa_lead", "pass", std::nullopt, "");
  EXPECT_EQ(text.labels, "time\nclip\nverdict");
  EXPECT_EQ(text.values, "1.23 s\nsalsa_lead\npass");
  EXPECT_TRUE(text.stop_banner.empty());
}

TEST(OverlayTest, NamesTheStoppedJointFromTheStopOn) {
  const OverlayText before = MakeOverlayText(1.9, "salsa", "fail", 2.0, "RARM_JOINT3");
  EXPECT_TRUE(before.stop_banner.empty());
  const OverlayText at = MakeOverlayText(2.0, "salsa", "fail", 2.0, "RARM_JOINT3");
  EXPECT_THAT(at.stop_banner, HasSubstr("RARM_JOINT3"));
  EXPECT_THAT(at.stop_banner, HasSubstr("2.000 s"));
  const OverlayText simulator = MakeOverlayText(2.5, "salsa", "fail", 2.0, "");
  EXPECT_THAT(simulator.stop_banner, HasSubstr("simulator failure"));
}

}  // namespace
}  // namespace odori
