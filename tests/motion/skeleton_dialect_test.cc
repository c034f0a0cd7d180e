#include "motion/skeleton_dialect.h"

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace odori {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string LoadError(const std::string& yaml) {
  // one file per process: ctest runs the tests of this file side by side
  const std::string path = ::testing::TempDir() + "/odori_bad_dialect_" + std::to_string(::getpid()) + ".yaml";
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

TEST(SkeletonDialectTest, NodesOfTheWrongTypeAreNamed) {
  const std::string all =
      "segments: {pelvis: a, chest: b, head: c, right_upper_arm: d, right_forearm: e, right_hand: f, "
      "left_upper_arm: g, left_forearm: h, left_hand: i}\n";
  EXPECT_THAT(LoadError("? [a, b]\n: 1\n"), AllOf(HasSubstr(":1:"), HasSubstr("a key must be a plain name")));
  EXPECT_THAT(LoadError("segments:\n  ? {x: 1}\n  : a\n"), HasSubstr("a key under segments. must be a plain name"));
  EXPECT_THAT(LoadError("segments: {pelvis: [a]}\n"), HasSubstr("segments.pelvis must be a joint name"));
  EXPECT_THAT(LoadError(all + "axes: {pelvis: [up, left]}\n"),
              AllOf(HasSubstr(":2:"), HasSubstr("axes.pelvis must be a mapping {up: AXIS, left: AXIS}")));
  EXPECT_THAT(LoadError(all + "axes: {pelvis: {[up]: +Y}}\n"), HasSubstr("a key under axes.pelvis. must be a plain"));
  EXPECT_THAT(LoadError(all + "axes: {pelvis: {up: [+Y]}}\n"), HasSubstr("axes.pelvis.up = '' must be one of"));
  EXPECT_THAT(LoadError("segments: {pelvis: \"caf\xe9\"}\n"), HasSubstr(":1: the dialect file is not UTF-8"));
}

}  // namespace
}  // namespace odori
