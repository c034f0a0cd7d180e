// Joint trajectories as CSV: header `time_s,<joint names...>`, then one row
// per sample: the time [s] and each angle [rad], written with %.17g so that
// reading gives back exactly the same doubles.
#pragma once

#include <istream>
#include <ostream>
#include <string>

#include "motion/joint_trajectory.h"

namespace odori {

// Writes the header and one row per sample (time = trajectory.time(k)).
void WriteTrajectoryCsv(const JointTrajectory& trajectory, std::ostream& out);

// Reads a CSV written by WriteTrajectoryCsv (or any with the same layout):
// t0_s = the first time; rate_hz = (rows - 1) / (last - first time), snapped
// to a whole micro-hertz when within 1e-9 relative (200 Hz comes back as
// 200); one row gives kControlRateHz. The angles are exact.
// @throws MotionInputError "<origin>:<line>: ..." on a missing or bad header,
// a row with the wrong number of fields, a non-numeric or non-finite value,
// times that are not increasing uniformly (1e-6 s tolerance), or no rows.
JointTrajectory ParseTrajectoryCsv(std::istream& in, const std::string& origin);

// Opens `path` and parses it. @throws MotionInputError also when unreadable.
JointTrajectory ReadTrajectoryCsv(const std::string& path);

}  // namespace odori
