// HrpsysPosText: the joint-angle pattern file `<basename>.pos` that
// hrpsys-base's SequencePlayer plays with loadPattern(basename, tm).
//
// Format (hrpsys-base, rtc/SequencePlayer/interpolator.cpp,
// interpolator::load, called by seqplay::loadPattern in seqplay.cpp for
// `<basename>.pos`): whitespace-separated numbers read with `operator>>`, one
// line per key frame:
//   t q_0 q_1 ... q_{n-1}
// t [s], then exactly numJoints() angles [rad] of the robot model the player
// loaded, in that model's joint order. The player moves from the current pose
// to the first line in `tm` seconds and then from line to line in the time
// differences t_{k+1} - t_k, so times only need to increase.
//
// The reader has no comments, no header and no field count per line: a line
// that is not a number makes `operator>>` fail without reaching end of file,
// and its `while (!eof())` loop never ends. Hence only numbers are written
// here, and notes go to a separate file (export_command.h).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace odori {

// Joint angles at sample times, columns in the robot's whole-body order.
struct WholeBodySamples {
  std::vector<double> time_s;            // strictly increasing [s]
  std::vector<std::string> joint_names;  // column names, whole-body order
  Eigen::MatrixXd angles;                // time_s.size() x joint_names.size() [rad]
};

// The .pos text: one line per sample, "t q_0 ... q_{n-1}\n", single spaces,
// every number as its shortest round-trip decimal (FormatNumber), so a read
// gives back the same doubles and equal input gives equal bytes.
// @pre angles is time_s.size() x joint_names.size(), at least one joint,
// times finite and strictly increasing, every angle finite. Throws
// std::invalid_argument naming the sample and joint otherwise (a "nan" in
// the file would hang the reader, see above).
std::string HrpsysPosText(const WholeBodySamples& samples);

}  // namespace odori
