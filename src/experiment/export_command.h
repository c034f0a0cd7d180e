// RunExportCommand: `odori export RESULTS_DIR --format hrpsys|csv --out DIR`
// (issue #16): a finished, certified run as files a real robot's software
// plays (hrpsys-base SequencePlayer patterns) or as a whole-body CSV.
//
// What is written into DIR (created on demand; nothing else in it is touched),
// with <name> the run's `name` from summary.json:
//  - hrpsys: <name>.pos, hrpsys-base SequencePlayer::loadPattern(<DIR>/<name>,
//    tm) format (hrpsys_pattern.h): one line per 5 ms control step, time [s]
//    then every joint of the whole-body order [rad]. No other pattern file:
//    seqplay::loadPattern (rtc/SequencePlayer/seqplay.cpp) loads each of
//    .zmp, .gsens, .hip/.waist, .torque, .wrenches, .optionaldata only if it
//    exists, and without them the player keeps the ZMP, base position and
//    base attitude references it took from the robot when the pattern started
//    (SequencePlayer::setInitialState: zmpRefInit, basePosInit, baseRpyInit),
//    which is what a fixed-waist upper-body motion needs: the robot keeps
//    standing where it stands. A constant .waist/.zmp would instead drive
//    those references to absolute values odori cannot know. Exception: with
//    the SequencePlayer configuration `fixedLink` set, loadPattern requires a
//    <name>.waist and plays nothing without it; odori does not support that
//    mode (not written).
//  - csv: <name>.wholebody.csv, header `time_s,<joint>...` (whole-body order),
//    one row per 5 ms step, the format of reference.csv (csv_table.h).
//  - with --force on a run that does not pass certified: also
//    <name>.NOT_CERTIFIED.txt listing the reasons. Neither format can carry the
//    warning itself: the .pos reader hangs on a non-number (hrpsys_pattern.h)
//    and odori's CSV reader allows no comment line.
// The samples: t_k = t_first + k / 200 Hz for k = 0..N, t_first and t_N the
// first and last time of the run's reference.csv (which is 200 Hz, so the
// times are bit-identical to it), each joint of spline.json evaluated from the
// spline, every other joint of the order holding its pose. Files are written
// under a temporary name and renamed, so a player never sees half a file.
#pragma once

#include <string>
#include <vector>


namespace odori {

inline constexpr double kExportRateHz = 200.0;  // hrpsys control rate of HRP-2: 5 ms steps [Hz]
inline constexpr char kPosSuffix[] = ".pos";
inline constexpr char kWholeBodyCsvSuffix[] = ".wholebody.csv";
inline constexpr char kNotCertifiedSuffix[] = ".NOT_CERTIFIED.txt";

struct ExportCommandOptions {
  std::string results_dir;  // a finished `odori run` results directory
  std::string format;       // "hrpsys" or "csv" (the CLI checks the name)
  std::string out_dir;      // created on demand
  bool force = false;       // --force: export a failing run, marked as such
  std::string joint_order;  // joint-order YAML; empty = DefaultJointOrderPath() (joint_order.h)
};

struct ExportOutcome {
  bool exported = false;             // false: refused (exit 1), see reasons
  bool forced = false;               // exported although the run fails
  std::vector<std::string> reasons;  // why the run fails (verdict reasons, uncertified limits)
  std::vector<std::string> files;    // paths written
};

// Reads RESULTS_DIR/summary.json, spline.json and reference.csv and the joint
// order, and writes the files above. A run that does not pass with every
// limit certified (summary.json: verdict "pass", certificate.all_met true,
// certificate.violations empty) is refused, writing nothing, unless
// options.force. Bad input wins over a refusal.
// @throws ConfigError naming the file and the rule for an unknown format, a
// missing or malformed results directory (summary.json, spline.json,
// reference.csv), a bad joint-order YAML or a spline joint the order lacks;
// OutputDirError when out_dir exists and is not a directory or a file cannot
// be written there.
ExportOutcome RunExportCommand(const ExportCommandOptions& options);

}  // namespace odori
