// Every class of bad input found by trying odori as an adversarial user would
// (issue 15), through the real binary: exit 2, one error message naming the
// file or key, no `.tmp-` directory left behind, the user's files intact, and
// at most 512 MB of memory (ru_maxrss of the child, from wait4).
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace odori {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr int kExitBadInput = 2;
constexpr long kMaxRssKb = 512 * 1024;

struct Outcome {
  int status = -1;     // exit status, -1 when killed by a signal
  std::string err;     // stderr
  long max_rss_kb = 0;  // peak resident memory of the child
};

// A started odori: its pid and the file its stderr goes to.
struct Child {
  pid_t pid = -1;
  std::string err_path;
};

Child Start(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& err_path) {
  Child child;
  child.err_path = err_path.string();
  child.pid = fork();
  if (child.pid == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(126);
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = open("/dev/null", O_WRONLY);
    dup2(err, STDERR_FILENO);
    dup2(null, STDOUT_FILENO);
    std::vector<char*> argv;
    std::string binary = ODORI_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(ODORI_BINARY, argv.data());
    _exit(127);
  }
  return child;
}

Outcome Wait(const Child& child) {
  Outcome outcome;
  int status = 0;
  struct rusage usage {};
  if (wait4(child.pid, &status, 0, &usage) != child.pid) return outcome;
  outcome.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  outcome.max_rss_kb = usage.ru_maxrss;
  std::ifstream in(child.err_path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  outcome.err = text.str();
  return outcome;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The first lines of a real clip (its hierarchy and `rows` frames), with
// the Frames and Frame Time lines as given.
std::string ClipText(int rows, const std::string& frames_line, const std::string& frame_time_line) {
  const std::string text = Read(fs::path(ODORI_SOURCE_DIR) / "../shared/mocap/cmu_60_12_salsa_lead.bvh");
  const size_t motion = text.find("MOTION");
  std::string out = text.substr(0, motion) + "MOTION\n" + frames_line + "\n" + frame_time_line + "\n";
  size_t pos = text.find("Frame Time");
  pos = text.find('\n', pos) + 1;
  for (int r = 0; r < rows; ++r) {
    const size_t end = text.find('\n', pos) + 1;
    out += text.substr(pos, end - pos);
    pos = end;
  }
  return out;
}

std::string ClipText(int rows) {
  return ClipText(rows, "Frames: " + std::to_string(rows), "Frame Time: 0.008333");
}

class BadInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("odori_bad_input_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  Outcome Odori(const std::vector<std::string>& args, const fs::path& cwd = {}) {
    return Wait(Start(args, cwd.empty() ? dir_ : cwd, dir_ / "stderr.txt"));
  }
  // `odori run` of a config written here, results into dir_/out
  Outcome RunConfig(const std::string& yaml, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"run", Write("exp.yaml", yaml).string(), "--no-render", "--out",
                                     (dir_ / "out").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return Odori(args);
  }
  // The promises of issue 15 for one rejected input.
  void ExpectRejected(const Outcome& o, const std::string& names) {
    EXPECT_EQ(o.status, kExitBadInput) << o.err;
    // one error message (progress lines say no "error")
    int messages = 0;
    std::istringstream lines(o.err);
    for (std::string line; std::getline(lines, line);)
      if (line.find(" error: ") != std::string::npos || line.find("odori: usage:") == 0) ++messages;
    EXPECT_EQ(messages, 1) << o.err;
    EXPECT_THAT(o.err, HasSubstr(names));
    EXPECT_THAT(o.err, Not(HasSubstr("internal error")));
    EXPECT_EQ(o.err.find('\x1b'), std::string::npos) << "a raw ESC reached the terminal";
    EXPECT_LE(o.max_rss_kb, kMaxRssKb);
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir_))
      EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "left behind: " << e.path();
    EXPECT_FALSE(fs::exists(dir_ / "out")) << "a results directory for a rejected run";
  }
  fs::path dir_;
};

// --- the results directory -------------------------------------------------

TEST_F(BadInputTest, OutIsTheCurrentDirectory) {
  Write("keep.txt", "the user's");
  const Outcome o = Odori({"run", Write("exp.yaml", "name: x\n").string(), "--no-render", "--out", "."});
  ExpectRejected(o, "'.': is the current directory or contains it");
  EXPECT_EQ(Read(dir_ / "keep.txt"), "the user's");
}

TEST_F(BadInputTest, OutIsAnExistingFile) {
  Write("notes.txt", "the user's");
  const Outcome o = Odori({"run", Write("exp.yaml", "name: x\n").string(), "--no-render", "--out", "notes.txt"});
  ExpectRejected(o, "notes.txt': exists and is not a directory");
  EXPECT_EQ(Read(dir_ / "notes.txt"), "the user's");
}

TEST_F(BadInputTest, OutIsAnUnrelatedFolder) {
  Write("photos/a.jpg", "jpeg");
  const Outcome o = Odori({"run", Write("exp.yaml", "name: x\n").string(), "--no-render", "--out", "photos"});
  ExpectRejected(o, "photos': exists and is not a results directory odori wrote");
  EXPECT_EQ(Read(dir_ / "photos" / "a.jpg"), "jpeg");
}

TEST_F(BadInputTest, OutUnderAFileOrUnderProc) {
  Write("file", "x");
  ExpectRejected(Odori({"run", Write("exp.yaml", "name: x\n").string(), "--no-render", "--out", "file/sub"}),
                 "'file/sub': cannot create its parent directory 'file'");
  ExpectRejected(Odori({"run", Write("exp.yaml", "name: x\n").string(), "--no-render", "--out", "/proc/x"}),
                 "/proc/x");
  ExpectRejected(Odori({"retarget", "builtin:demo", "--out", "file/sub"}), "file/sub: cannot create the output directory");
}

// A short demo run, for the tests that need a real results directory.
std::vector<std::string> ShortRun(const fs::path& config, const std::string& out) {
  return {"run", config.string(), "--quick", "--no-render", "--set", "quick.duration_s=1.5", "--set",
          "refine.levels=0", "--out", out};
}

TEST_F(BadInputTest, APreviousResultsDirectoryIsReplacedWhole) {
  const fs::path config = Write("exp.yaml", "name: short\n");
  Outcome o = Odori(ShortRun(config, "results/short"));
  ASSERT_LE(o.status, 1) << o.err;
  ASSERT_TRUE(fs::is_regular_file(dir_ / "results/short/summary.json"));
  Write("results/short/extra.txt", "from the first run");
  o = Odori(ShortRun(config, "results/short"));
  ASSERT_LE(o.status, 1) << o.err;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "results/short/summary.json"));
  EXPECT_FALSE(fs::exists(dir_ / "results/short/extra.txt"));
  for (const fs::directory_entry& e : fs::directory_iterator(dir_ / "results"))
    EXPECT_THAT(e.path().filename().string(), Not(HasSubstr("short."))) << "left behind: " << e.path();
}

TEST_F(BadInputTest, ConcurrentRunsOfOneOutDoNotInterleave) {
  const fs::path config = Write("exp.yaml", "name: short\n");
  const Child first = Start(ShortRun(config, "results/short"), dir_, dir_ / "first.txt");
  // the first run holds the lock from before its retarget to its commit
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!fs::exists(dir_ / "results/short.lock") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(fs::exists(dir_ / "results/short.lock"));
  const Outcome second = Wait(Start(ShortRun(config, "results/short"), dir_, dir_ / "second.txt"));
  const Outcome first_outcome = Wait(first);
  EXPECT_EQ(second.status, kExitBadInput) << second.err;
  EXPECT_THAT(second.err, HasSubstr("another odori run (pid " + std::to_string(first.pid) + ") is writing it"));
  EXPECT_LE(first_outcome.status, 1) << first_outcome.err;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "results/short/summary.json"));
  EXPECT_FALSE(fs::exists(dir_ / "results/short.lock"));
}

// --- durations, trims and frame times ----------------------------------------

TEST_F(BadInputTest, HugeDurations) {
  ExpectRejected(RunConfig("motion: {duration_s: 1e10}\n"), "exp.yaml:1: motion.duration_s = 1e10 must be in");
  ExpectRejected(RunConfig("quick: {duration_s: 1e10}\n", {"--quick"}), "exp.yaml:1: quick.duration_s = 1e10 must be in");
  ExpectRejected(RunConfig("motion: {trim_start_s: 1e300}\n"), "motion.trim_start_s = 1e300 must be in");
}

TEST_F(BadInputTest, DurationsThatLeaveTooFewSamples) {
  ExpectRejected(RunConfig("motion: {duration_s: 0.001}\n"), "motion.duration_s = 0.001 must be in [0.015");
  Write("clip.bvh", ClipText(60));  // 0.49 s
  ExpectRejected(RunConfig("motion: {source: clip.bvh, trim_start_s: 0.48}\n"),
                 "clip.bvh: the clip lasts 0.49");
  ExpectRejected(RunConfig("motion: {trim_start_s: 9.999}\n"), "builtin:demo: motion.trim_start_s = 9.999");
}

TEST_F(BadInputTest, FrameTimesOutOfRange) {
  for (const char* frame_time : {"1e300", "1e6", "1e7", "1e-300", "2", "0.00001"}) {
    const std::string text = ClipText(20, "Frames: 20", std::string("Frame Time: ") + frame_time);
    Write("clip.bvh", text);
    const long line = 1 + std::count(text.begin(), text.begin() + text.find("Frame Time"), '\n');
    ExpectRejected(RunConfig("motion: {source: clip.bvh}\n"), "clip.bvh:" + std::to_string(line) + ": Frame Time " +
                                                                  frame_time + " s is outside [0.0001, 1] s");
  }
}

TEST_F(BadInputTest, AClipOfOneFrame) {
  Write("clip.bvh", ClipText(1));
  ExpectRejected(RunConfig("motion: {source: clip.bvh}\n"), "the fit needs at least 4");
}

// --- sizes -------------------------------------------------------------------

TEST_F(BadInputTest, DeclaredFrameCountsTheFileCannotHold) {
  // 9 KB declaring a million frames, and 229 KB declaring 20,000 x 9,996 values
  Write("clip.bvh", ClipText(3, "Frames: 1000000", "Frame Time: 0.008333"));
  ExpectRejected(RunConfig("motion: {source: clip.bvh}\n"), "but the file ends after 3 frames");
  std::string wide = "HIERARCHY\nROOT hip\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation "
                     "Xrotation Yrotation\n";
  for (int j = 1; j < 1666; ++j)
    wide += "  JOINT j" + std::to_string(j) + "\n  {\n    OFFSET 0 0 1\n    CHANNELS 6 Xposition Yposition Zposition "
            "Zrotation Xrotation Yrotation\n  }\n";
  wide += "}\nMOTION\nFrames: 20000\nFrame Time: 0.01\n";
  for (int k = 0; k < 9996; ++k) wide += "0 ";
  wide += "\n";
  ASSERT_GT(wide.size(), 200000u);
  Write("wide.bvh", wide);
  ExpectRejected(RunConfig("motion: {source: wide.bvh}\n"), "wide.bvh:");
}

TEST_F(BadInputTest, AHugeSparseClip) {
  const fs::path p = dir_ / "huge.bvh";
  std::ofstream(p) << "HIERARCHY\n";
  fs::resize_file(p, 30ull << 30);  // 30 GB, sparse
  ExpectRejected(RunConfig("motion: {source: huge.bvh}\n"), "huge.bvh:0: the file has 32212254720 bytes, more than the cap");
}

TEST_F(BadInputTest, AHugeConfig) {
  std::string yaml = "fit:\n  hand:\n    intervals_s: [";
  for (int i = 0; i < 300000; ++i) yaml += "[" + std::to_string(i) + ", " + std::to_string(i) + ".5],";
  yaml += "[1e9, 2e9]]\n";
  ExpectRejected(RunConfig(yaml), "exp.yaml: the config is larger than the cap of 1048576 bytes");
}

// --- text --------------------------------------------------------------------

TEST_F(BadInputTest, NonUtf8DescriptionAndClipNames) {
  ExpectRejected(RunConfig("description: \"caf\xe9\"\n"), "exp.yaml:1: the config is not UTF-8 text");
  const std::string latin1_dir = "d\xe9";
  Write(latin1_dir + "/clip.bvh", ClipText(20));
  const fs::path config = Write(latin1_dir + "/exp.yaml", "name: x\nmotion: {source: clip.bvh}\n");
  ExpectRejected(Odori({"run", config.string(), "--no-render", "--out", (dir_ / "out").string()}),
                 "motion.source = clip.bvh must be a path in UTF-8");
  ExpectRejected(Odori({"retarget", (dir_ / latin1_dir / "clip.bvh").string(), "--out", "retargeted"}),
                 "the clip's path is not UTF-8");
  EXPECT_FALSE(fs::exists(dir_ / "retargeted"));
}

TEST_F(BadInputTest, RandomBytesAreNotEchoedRaw) {
  Write("clip.bvh", "HIERARCHY\nROOT \x1b[2J\x1b]0;pwned\x07 x\n{\n\x1b[31m\n");
  const Outcome o = RunConfig("motion: {source: clip.bvh}\n");
  ExpectRejected(o, "clip.bvh:");
  EXPECT_THAT(o.err, HasSubstr("\\x1B"));
}

TEST_F(BadInputTest, CrOnlyLineEnds) {
  std::string text = ClipText(20);
  text.erase(std::remove(text.begin(), text.end(), '\r'), text.end());
  std::replace(text.begin(), text.end(), '\n', '\r');
  Write("clip.bvh", text);
  ExpectRejected(RunConfig("motion: {source: clip.bvh}\n"), "clip.bvh:1: a carriage return without a line feed");
}

TEST_F(BadInputTest, EmptyConfig) {
  ExpectRejected(Odori({"run", Write("empty.yaml", "").string(), "--no-render", "--out", "out"}),
                 "empty.yaml: the config is empty");
  ExpectRejected(Odori({"run", Write("empty.yaml", "# nothing\n").string(), "--no-render", "--out", "out"}),
                 "empty.yaml: the config is empty");
}

// --- files of the wrong kind ---------------------------------------------------

TEST_F(BadInputTest, DirectoriesNamedAsDirectories) {
  fs::create_directories(dir_ / "clip.bvh");
  ExpectRejected(RunConfig("motion: {source: clip.bvh}\n"), "clip.bvh: it is a directory");
  ExpectRejected(Odori({"run", dir_.string(), "--out", "out"}), "cannot read the experiment config (it is a directory)");
  ExpectRejected(Odori({"retarget", (dir_ / "clip.bvh").string(), "--out", "r"}), "clip.bvh:0: cannot read the BVH clip: it is a directory");
  ExpectRejected(Odori({"model-info", dir_.string()}), "cannot load MJCF: it is a directory");
}

TEST_F(BadInputTest, DialectFilesOfTheWrongShape) {
  Write("clip.bvh", ClipText(20));
  const std::string segments =
      "segments: {pelvis: hip, chest: chest, head: head, right_upper_arm: rShldr, right_forearm: rForeArm, "
      "right_hand: rHand, left_upper_arm: lShldr, left_forearm: lForeArm, left_hand: lHand}\n";
  const std::string run = "motion: {source: clip.bvh, dialect_file: dialect.yaml}\n";
  Write("dialect.yaml", segments + "? [a, b]\n: 1\n");
  ExpectRejected(RunConfig(run), "dialect.yaml:2: a key must be a plain name");
  Write("dialect.yaml", segments + "axes: {pelvis: [up, left]}\n");
  ExpectRejected(RunConfig(run), "dialect.yaml:2: axes.pelvis must be a mapping");
  Write("dialect.yaml", segments + "axes:\n  pelvis:\n    ? [up]\n    : +Y\n");
  ExpectRejected(RunConfig(run), "dialect.yaml:4: a key under axes.pelvis. must be a plain name");
  Write("dialect.yaml", "segments:\n  [pelvis]: hip\n");
  ExpectRejected(RunConfig(run), "dialect.yaml:2: a key under segments. must be a plain name");
}

TEST_F(BadInputTest, AModelLackingAJointOdoriNeeds) {
  std::string xml = Read(fs::path(ODORI_SOURCE_DIR) / "models/hrp2_upper.xml");
  for (size_t at = xml.find("HEAD_JOINT1"); at != std::string::npos; at = xml.find("HEAD_JOINT1", at))
    xml.replace(at, 11, "HEAD_JOINTX");
  Write("robot.xml", xml);
  ExpectRejected(RunConfig("model: robot.xml\n"), "robot.xml: lacks the joint(s) HEAD_JOINT1");
  ExpectRejected(Odori({"retarget", "builtin:demo", "--model", (dir_ / "robot.xml").string(), "--out", "r"}),
                 "robot.xml: lacks the joint(s) HEAD_JOINT1");
}

TEST_F(BadInputTest, AClipLackingArmSegmentsNamesALine) {
  std::string text = ClipText(20);
  text.replace(text.find("rForeArm"), 8, "rElbowXY");
  Write("missing_arm_segments.bvh", text);
  const long shoulder_line = 1 + std::count(text.begin(), text.begin() + text.find("rShldr"), '\n');
  ExpectRejected(RunConfig("motion: {source: missing_arm_segments.bvh}\n"),
                 "missing_arm_segments.bvh:" + std::to_string(shoulder_line) + ": lacks the right forearm segment");
}

// The classes odori already rejected before issue 15 keep their promises through the binary.
TEST_F(BadInputTest, HeldOverClasses) {
  Write("empty.bvh", "");
  ExpectRejected(RunConfig("motion: {source: empty.bvh}\n"), "empty.bvh:1: empty file");
  Write("binary.bvh", std::string("HIER\0ARCHY", 10));
  ExpectRejected(RunConfig("motion: {source: binary.bvh}\n"), "binary.bvh:1: binary file");
  std::string nan = ClipText(3);
  nan.replace(nan.rfind(' ') + 1, 0, "nan ");
  Write("nan.bvh", nan);
  ExpectRejected(RunConfig("motion: {source: nan.bvh}\n"), "nan.bvh:");
  ExpectRejected(RunConfig("fit: {limits: {velocity: {scale: -1}}}\n"), "fit.limits.velocity.scale = -1");
  ExpectRejected(RunConfig("name: x\n", {"--set", "fit.knot_period_s=abc"}), "--set fit.knot_period_s=abc");
}

}  // namespace
}  // namespace odori
