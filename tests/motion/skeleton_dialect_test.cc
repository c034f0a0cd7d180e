#include "motion/skeleton_dialect.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace odori {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string LoadError(const std::string& yaml) {
  const std::string path = ::testing::TempDir() + "/odori_bad_dialect.yaml";
  std::ofstream(path) << yaml;
  std::string message;
  try {
    LoadDialectFile(path);
  } catch (const MotionInputError& e) {
    message = e.what();
  }
  std::remove(path.c_str());
  return message;
}

TEST(SkeletonDialectTest, DetectsBothRealDialects) {
  EXPECT_EQ(DetectDialect(ParseBvhFile("../shared/mocap/cmu_61_12_salsa_follow.bvh")).name, "cmu");
  EXPECT_EQ(DetectDialect(ParseBvhFile("../shared/mocap/bandai1_byebye_happy_001.bvh")).name, "bandai");
}

TEST(SkeletonDialectTest, UnknownSkeletonAsksForADialectFile) {
  const BvhClip clip = ParseBvhString(
      "HIERARCHY\nROOT x\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\nFrame Time: 1\n0\n",
      "odd.bvh");
  try {
    DetectDialect(clip);
    FAIL();
  } catch (const MotionInputError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("odd.bvh"), HasSubstr("cannot detect the skeleton dialect"),
                                HasSubstr("YAML dialect file")));
  }
}

TEST(SkeletonDialectTest, BadDialectFiles) {
  EXPECT_THAT(LoadError("segments: {pelvis: a}\nextra: 1\n"),
              AllOf(HasSubstr(":2:"), HasSubstr("unknown key 'extra'")));
  EXPECT_THAT(LoadError("segments: {pelvis: a, tail: b}\n"), HasSubstr("segments.tail is not a segment"));
  EXPECT_THAT(LoadError("segments: {pelvis: a}\n"), HasSubstr("segments.chest is missing"));
  const std::string all =
      "segments: {pelvis: a, chest: b, head: c, right_upper_arm: d, right_forearm: e, right_hand: f, "
      "left_upper_arm: g, left_forearm: h, left_hand: i}\n";
  EXPECT_THAT(LoadError(all + "axes: {chest: {up: '+W'}}\n"),
              HasSubstr("axes.chest.up = '+W' must be one of"));
  EXPECT_THAT(LoadError(all + "axes: {chest: {up: '+X', left: '-X'}}\n"),
              HasSubstr("up and left must be different axes"));
  EXPECT_THAT(LoadError("segments: [\n"), HasSubstr("YAML error"));
  EXPECT_EQ(LoadError(all), "");
  EXPECT_THAT(
      [] {
        try {
          LoadDialectFile("no/such.yaml");
        } catch (const MotionInputError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("no/such.yaml: cannot open"));
}

}  // namespace
}  // namespace odori
