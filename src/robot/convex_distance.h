// ConvexDistance: the exact distance between two of MuJoCo's primitive geoms
// (sphere, capsule, box, cylinder) by GJK (Gilbert, Johnson and Keerthi
// 1988) on their support functions, with the witness points.
//
// Why not mj_collision's distance: MuJoCo 2.2.2's box-box reports half the
// gap for a corner facing a face (a box turned 45 deg at a 12 mm gap comes
// back as 6 mm; robot/self_collision_test.cc), and cylinders go through MPR,
// whose depth is not a distance. Spheres and capsules are run as their core
// point or segment and the radii subtracted, so their distance is exact and
// signed as long as the cores do not overlap; where they do, the depth comes
// from separating axes, with witness points, so the gradient n.(v2 - v1) is
// that of the depth (the envelope theorem at the best axis).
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
  // true: the cores are apart and `distance` is exact (negative when round
  // shapes overlap); false: the cores overlap and `distance` is minus the
  // penetration depth by separating axes (the largest separation over face
  // normals, edge cross products, the centres' line and GJK's last
  // direction, polished on the sphere of directions for round sides; exact
  // for two boxes, at most the true depth deeper otherwise).
  bool separated = false;
  double distance = 0.0;           // signed surface distance [m]
  Eigen::Vector3d point1, point2;  // witness points on the two surfaces (world)
  Eigen::Vector3d normal;          // unit, from shape a towards shape b
  // where to take each body's velocity so that d distance = normal . (v_b -
  // v_a): the witnesses when separated; for a depth, one point (see .cc)
  Eigen::Vector3d jacobian_point1, jacobian_point2;
  int iterations = 0;
};

ConvexDistanceResult ConvexDistance(const ConvexShape& a, const ConvexShape& b);

}  // namespace odori
