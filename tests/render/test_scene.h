// Shared fixtures of the render tests: a small inline scene (a red two-link
// "robot" on a grey floor, named cameras) and a temporary directory.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "render/rgb_image.h"

namespace odori {
namespace testing {

// Robot geoms are pure red, the floor grey, the sky (MuJoCo default) dark.
inline constexpr char kTestSceneXml[] = R"(
<mujoco model="render_test">
  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.5 0.5 0.5"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1=".5 .5 .5" rgb2=".6 .6 .6" width="256" height="256"/>
    <material name="floor" texture="grid" texrepeat="4 4"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" castshadow="true"/>
    <geom name="floor" type="plane" size="3 3 0.1" material="floor"/>
    <camera name="front" pos="2.2 0 1.0" xyaxes="0 1 0 -0.35 0 1"/>
    <camera name="side" pos="0 -2.2 1.0" xyaxes="1 0 0 0 0.35 1"/>
    <body name="torso" pos="0 0 0.9">
      <geom type="box" size="0.12 0.18 0.25" rgba="1 0 0 1"/>
      <body name="upper_arm" pos="0 -0.24 0.2">
        <joint name="SHOULDER" type="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.05" rgba="1 0 0 1"/>
        <body name="forearm" pos="0 0 -0.3">
          <joint name="ELBOW" type="hinge" axis="0 1 0"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.045" rgba="1 0 0 1"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
)";

// A fresh directory under the system temp dir, removed at the end.
class TempDir {
 public:
  TempDir() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() / ("odori_render_" + std::string(info->test_suite_name()) +
                                                      "_" + info->name() + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// Writes the test scene into `dir` and returns its path.
inline std::string WriteTestScene(const TempDir& dir) {
  const std::string path = dir.file("scene.xml");
  std::ofstream(path) << kTestSceneXml;
  return path;
}

// Pixels that are clearly red (the test robot), clearly green (the ghost).
inline bool IsRed(const uint8_t* p) { return p[0] > 80 && p[0] > 2 * p[1] && p[0] > 2 * p[2]; }
inline bool IsGreenish(const uint8_t* p) { return p[1] > 80 && p[1] > p[0] + 30 && p[1] > p[2] + 30; }

inline int CountPixels(const RgbImage& image, bool (*predicate)(const uint8_t*)) {
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) count += predicate(image.at(x, y)) ? 1 : 0;
  return count;
}

inline std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace testing
}  // namespace odori
