#include "experiment/results_dir.h"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace odori {
namespace {

namespace fs = std::filesystem;

fs::path Scratch() {
  const fs::path p = fs::temp_directory_path() / ("odori_results_dir_test_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

TEST(ResultsDirTest, WritesUnderTemporaryNameAndRenamesOnCommit) {
  const fs::path root = Scratch();
  const fs::path final_dir = root / "results" / "demo";
  {
    ResultsDir dir(final_dir.string());
    EXPECT_EQ(dir.temp_path(), final_dir.string() + ".tmp-" + std::to_string(::getpid()));
    std::ofstream(dir.File("summary.json")) << "{}";
    EXPECT_FALSE(fs::exists(final_dir));
    dir.Commit();
  }
  EXPECT_TRUE(fs::is_regular_file(final_dir / "summary.json"));
  EXPECT_FALSE(fs::exists(final_dir.string() + ".tmp-" + std::to_string(::getpid())));
  fs::remove_all(root);
}

TEST(ResultsDirTest, UncommittedRunLeavesNothingThatLooksFinished) {
  const fs::path root = Scratch();
  const fs::path final_dir = root / "demo";
  std::string temp;
  {
    ResultsDir dir(final_dir.string());
    temp = dir.temp_path();
    std::ofstream(dir.File("spline.json")) << "{}";
  }
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_FALSE(fs::exists(final_dir));
  fs::remove_all(root);
}

TEST(ResultsDirTest, RemovesTheTemporariesOfRunsThatAreGone) {
  // a run killed by Ctrl-C leaves <out>.tmp-<pid>; the next run of <out> removes it
  const fs::path root = Scratch();
  const fs::path final_dir = root / "demo";
  const pid_t child = fork();
  if (child == 0) _exit(0);
  ASSERT_GT(child, 0);
  ASSERT_EQ(waitpid(child, nullptr, 0), child);  // reaped: the pid is gone
  const fs::path dead = root / ("demo.tmp-" + std::to_string(child));
  const fs::path alive = root / "demo.tmp-1";  // init never exits
  const fs::path other = root / "demos.tmp-" / "x";
  const fs::path not_a_pid = root / "demo.tmp-old";
  for (const fs::path& p : {dead, alive, other, not_a_pid}) fs::create_directories(p);
  ResultsDir dir(final_dir.string());
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_TRUE(fs::exists(not_a_pid));
  EXPECT_TRUE(fs::is_directory(dir.temp_path()));
  fs::remove_all(root);
}

TEST(ResultsDirTest, CommitReplacesAnOlderRun) {
  const fs::path root = Scratch();
  const fs::path final_dir = root / "demo";
  fs::create_directories(final_dir);
  std::ofstream(final_dir / "stale.txt") << "old";
  {
    ResultsDir dir((final_dir.string() + "/"));
    std::ofstream(dir.File("summary.json")) << "{}";
    dir.Commit();
  }
  EXPECT_FALSE(fs::exists(final_dir / "stale.txt"));
  EXPECT_TRUE(fs::exists(final_dir / "summary.json"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace odori
