#include "experiment/results_dir.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace odori {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path Scratch() {
  const fs::path p = fs::temp_directory_path() / ("odori_results_dir_test_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A finished run of `final_dir` whose summary.json says `text`.
void WriteRun(const fs::path& final_dir, const std::string& text) {
  ResultsDir dir(final_dir.string());
  std::ofstream(dir.File("summary.json")) << text;
  dir.Commit();
}

// The message of the OutputDirError that ResultsDir(out) throws, or "".
std::string Refusal(const fs::path& out) {
  try {
    ResultsDir dir(out.string());
  } catch (const OutputDirError& e) {
    return e.what();
  }
  return "";
}

TEST(ResultsDirTest, WritesUnderTemporaryNameAndRenamesOnCommit) {
  const fs::path root = Scratch();
  const fs::path final_dir = root / "results" / "demo";
  {
    ResultsDir dir(final_dir.string());
    EXPECT_EQ(dir.temp_path(), final_dir.string() + ".tmp-" + std::to_string(::getpid()));
    std::ofstream(dir.File("summary.json")) << "{}";
    EXPECT_FALSE(fs::exists(final_dir));
    EXPECT_TRUE(fs::is_regular_file(final_dir.string() + ".lock"));
    dir.Commit();
  }
  EXPECT_TRUE(fs::is_regular_file(final_dir / "summary.json"));
  EXPECT_TRUE(fs::is_regular_file(final_dir / kResultsMarker));
  EXPECT_FALSE(fs::exists(final_dir.string() + ".tmp-" + std::to_string(::getpid())));
  EXPECT_FALSE(fs::exists(final_dir.string() + ".lock"));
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

TEST(ResultsDirTest, CommitWithoutSummaryIsAProgrammingError) {
  const fs::path root = Scratch();
  ResultsDir dir((root / "demo").string());
  EXPECT_THROW(dir.Commit(), std::logic_error);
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
  const fs::path dead_users = root / ("demo.tmp-" + std::to_string(child + 100000)) / "mine.txt";
  const fs::path alive = root / "demo.tmp-1";  // init never exits
  const fs::path other = root / "demos.tmp-" / "x";
  const fs::path not_a_pid = root / "demo.tmp-old";
  for (const fs::path& p : {dead, alive, other, not_a_pid}) fs::create_directories(p);
  std::ofstream(dead / kResultsMarker) << "odori";
  fs::create_directories(dead_users.parent_path());
  std::ofstream(dead_users) << "not odori's";  // no marker: never removed
  ResultsDir dir(final_dir.string());
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(dead_users));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_TRUE(fs::exists(not_a_pid));
  EXPECT_TRUE(fs::is_directory(dir.temp_path()));
  fs::remove_all(root);
}

TEST(ResultsDirTest, CommitReplacesAnOlderRun) {
  const fs::path root = Scratch();
  const fs::path final_dir = root / "demo";
  WriteRun(final_dir, "old");
  std::ofstream(final_dir / "stale.txt") << "old";
  WriteRun(final_dir.string() + "/", "new");
  EXPECT_FALSE(fs::exists(final_dir / "stale.txt"));
  EXPECT_EQ(Read(final_dir / "summary.json"), "new");
  EXPECT_FALSE(fs::exists(final_dir.string() + ".old-" + std::to_string(::getpid())));
  fs::remove_all(root);
}

TEST(ResultsDirTest, ReplacesAnEmptyDirectory) {
  const fs::path root = Scratch();
  fs::create_directories(root / "demo");
  WriteRun(root / "demo", "{}");
  EXPECT_TRUE(fs::is_regular_file(root / "demo" / "summary.json"));
  fs::remove_all(root);
}

TEST(ResultsDirTest, RefusesTheCurrentDirectoryAndItsAncestors) {
  const fs::path root = Scratch();
  std::ofstream(root / "keep.txt") << "the user's";
  std::ofstream(root / kResultsMarker) << "even with a marker";
  std::ofstream(root / "summary.json") << "{}";
  const fs::path cwd = fs::current_path();
  fs::create_directories(root / "sub");
  fs::current_path(root / "sub");
  EXPECT_THAT(Refusal("."), HasSubstr("is the current directory or contains it"));
  EXPECT_THAT(Refusal("./"), HasSubstr("is the current directory or contains it"));
  EXPECT_THAT(Refusal(".."), HasSubstr("is the current directory or contains it"));
  EXPECT_THAT(Refusal(root), HasSubstr("is the current directory or contains it"));
  EXPECT_THAT(Refusal("/"), HasSubstr("is the current directory or contains it"));
  fs::current_path(cwd);
  EXPECT_EQ(Read(root / "keep.txt"), "the user's");
  EXPECT_TRUE(fs::is_directory(root / "sub"));
  fs::remove_all(root);
}

TEST(ResultsDirTest, RefusesAFileALinkAndAnUnrelatedFolder) {
  const fs::path root = Scratch();
  std::ofstream(root / "notes.txt") << "the user's";
  fs::create_directories(root / "photos");
  std::ofstream(root / "photos" / "a.jpg") << "jpeg";
  fs::create_directories(root / "half");  // summary.json but no marker
  std::ofstream(root / "half" / "summary.json") << "{}";
  fs::create_directory_symlink(root / "photos", root / "link");

  EXPECT_THAT(Refusal(root / "notes.txt"), HasSubstr("notes.txt': exists and is not a directory"));
  EXPECT_THAT(Refusal(root / "photos"), HasSubstr("photos': exists and is not a results directory odori wrote"));
  EXPECT_THAT(Refusal(root / "half"), HasSubstr("half': exists and is not a results directory odori wrote"));
  EXPECT_THAT(Refusal(root / "link"), HasSubstr("link': is a symbolic link"));
  EXPECT_EQ(Read(root / "notes.txt"), "the user's");
  EXPECT_EQ(Read(root / "photos" / "a.jpg"), "jpeg");
  // nothing of odori's left beside them
  for (const fs::directory_entry& e : fs::directory_iterator(root))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  fs::remove_all(root);
}

TEST(ResultsDirTest, RefusesAFolderThatAppearedDuringTheRun) {
  const fs::path root = Scratch();
  ResultsDir dir((root / "demo").string());
  std::ofstream(dir.File("summary.json")) << "{}";
  fs::create_directories(root / "demo");
  std::ofstream(root / "demo" / "mine.txt") << "the user's";
  EXPECT_THROW(dir.Commit(), OutputDirError);
  EXPECT_EQ(Read(root / "demo" / "mine.txt"), "the user's");
  fs::remove_all(root);
}

TEST(ResultsDirTest, NamesAParentThatCannotBeADirectory) {
  const fs::path root = Scratch();
  std::ofstream(root / "file") << "x";
  EXPECT_THAT(Refusal(root / "file" / "sub"), HasSubstr("cannot create its parent directory"));
  EXPECT_THAT(Refusal("/proc/odori_results"), HasSubstr("/proc/odori_results"));
  fs::remove_all(root);
}

TEST(ResultsDirTest, ASecondWriterOfTheSameDirectoryIsRefused) {
  const fs::path root = Scratch();
  ResultsDir first((root / "demo").string());
  EXPECT_THAT(Refusal(root / "demo"),
              HasSubstr("another odori run (pid " + std::to_string(::getpid()) + ") is writing it"));
  EXPECT_TRUE(fs::is_directory(first.temp_path()));  // the first run's work is untouched
  fs::remove_all(root);
}

// Runs `run` of final_dir in a child that `run` kills with SIGKILL (no
// destructor runs, as in a crash); returns the child's pid once it is gone.
pid_t KilledRun(const fs::path& final_dir, const std::function<void(ResultsDir&)>& run) {
  const pid_t child = fork();
  if (child == 0) {
    ResultsDir dir(final_dir.string());
    run(dir);
    _exit(0);  // not reached when run kills
  }
  int status = 0;
  EXPECT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  return child;
}

TEST(ResultsDirTest, TheLockDiesWithItsProcess) {
  const fs::path root = Scratch();
  const fs::path final_dir = root / "demo";
  // the lock file stays, its flock goes with the process
  const pid_t child = KilledRun(final_dir, [](ResultsDir&) { raise(SIGKILL); });
  EXPECT_TRUE(fs::exists(final_dir.string() + ".lock"));
  WriteRun(final_dir, "after");
  EXPECT_EQ(Read(final_dir / "summary.json"), "after");
  EXPECT_FALSE(fs::exists(final_dir.string() + ".tmp-" + std::to_string(child)));
  fs::remove_all(root);
}

// Kills a run inside Commit, between its two renames, then checks what a
// crash there leaves and what the next run of the same directory makes of it.
TEST(ResultsDirTest, AKillBetweenTheRenamesKeepsTheOldResults) {
  const fs::path root = Scratch();
  const fs::path final_dir = root / "demo";
  WriteRun(final_dir, "old");
  const pid_t child = KilledRun(final_dir, [](ResultsDir& dir) {
    std::ofstream(dir.File("summary.json")) << "new";
    dir.Commit([] { raise(SIGKILL); });
  });
  // at the crash: the old results complete, aside; the new complete, under the temporary name
  const fs::path aside = final_dir.string() + ".old-" + std::to_string(child);
  EXPECT_FALSE(fs::exists(final_dir));
  EXPECT_EQ(Read(aside / "summary.json"), "old");
  EXPECT_EQ(Read(final_dir.string() + ".tmp-" + std::to_string(child) + "/summary.json"), "new");

  // the next run puts the old back before it starts, and clears the rest
  {
    ResultsDir next(final_dir.string());
    EXPECT_EQ(Read(final_dir / "summary.json"), "old");
    EXPECT_FALSE(fs::exists(aside));
    EXPECT_FALSE(fs::exists(final_dir.string() + ".tmp-" + std::to_string(child)));
  }
  EXPECT_EQ(Read(final_dir / "summary.json"), "old");  // a run that fails leaves it
  fs::remove_all(root);
}

TEST(ResultsDirTest, AKillBeforeTheSwapLeavesTheOldInPlace) {
  const fs::path root = Scratch();
  const fs::path final_dir = root / "demo";
  WriteRun(final_dir, "old");
  KilledRun(final_dir, [](ResultsDir& dir) {
    std::ofstream(dir.File("summary.json")) << "half";
    raise(SIGKILL);
  });
  EXPECT_EQ(Read(final_dir / "summary.json"), "old");
  WriteRun(final_dir, "new");
  EXPECT_EQ(Read(final_dir / "summary.json"), "new");
  fs::remove_all(root);
}

}  // namespace
}  // namespace odori
