// MujocoTest: a GoogleTest fixture that turns every MuJoCo warning or error
// raised during a test into a test failure (STYLE.md §11). Reusable by any
// folder's tests: #include "robot/mujoco_test_fixture.h" (tests/ is on the
// include path) and derive the test class from odori::testing::MujocoTest.
//
// SetUp installs mju_user_warning / mju_user_error hooks, TearDown restores the
// previous ones. A warning adds a non-fatal failure with MuJoCo's message; an
// error adds one and throws std::runtime_error (MuJoCo would exit if the hook
// returned), which GoogleTest reports in the test that raised it. Code inside
// an odori::MujocoErrorScope (e.g. RobotModel::Load) still gets its own
// exception on that thread. mjData warnings (mj_warning: bad qacc, contact
// buffer full, ...) only print once per mjData; ExpectNoDataWarnings checks the
// counters of a given mjData as well.
#pragma once

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

namespace odori {
namespace testing {

class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_warning_ = mju_user_warning;
    previous_error_ = mju_user_error;
    mju_user_warning = &OnWarning;
    mju_user_error = &OnError;
  }
  void TearDown() override {
    mju_user_warning = previous_warning_;
    mju_user_error = previous_error_;
  }

  // Fails the test for every warning counter of `d` that is non-zero.
  static void ExpectNoDataWarnings(const mjData* d) {
    for (int i = 0; i < mjNWARNING; ++i) {
      EXPECT_EQ(d->warning[i].number, 0)
          << "MuJoCo data warning #" << i << " raised " << d->warning[i].number
          << " times (last info " << d->warning[i].lastinfo << ")";
    }
  }

  static void OnWarning(const char* msg) { ADD_FAILURE() << "MuJoCo warning: " << msg; }
  static void OnError(const char* msg) {
    ADD_FAILURE() << "MuJoCo error: " << msg;
    throw std::runtime_error(std::string("MuJoCo error: ") + msg);
  }

 private:
  void (*previous_warning_)(const char*) = nullptr;
  void (*previous_error_)(const char*) = nullptr;
};

}  // namespace testing
}  // namespace odori
