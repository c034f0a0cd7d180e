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

TEST(OverlayTest, NamesBothLinksOfASelfContactFromTheStopOn) {
  const OverlayText before = MakeOverlayText(6.4, "demo", "fail", 6.41, "", "RARM_LINK5", "LARM_LINK5");
  EXPECT_TRUE(before.stop_banner.empty());
  const OverlayText at = MakeOverlayText(6.41, "demo", "fail", 6.41, "", "RARM_LINK5", "LARM_LINK5");
  EXPECT_EQ(at.stop_banner, "SELF-CONTACT at 6.410 s\nRARM_LINK5-LARM_LINK5");
  const OverlayText after = MakeOverlayText(7.0, "demo", "fail", 6.41, "", "RARM_LINK5", "LARM_LINK5");
  EXPECT_EQ(after.stop_banner, at.stop_banner);
  // without bodies a stop without joint is still a simulator failure
  EXPECT_THAT(MakeOverlayText(7.0, "demo", "fail", 6.41, "").stop_banner, HasSubstr("simulator failure"));
}

}  // namespace
}  // namespace odori
