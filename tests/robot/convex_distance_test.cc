// ConvexDistance against brute force: the distance from densely sampled
// surface points of one shape to the other shape (closed-form point
// distances), for every pair of primitive types at random poses.
#include "robot/convex_distance.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace odori {
namespace {

using Eigen::Vector3d;

// Signed distance from world point p to shape s (closed form).
double PointDistance(const Vector3d& p, const ConvexShape& s) {
  const Vector3d l = s.rotation.transpose() * (p - s.center);
  switch (s.type) {
    case ConvexType::kSphere: return l.norm() - s.size[0];
    case ConvexType::kCapsule: {
      const Vector3d c(0, 0, std::clamp(l.z(), -s.size[1], s.size[1]));
      return (l - c).norm() - s.size[0];
    }
    case ConvexType::kBox: {
      const Vector3d q = l.cwiseAbs() - s.size;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case ConvexType::kCylinder: {
      const double radial = std::hypot(l.x(), l.y()) - s.size[0], axial = std::abs(l.z()) - s.size[1];
      return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0)) + std::min(std::max(radial, axial), 0.0);
    }
  }
  return 0.0;
}

// Points on the surface of s, about `step` apart [m].
std::vector<Vector3d> SurfacePoints(const ConvexShape& s, double step) {
  std::vector<Vector3d> local;
  const double r = s.size[0];
  auto ring = [&](double radius, double z, const Vector3d& offset) {
    const int n = std::max(8, static_cast<int>(2 * M_PI * radius / step));
    for (int i = 0; i < n; ++i)
      local.push_back(offset + Vector3d(radius * std::cos(2 * M_PI * i / n), radius * std::sin(2 * M_PI * i / n), z));
  };
  auto sphere = [&](const Vector3d& c) {
    const int n = std::max(8, static_cast<int>(M_PI * r / step));
    for (int i = 0; i <= n; ++i) {
      const double phi = M_PI * i / n;
      ring(r * std::sin(phi), r * std::cos(phi), c);
    }
  };
  switch (s.type) {
    case ConvexType::kSphere: sphere(Vector3d::Zero()); break;
    case ConvexType::kCapsule:
      sphere(Vector3d(0, 0, s.size[1]));
      sphere(Vector3d(0, 0, -s.size[1]));
      for (double z = -s.size[1]; z <= s.size[1]; z += step) ring(r, z, Vector3d::Zero());
      break;
    case ConvexType::kCylinder:
      for (double z = -s.size[1]; z <= s.size[1] + 1e-12; z += step) ring(r, z, Vector3d::Zero());
      for (double rr = 0; rr <= r + 1e-12; rr += step) {
        ring(rr, s.size[1], Vector3d::Zero());
        ring(rr, -s.size[1], Vector3d::Zero());
      }
      break;
    case ConvexType::kBox:
      for (int axis = 0; axis < 3; ++axis)
        for (double side : {-1.0, 1.0}) {
          const int u = (axis + 1) % 3, v = (axis + 2) % 3;
          for (double a = -s.size[u]; a <= s.size[u] + 1e-12; a += step)
            for (double b = -s.size[v]; b <= s.size[v] + 1e-12; b += step) {
              Vector3d p;
              p[axis] = side * s.size[axis];
              p[u] = a;
              p[v] = b;
              local.push_back(p);
            }
        }
      break;
  }
  std::vector<Vector3d> world;
  for (const Vector3d& p : local) world.push_back(s.center + s.rotation * p);
  return world;
}

ConvexShape RandomShape(ConvexType type, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), size(0.02, 0.08);
  ConvexShape s;
  s.type = type;
  s.size = Vector3d(size(rng), size(rng), size(rng));
  Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
  s.rotation = q.normalized().toRotationMatrix();
  return s;
}

TEST(ConvexDistanceTest, MatchesBruteForceForEveryTypePair) {
  const ConvexType types[] = {ConvexType::kSphere, ConvexType::kCapsule, ConvexType::kBox, ConvexType::kCylinder};
  std::mt19937 rng(5);
  constexpr double kStep = 0.001;  // sampling step: brute force is within ~step^2/r of the truth
  for (ConvexType ta : types) {
    for (ConvexType tb : types) {
      int checked = 0;
      for (int trial = 0; trial < 40 && checked < 6; ++trial) {
        ConvexShape a = RandomShape(ta, rng), b = RandomShape(tb, rng);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        b.center = Vector3d(u(rng), u(rng), u(rng)).normalized() * 0.15;
        const ConvexDistanceResult r = ConvexDistance(a, b);
        double brute = std::numeric_limits<double>::infinity();
        for (const Vector3d& p : SurfacePoints(a, kStep)) brute = std::min(brute, PointDistance(p, b));
        if (!(brute > 0.0 && brute < 0.06)) continue;  // separated and near, as in the fit
        ++checked;
        ASSERT_TRUE(r.separated);
        // sampled points are on the surface, so brute force is never below the truth
        EXPECT_GE(brute, r.distance - 1e-9);
        EXPECT_LE(brute - r.distance, 5e-4) << static_cast<int>(ta) << "-" << static_cast<int>(tb);
        // the witness points lie on the surfaces, d apart
        EXPECT_NEAR(PointDistance(r.point1, a), 0.0, 1e-7);
        EXPECT_NEAR(PointDistance(r.point2, b), 0.0, 1e-7);
        EXPECT_NEAR((r.point2 - r.point1).norm(), r.distance, 1e-7);
      }
      EXPECT_GE(checked, 3) << static_cast<int>(ta) << "-" << static_cast<int>(tb);
    }
  }
}

TEST(ConvexDistanceTest, RoundShapesAreSignedAndOverlappingCoresAreFlagged) {
  ConvexShape a, b;
  a.type = b.type = ConvexType::kSphere;
  a.size[0] = b.size[0] = 0.05;
  b.center = Vector3d(0.08, 0, 0);
  ConvexDistanceResult r = ConvexDistance(a, b);
  ASSERT_TRUE(r.separated);
  EXPECT_NEAR(r.distance, -0.02, 1e-12);
  b.center.setZero();
  EXPECT_FALSE(ConvexDistance(a, b).separated);
  ConvexShape box1, box2;
  box1.type = box2.type = ConvexType::kBox;
  box1.size = box2.size = Vector3d(0.1, 0.1, 0.1);
  box2.center = Vector3d(0.15, 0.02, 0);
  EXPECT_FALSE(ConvexDistance(box1, box2).separated);
}

}  // namespace
}  // namespace odori
