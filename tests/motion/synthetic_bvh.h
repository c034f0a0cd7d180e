// Test helper: a BVH with CMU joint names written from known HRP-2 joint
// angles. Its hierarchy is the HRP-2 chain (PARAMETERS.md origins, arms of
// 0.25 + 0.25 m) in BVH axes (X = robot y, Y = robot z, Z = robot x), with
// channel orders chosen so each BVH joint's rotation is exactly the HRP-2
// joints' product: shoulder Xrotation Zrotation Yrotation = Ry(q0) Rx(q1) Rz(q2).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace odori::testing {

inline std::string Fmt(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

// frames: rows of 18 angles in Hrp2JointNames() order [rad]; root_rotation_deg:
// the whole body's Zrotation Yrotation Xrotation [deg] (any facing).
inline std::string SyntheticHrp2Bvh(const std::vector<Eigen::VectorXd>& frames, double frame_time_s,
                                    const Eigen::Vector3d& root_rotation_deg) {
  const char* kRootChannels = "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n";
  std::string s = "HIERARCHY\nROOT hip\n{\nOFFSET 0 0 0\n";
  s += kRootChannels;
  s +=
      "JOINT abdomen\n{\nOFFSET 0 0.35 0.03\nCHANNELS 3 Yrotation Xrotation Zrotation\n";  // chest yaw, pitch
  s += "JOINT chest\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
  s +=
      "JOINT neck\n{\nOFFSET 0 0.2973 -0.007\nCHANNELS 3 Yrotation Xrotation Zrotation\n";  // neck yaw, pitch
  s += "JOINT head\n{\nOFFSET 0 0.05 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 0.1 "
       "0\n}\n}\n}\n";
  for (const char* side : {"r", "l"}) {
    const double y = std::string(side) == "r" ? -0.28 : 0.28;
    s += std::string("JOINT ") + side + "Collar\n{\nOFFSET " + Fmt(y / 2) +
         " 0.181 0.008\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    s += std::string("JOINT ") + side + "Shldr\n{\nOFFSET " + Fmt(y / 2) +
         " 0 0\nCHANNELS 3 Xrotation Zrotation Yrotation\n";
    s += std::string("JOINT ") + side +
         "ForeArm\n{\nOFFSET 0 -0.25 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    s += std::string("JOINT ") + side +
         "Hand\n{\nOFFSET 0 -0.25 0\nCHANNELS 3 Yrotation Xrotation Zrotation\n";
    s += "End Site\n{\nOFFSET 0 -0.1 0\n}\n}\n}\n}\n}\n";
  }
  s += "}\n}\n}\nMOTION\nFrames: " + std::to_string(frames.size()) + "\nFrame Time: " + Fmt(frame_time_s) +
       "\n";
  const double deg = 180.0 / M_PI;
  for (const Eigen::VectorXd& q : frames) {
    std::vector<double> row = {
        0.1, 0.9, 0.2, root_rotation_deg[0], root_rotation_deg[1], root_rotation_deg[2]};
    for (double v : {q[0], q[1], 0.0, 0.0, 0.0, 0.0, q[2], q[3], 0.0, 0.0, 0.0, 0.0}) row.push_back(v * deg);
    for (int arm : {4, 11}) {
      for (double v : {0.0, 0.0, 0.0,                       // collar
                       q[arm + 0], q[arm + 1], q[arm + 2],  // shoulder: X Z Y = robot y x z
                       0.0, q[arm + 3], 0.0,                // elbow: robot y = BVH X
                       q[arm + 4], q[arm + 5], 0.0})        // wrist: robot z, y = BVH Y, X
        row.push_back(v * deg);
    }
    for (size_t i = 0; i < row.size(); ++i) s += (i ? " " : "") + Fmt(row[i]);
    s += "\n";
  }
  return s;
}

}  // namespace odori::testing
