#include "motion/bvh.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

namespace odori {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr double kExact = 0.0;
constexpr double kParseTolerance = 1e-12;

// A two-joint clip: root with 6 channels, a child with 3 in another order.
const char* kHeader =
    "HIERARCHY\n"                                                                 // 1
    "ROOT hip\n"                                                                  // 2
    "{\n"                                                                         // 3
    "  OFFSET 0 0 0\n"                                                            // 4
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"  // 5
    "  JOINT arm\n"                                                               // 6
    "  {\n"                                                                       // 7
    "    OFFSET 1 2 3\n"                                                          // 8
    "    CHANNELS 3 Yrotation Xrotation Zrotation\n"                              // 9
    "    End Site\n"                                                              // 10
    "    {\n"                                                                     // 11
    "      OFFSET 0 -1 0\n"                                                       // 12
    "    }\n"                                                                     // 13
    "  }\n"                                                                       // 14
    "}\n"                                                                         // 15
    "MOTION\n";                                                                   // 16

std::string Clip(const std::string& frames_line, const std::string& rows) {
  return std::string(kHeader) + frames_line + "Frame Time: 0.01\n" + rows;
}

// Parses `text` and returns the error message ("" if it parsed).
std::string ErrorOf(const std::string& text) {
  try {
    ParseBvhString(text, "clip.bvh");
  } catch (const MotionInputError& e) {
    return e.what();
  }
  return "";
}

TEST(BvhTest, ParsesHierarchyChannelsAndFrames) {
  const BvhClip clip =
      ParseBvhString(Clip("Frames: 2\n", "1 2 3 4 5 6 7 8 9\n-1 -2 -3 -4 -5 -6 -7 -8 -9.5e1\n"), "clip.bvh");
  ASSERT_EQ(clip.joints.size(), 2u);
  EXPECT_EQ(clip.joints[0].name, "hip");
  EXPECT_EQ(clip.joints[0].parent, -1);
  EXPECT_EQ(clip.joints[1].name, "arm");
  EXPECT_EQ(clip.joints[1].parent, 0);
  EXPECT_EQ(clip.joints[1].line, 6);
  EXPECT_EQ(clip.joints[1].offset, Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(clip.joints[1].has_end_site);
  EXPECT_EQ(clip.joints[1].end_site, Eigen::Vector3d(0, -1, 0));
  ASSERT_EQ(clip.joints[1].channels.size(), 3u);
  EXPECT_EQ(clip.joints[1].channels[0], BvhChannel::kYrotation);
  EXPECT_EQ(clip.joints[1].first_channel, 6);
  EXPECT_EQ(clip.num_channels, 9);
  EXPECT_EQ(clip.num_frames(), 2);
  EXPECT_NEAR(clip.frame_time_s, 0.01, kExact);
  EXPECT_NEAR(clip.rate_hz(), 100.0, kParseTolerance);
  EXPECT_EQ(clip.motion(0, 8), 9.0);
  EXPECT_EQ(clip.motion(1, 8), -95.0);
  EXPECT_EQ(clip.JointIndex("arm"), 1);
  EXPECT_EQ(clip.JointIndex("leg"), -1);
}

TEST(BvhTest, RowsMayWrapLinesAndUseCrLf) {
  const std::string text = Clip("Frames: 2\n", "1 2 3\r\n4 5 6 7 8 9\r\n10 11 12 13 14 15 16 17 18\r\n");
  const BvhClip clip = ParseBvhString(text, "clip.bvh");
  ASSERT_EQ(clip.num_frames(), 2);
  EXPECT_EQ(clip.motion(0, 3), 4.0);
  EXPECT_EQ(clip.motion(1, 0), 10.0);
}

TEST(BvhTest, SeveralRootsNamesWithSpacesAndZeroChannels) {
  const char* text =
      "HIERARCHY\nROOT first body\n{\nOFFSET 0 0 0\nCHANNELS 0\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n"
      "ROOT second\n{\nOFFSET 1 0 0\nCHANNELS 1 Zrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n45\n";
  const BvhClip clip = ParseBvhString(text, "roots.bvh");
  ASSERT_EQ(clip.joints.size(), 2u);
  EXPECT_EQ(clip.joints[0].name, "first body");
  EXPECT_EQ(clip.joints[1].parent, -1);
  EXPECT_EQ(clip.joints[1].first_channel, 0);
  EXPECT_EQ(clip.motion(0, 0), 45.0);
}

TEST(BvhTest, BothRealDialectsParseWithoutSpecialCases) {
  const BvhClip cmu = ParseBvhFile("../shared/mocap/cmu_60_12_salsa_lead.bvh");
  EXPECT_EQ(cmu.num_frames(), 1690);
  EXPECT_NEAR(cmu.frame_time_s, 0.008333, kExact);
  EXPECT_EQ(cmu.joints[0].channels.size(), 6u);
  EXPECT_EQ(cmu.joints[1].channels.size(), 3u);
  const BvhClip bandai = ParseBvhFile("../shared/mocap/bandai2_raise-up-both-hands_active_001.bvh");
  EXPECT_EQ(bandai.num_frames(), 38);
  for (const BvhJoint& joint : bandai.joints) EXPECT_EQ(joint.channels.size(), 6u) << joint.name;
  EXPECT_GE(bandai.JointIndex("UpperArm_R"), 0);
}

// One test per kind of bad input; each asserts file, line and rule.
TEST(BvhBadInputTest, EmptyFile) {
  EXPECT_THAT(ErrorOf(""), AllOf(HasSubstr("clip.bvh:1:"), HasSubstr("empty file")));
  EXPECT_THAT(ErrorOf(" \n\t\n"), HasSubstr("empty file"));
}

TEST(BvhBadInputTest, BinaryFile) {
  std::string text = Clip("Frames: 1\n", "1 2 3 4 5 6 7 8 9\n");
  text[20] = '\0';
  EXPECT_THAT(ErrorOf(text),
              AllOf(HasSubstr("clip.bvh:1:"), HasSubstr("binary file"), HasSubstr("offset 20")));
}

TEST(BvhBadInputTest, NotBvh) {
  EXPECT_THAT(ErrorOf("hello world\n"), AllOf(HasSubstr("clip.bvh:1:"), HasSubstr("expected 'HIERARCHY'")));
}

TEST(BvhBadInputTest, TruncatedHierarchy) {
  const std::string text = std::string(kHeader).substr(0, std::string(kHeader).find("  }\n}\n"));
  EXPECT_THAT(ErrorOf(text), AllOf(HasSubstr("clip.bvh:14:"), HasSubstr("truncated hierarchy"),
                                   HasSubstr("'arm' opened on line 6")));
  EXPECT_THAT(ErrorOf("HIERARCHY\nROOT hip\n{\n  OFFSET 0 0"),
              AllOf(HasSubstr("clip.bvh:4:"), HasSubstr("truncated")));
  EXPECT_THAT(ErrorOf(kHeader), AllOf(HasSubstr("clip.bvh:17:"), HasSubstr("expected 'Frames:'"),
                                      HasSubstr("truncated motion")));
}

TEST(BvhBadInputTest, TruncatedMotion) {
  EXPECT_THAT(
      ErrorOf(Clip("Frames: 3\n", "1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8 9\n")),
      AllOf(HasSubstr("truncated motion"), HasSubstr("'Frames: 3' (line 17)"), HasSubstr("after 2 frames")));
  EXPECT_THAT(ErrorOf(Clip("Frames: 2\n", "1 2 3 4 5 6 7 8 9\n1 2 3 4\n")),
              AllOf(HasSubstr("clip.bvh:20:"), HasSubstr("too few values"), HasSubstr("frame 2 has 4 values"),
                    HasSubstr("expected 9 values per frame")));
}

TEST(BvhBadInputTest, RowWithTooManyValues) {
  EXPECT_THAT(ErrorOf(Clip("Frames: 2\n", "1 2 3 4 5 6 7 8 9 10\n1 2 3 4 5 6 7 8 9\n")),
              AllOf(HasSubstr("clip.bvh:19:"), HasSubstr("too many values"), HasSubstr("has 10 values"),
                    HasSubstr("expected 9 values per frame")));
}

TEST(BvhBadInputTest, RowWithTooFewValuesFollowedByAnother) {
  EXPECT_THAT(ErrorOf(Clip("Frames: 2\n", "1 2 3 4 5 6 7 8\n1 2 3 4 5 6 7 8 9\n")),
              AllOf(HasSubstr("clip.bvh:20:"), HasSubstr("frame 1 (from line 19)"),
                    HasSubstr("or the previous row had too few")));
}

TEST(BvhBadInputTest, NonNumericValue) {
  EXPECT_THAT(ErrorOf(Clip("Frames: 1\n", "1 2 3 4 x5 6 7 8 9\n")),
              AllOf(HasSubstr("clip.bvh:19:"), HasSubstr("non-numeric value 'x5'"),
                    HasSubstr("channel 5 of frame 1")));
  EXPECT_THAT(ErrorOf(std::string(kHeader).replace(std::string(kHeader).find("1 2 3"), 5, "1 two 3")),
              AllOf(HasSubstr("clip.bvh:8:"), HasSubstr("non-numeric value 'two'"),
                    HasSubstr("OFFSET in joint 'arm'")));
}

TEST(BvhBadInputTest, NanOrInfinity) {
  EXPECT_THAT(ErrorOf(Clip("Frames: 1\n", "1 2 nan 4 5 6 7 8 9\n")),
              AllOf(HasSubstr("clip.bvh:19:"), HasSubstr("'nan'"), HasSubstr("NaN or infinity")));
  EXPECT_THAT(ErrorOf(Clip("Frames: 1\n", "1 2 3 4 5 6 7 8 -inf\n")),
              AllOf(HasSubstr("clip.bvh:19:"), HasSubstr("NaN or infinity")));
  EXPECT_THAT(ErrorOf(Clip("Frames: 1\n", "1 2 3 4 5 6 7 8 1e999\n")),
              AllOf(HasSubstr("clip.bvh:19:"), HasSubstr("out of the range")));
}

TEST(BvhBadInputTest, FrameTimeNotPositive) {
  for (const char* value : {"0", "-0.01"}) {
    const std::string text =
        std::string(kHeader) + "Frames: 1\nFrame Time: " + value + "\n1 2 3 4 5 6 7 8 9\n";
    EXPECT_THAT(ErrorOf(text),
                AllOf(HasSubstr("clip.bvh:18:"), HasSubstr("Frame Time"), HasSubstr("must be > 0")));
  }
}

TEST(BvhBadInputTest, ZeroFrames) {
  EXPECT_THAT(ErrorOf(Clip("Frames: 0\n", "")), AllOf(HasSubstr("clip.bvh:17:"), HasSubstr("zero frames")));
}

TEST(BvhBadInputTest, FrameCountDisagreesWithRows) {
  EXPECT_THAT(ErrorOf(Clip("Frames: 1\n", "1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8 9\n")),
              AllOf(HasSubstr("clip.bvh:20:"), HasSubstr("frame count disagrees"),
                    HasSubstr("'Frames: 1' (line 17)")));
}

TEST(BvhBadInputTest, UnbalancedBraces) {
  std::string missing_close = kHeader;
  missing_close.erase(missing_close.find("  }\n}\n"), 4);  // drop the '}' closing 'arm'
  EXPECT_THAT(
      ErrorOf(missing_close + "Frames: 1\n"),
      AllOf(HasSubstr("clip.bvh:15:"), HasSubstr("unbalanced braces"), HasSubstr("'hip' opened on line 2")));
  std::string extra_close = kHeader;
  extra_close.insert(extra_close.find("MOTION"), "}\n");
  EXPECT_THAT(ErrorOf(extra_close),
              AllOf(HasSubstr("clip.bvh:16:"), HasSubstr("unbalanced braces"), HasSubstr("no open joint")));
  EXPECT_THAT(ErrorOf("HIERARCHY\nROOT hip\nOFFSET 0 0 0\n"),
              AllOf(HasSubstr("clip.bvh:3:"), HasSubstr("expected '{' after joint 'hip'")));
}

TEST(BvhBadInputTest, UnknownChannelName) {
  std::string text = kHeader;
  text.replace(text.find("Yrotation Xrotation Zrotation"), 9, "Wrotation");
  EXPECT_THAT(ErrorOf(text + "Frames: 1\n"),
              AllOf(HasSubstr("clip.bvh:9:"), HasSubstr("unknown channel name 'Wrotation'"),
                    HasSubstr("joint 'arm'")));
  std::string bad_count = kHeader;
  bad_count.replace(bad_count.find("CHANNELS 3"), 10, "CHANNELS 7");
  EXPECT_THAT(ErrorOf(bad_count), AllOf(HasSubstr("clip.bvh:9:"), HasSubstr("must be an integer in [0, 6]")));
}

TEST(BvhBadInputTest, DuplicateJointName) {
  std::string text = kHeader;
  text.replace(text.find("JOINT arm"), 9, "JOINT hip");
  EXPECT_THAT(ErrorOf(text),
              AllOf(HasSubstr("clip.bvh:6:"), HasSubstr("duplicate joint name 'hip'"), HasSubstr("line 2")));
}

TEST(BvhBadInputTest, AbsurdSizesAreCapped) {
  EXPECT_THAT(ErrorOf(Clip("Frames: 5000000\n", "")),
              AllOf(HasSubstr("clip.bvh:17:"), HasSubstr("exceeds the cap of 1000000 frames")));
  // 9 channels x 1e6 frames is within the frame cap; the value cap is checked too
  std::string wide =
      "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation "
      "Zrotation\n";
  for (int j = 0; j < 1700; ++j)
    wide += "JOINT j" + std::to_string(j) +
            "\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation\n";
  EXPECT_THAT(ErrorOf(wide), HasSubstr("too many channels: more than the cap of 10000"));
  std::string many = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\n";
  for (int j = 0; j < 10001; ++j) many += "JOINT j" + std::to_string(j) + "\n{\nOFFSET 0 0 0\n";
  EXPECT_THAT(ErrorOf(many), HasSubstr("too many joints: more than the cap of 10000"));
  std::string values =
      "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation "
      "Zrotation\n";
  for (int j = 0; j < 40; ++j)
    values += "JOINT j" + std::to_string(j) +
              "\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation\n";
  for (int j = 0; j < 41; ++j) values += "}\n";
  values += "MOTION\nFrames: 900000\nFrame Time: 0.01\n";
  EXPECT_THAT(ErrorOf(values), AllOf(HasSubstr("exceeds the cap of 200000000 values")));
}

TEST(BvhBadInputTest, FrameTimeOutsideTheCaptureRange) {
  const std::string rows = "1 2 3 4 5 6 7 8 9\n";
  for (const char* value : {"1e300", "1e6", "1.5", "1e-300", "0.00009"}) {
    std::string text = Clip("Frames: 1\n", rows);
    text.replace(text.find("0.01"), 4, value);
    EXPECT_THAT(ErrorOf(text), AllOf(HasSubstr("clip.bvh:18:"), HasSubstr("is outside [0.0001, 1] s"))) << value;
  }
  for (const char* value : {"0.0001", "1"}) {
    std::string text = Clip("Frames: 1\n", rows);
    text.replace(text.find("0.01"), 4, value);
    EXPECT_EQ(ErrorOf(text), "") << value;
  }
}

TEST(BvhBadInputTest, ClipsLongerThanADayAreRefused) {
  // 100,000 frames of 1 s: the text is short, the clip 27.8 h
  std::string text = Clip("Frames: 100000\n", "");
  text.replace(text.find("0.01"), 4, "1");
  EXPECT_THAT(ErrorOf(text), AllOf(HasSubstr("clip.bvh:18:"), HasSubstr("longer than the cap of 24 h")));
}

TEST(BvhBadInputTest, AFrameCountTheTextCannotHoldAllocatesOnlyTheText) {
  // a million frames declared over two rows: refused as truncated after reading what is there
  EXPECT_THAT(ErrorOf(Clip("Frames: 1000000\n", "1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8 9\n")),
              AllOf(HasSubstr("truncated motion"), HasSubstr("after 2 frames")));
}

TEST(BvhBadInputTest, ValuesBeyondAnyCapture) {
  std::string offset = Clip("Frames: 1\n", "1 2 3 4 5 6 7 8 9\n");
  offset.replace(offset.find("OFFSET 1 2 3") + 7, 1, "1e200");
  EXPECT_THAT(ErrorOf(offset), AllOf(HasSubstr("clip.bvh:8:"), HasSubstr("exceeds 1e6 in magnitude")));
  EXPECT_THAT(ErrorOf(Clip("Frames: 1\n", "1 2 3 4 5 6 7 8 -2e6\n")),
              AllOf(HasSubstr("clip.bvh:19:"), HasSubstr("channel 9 of frame 1 exceeds 1e6")));
  EXPECT_EQ(ErrorOf(Clip("Frames: 1\n", "1 2 3 4 5 6 7 8 1e6\n")), "");
}

TEST(BvhBadInputTest, CrOnlyLineEnds) {
  std::string text = Clip("Frames: 1\n", "1 2 3 4 5 6 7 8 9\n");
  std::replace(text.begin(), text.end(), '\n', '\r');
  EXPECT_THAT(ErrorOf(text), AllOf(HasSubstr("clip.bvh:1:"), HasSubstr("CR-only (classic Mac) line ends")));
}

TEST(BvhBadInputTest, JointNamesMustBeUtf8) {
  std::string text = Clip("Frames: 1\n", "1 2 3 4 5 6 7 8 9\n");
  text.replace(text.find("arm"), 3, "\xe4rm");
  EXPECT_THAT(ErrorOf(text), AllOf(HasSubstr("clip.bvh:6:"), HasSubstr("not UTF-8")));
}

TEST(BvhBadInputTest, DirectoriesAndOversizedFiles) {
  const std::string dir = ::testing::TempDir() + "odori_bvh_dir.bvh";
  std::filesystem::create_directories(dir);
  try {
    ParseBvhFile(dir);
    ADD_FAILURE() << "a directory parsed";
  } catch (const MotionInputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("it is a directory"));
  }
  const std::string big = ::testing::TempDir() + "odori_big.bvh";
  std::ofstream(big) << "HIERARCHY\n";
  std::filesystem::resize_file(big, kBvhMaxFileBytes + 1);  // sparse
  try {
    ParseBvhFile(big);
    ADD_FAILURE() << "an oversized file parsed";
  } catch (const MotionInputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("more than the cap of 67108864"));
  }
  std::filesystem::remove(big);
  std::filesystem::remove_all(dir);
}

TEST(BvhBadInputTest, UnreadableFile) {
  try {
    ParseBvhFile("no/such/clip.bvh");
    FAIL() << "expected MotionInputError";
  } catch (const MotionInputError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("no/such/clip.bvh"), HasSubstr("no such file")));
  }
}

}  // namespace
}  // namespace odori
