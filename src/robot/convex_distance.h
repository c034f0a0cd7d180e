// ConvexDistance: the exact distance between two of MuJoCo's primitive geoms
// (sphere, capsule, box, cylinder) by GJK (Gilbert, Johnson and Keerthi
// 1988) on their support functions, with the witness points.
//
// Why not mj_collision's distance: MuJoCo 2.2.2's box-box reports half the
// gap for a corner facing a face (a box turned 45 deg at a 12 mm gap comes
// back as 6 mm; robot/self_collision_test.cc), and cylinders go through MPR,
// whose depth is not a distance. Spheres and capsules are run as their core
// point or segment and the radii subtracted, so their distance is exact and
// signed as long as the cores do not overlap.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace odori {

enum class ConvexType { kSphere, kCapsule, kBox, kCylinder };

struct ConvexShape {
  ConvexType type = ConvexType::kSphere;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // local to world
  // MuJoCo's geom_size: sphere {r}; capsule, cylinder {r, half length}; box {half sizes}
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

struct ConvexDistanceResult {
  // false when the cores overlap (the shapes then penetrate: distance <= -radii)
  bool separated = false;
  double distance = 0.0;       // signed surface distance when separated [m]
  Eigen::Vector3d point1, point2;  // witness points on the two surfaces (world)
  int iterations = 0;
};

ConvexDistanceResult ConvexDistance(const ConvexShape& a, const ConvexShape& b);

}  // namespace odori
