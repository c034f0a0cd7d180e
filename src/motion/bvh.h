// BVH motion capture files: HIERARCHY (ROOT / JOINT / End Site, OFFSET,
// CHANNELS in any order) and MOTION (Frames, Frame Time, one frame of values
// per row; a row may wrap over several lines but a frame ends at a line end).
// The parser knows no skeleton dialect: names, units and rest poses are kept
// as written. Bad input throws MotionInputError("<file>:<line>: <rule>").
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "motion/motion_error.h"

namespace odori {

// Hard caps on what a file may declare; larger files are rejected with a
// message that names the cap, so a corrupt header cannot exhaust memory.
inline constexpr int kBvhMaxFrames = 1000000;
inline constexpr int kBvhMaxJoints = 10000;
inline constexpr int kBvhMaxChannels = 10000;
inline constexpr long long kBvhMaxValues = 200000000;  // frames x channels
// A BVH file is read whole: 64 MiB is about 17 min of a 120 Hz CMU clip
// (30x the longest shared clip). The parser holds the text and the values,
// which a frame count checked against the text left bounds to 4x the text.
inline constexpr long long kBvhMaxFileBytes = 64LL << 20;
// OFFSETs and channel values are at most 1e6 in magnitude (1 km in mm,
// 2778 turns in degrees).
inline constexpr double kBvhMaxMagnitude = 1e6;
// Frame Time range [s]: 10 kHz to 1 Hz, every capture system there is.
inline constexpr double kBvhMinFrameTime = 1e-4;
inline constexpr double kBvhMaxFrameTime = 1.0;

enum class BvhChannel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

// "Xposition" ... "Zrotation"; BvhChannelName is the inverse.
const char* BvhChannelName(BvhChannel channel);

struct BvhJoint {
  std::string name;
  int parent = -1;                                   // index into BvhClip::joints, -1 for a root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // in the parent frame [file units]
  std::vector<BvhChannel> channels;                  // in file order (0..6, no repeats)
  int first_channel = 0;                             // column of channels[0] in BvhClip::motion
  bool has_end_site = false;
  Eigen::Vector3d end_site = Eigen::Vector3d::Zero();  // End Site offset [file units]
  int line = 0;                                        // source line of ROOT/JOINT
};

struct BvhClip {
  std::string origin;            // file name (or the origin given to ParseBvhString)
  std::vector<BvhJoint> joints;  // depth-first file order: a parent precedes its children
  int num_channels = 0;          // total channels = columns of motion
  double frame_time_s = 0.0;     // [s], > 0
  Eigen::MatrixXd motion;        // num_frames x num_channels, values as written
                                 // (positions in file units, rotations in degrees)

  int num_frames() const { return static_cast<int>(motion.rows()); }
  double rate_hz() const { return 1.0 / frame_time_s; }
  // Index of the joint called `name`, or -1.
  int JointIndex(const std::string& name) const;
};

// Parses BVH text; `origin` names it in error messages.
// @throws MotionInputError on empty or binary text, a truncated hierarchy or
// motion section, unbalanced braces, unknown channel names, duplicate joint
// names or names that are not UTF-8, a non-numeric, NaN or infinite value, a
// Frame Time outside [kBvhMinFrameTime, kBvhMaxFrameTime], zero frames, a clip
// longer than kMaxMotionSeconds, a row with too few or too many values, a frame
// count that disagrees with the rows or that the text left cannot hold, CR-only
// line ends, or more than the kBvhMax* caps.
BvhClip ParseBvhString(const std::string& text, const std::string& origin);

// Reads and parses a BVH file. @throws MotionInputError (also for a file that
// cannot be read, a directory, or a file larger than kBvhMaxFileBytes).
BvhClip ParseBvhFile(const std::string& path);

}  // namespace odori
