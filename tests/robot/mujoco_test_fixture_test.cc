// The fixture itself: a MuJoCo warning or error becomes a test failure, and
// MujocoErrorScope still turns an error into its own exception.
#include "robot/mujoco_test_fixture.h"

#include <gmock/gmock.h>
#include <gtest/gtest-spi.h>

#include "robot/mujoco_error.h"

namespace odori {
namespace {

using ::testing::HasSubstr;

class MujocoFixtureTest : public testing::MujocoTest {};

TEST_F(MujocoFixtureTest, WarningBecomesFailure) {
  EXPECT_NONFATAL_FAILURE(mju_warning("odori fixture probe"), "MuJoCo warning: odori fixture probe");
}

TEST_F(MujocoFixtureTest, ErrorBecomesFailureAndThrows) {
  EXPECT_NONFATAL_FAILURE(EXPECT_THROW(mju_error("odori fixture probe"), std::runtime_error),
                          "MuJoCo error: odori fixture probe");
}

TEST_F(MujocoFixtureTest, DataWarningBecomesFailure) {
  mjModel* m = mj_loadXML("models/hrp2_upper.xml", nullptr, nullptr, 0);
  ASSERT_NE(m, nullptr);
  mjData* d = mj_makeData(m);
  d->warning[mjWARN_BADQACC].number = 1;  // as mj_warning would count it
  EXPECT_NONFATAL_FAILURE(ExpectNoDataWarnings(d), "raised 1 times");
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST_F(MujocoFixtureTest, ErrorScopeThrowsItsOwnExceptionAndRestoresTheHook) {
  {
    MujocoErrorScope scope;
    try {
      mju_error("odori scope probe");
      FAIL() << "mju_error returned inside a MujocoErrorScope";
    } catch (const MujocoError& e) {
      EXPECT_THAT(e.what(), HasSubstr("odori scope probe"));
    }
  }
  EXPECT_EQ(mju_user_error, &OnError);
}

TEST_F(MujocoFixtureTest, NestedErrorScopesRestoreOnlyAtTheEnd) {
  {
    MujocoErrorScope outer;
    { MujocoErrorScope inner; }
    EXPECT_THROW(mju_error("odori nested probe"), MujocoError);
  }
  EXPECT_EQ(mju_user_error, &OnError);
}

}  // namespace
}  // namespace odori
