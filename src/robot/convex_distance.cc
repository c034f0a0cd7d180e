#include "robot/convex_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace odori {
namespace {

using Eigen::Vector3d;

constexpr int kMaxIterations = 100;
constexpr double kRelativeTolerance = 1e-12;  // GJK stops when |v|^2 - v.w <= this x |v|^2 (+ kAbsolute)
constexpr double kAbsoluteTolerance = 1e-16;  // [m^2]
constexpr double kOverlap = 1e-20;            // |v|^2 below this: the cores touch [m^2]

// The radius swept around the core (sphere: a point, capsule: a segment).
double Radius(const ConvexShape& s) {
  return s.type == ConvexType::kSphere || s.type == ConvexType::kCapsule ? s.size[0] : 0.0;
}

double Sign(double x) { return x < 0.0 ? -1.0 : 1.0; }

// Support point of the core of `s` in world direction d.
Vector3d Support(const ConvexShape& s, const Vector3d& d) {
  const Vector3d local = s.rotation.transpose() * d;
  Vector3d p = Vector3d::Zero();
  switch (s.type) {
    case ConvexType::kSphere: break;
    case ConvexType::kCapsule: p.z() = Sign(local.z()) * s.size[1]; break;
    case ConvexType::kBox:
      for (int k = 0; k < 3; ++k) p[k] = Sign(local[k]) * s.size[k];
      break;
    case ConvexType::kCylinder: {
      const double radial = std::hypot(local.x(), local.y());
      if (radial > 0.0) {
        p.x() = s.size[0] * local.x() / radial;
        p.y() = s.size[0] * local.y() / radial;
      }
      p.z() = Sign(local.z()) * s.size[1];
      break;
    }
  }
  return s.center + s.rotation * p;
}

// A vertex of the Minkowski difference A - B and the points it came from.
struct Vertex {
  Vector3d w, a, b;
};

struct Simplex {
  std::array<Vertex, 4> v;
  int n = 0;
};

// Keeps the vertices of `s` with weight > 0 and returns sum lambda_i w_i
// (the closest point of their hull to the origin); *a, *b the witnesses.
Vector3d Reduce(Simplex* s, const std::array<double, 4>& lambda, Vector3d* a, Vector3d* b) {
  Simplex kept;
  Vector3d v = Vector3d::Zero();
  a->setZero();
  b->setZero();
  for (int i = 0; i < s->n; ++i) {
    if (!(lambda[i] > 0.0)) continue;
    v += lambda[i] * s->v[i].w;
    *a += lambda[i] * s->v[i].a;
    *b += lambda[i] * s->v[i].b;
    kept.v[kept.n++] = s->v[i];
  }
  *s = kept;
  return v;
}

// Barycentric weights of the point of triangle (p, q, r) closest to the
// origin (Ericson, Real-Time Collision Detection, 5.1.5).
std::array<double, 3> TriangleWeights(const Vector3d& p, const Vector3d& q, const Vector3d& r) {
  const Vector3d ab = q - p, ac = r - p;
  const double d1 = ab.dot(-p), d2 = ac.dot(-p);
  if (d1 <= 0.0 && d2 <= 0.0) return {1, 0, 0};
  const double d3 = ab.dot(-q), d4 = ac.dot(-q);
  if (d3 >= 0.0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double t = d1 / (d1 - d3);
    return {1 - t, t, 0};
  }
  const double d5 = ab.dot(-r), d6 = ac.dot(-r);
  if (d6 >= 0.0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double t = d2 / (d2 - d6);
    return {1 - t, 0, t};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - t, t};
  }
  const double denom = 1.0 / (va + vb + vc);
  return {1 - (vb + vc) * denom, vb * denom, vc * denom};
}

// The closest point of the simplex to the origin, the simplex reduced to
// the vertices that span it; returns false when the origin is inside the
// tetrahedron (the cores overlap).
bool ClosestOnSimplex(Simplex* s, Vector3d* v, Vector3d* a, Vector3d* b) {
  std::array<double, 4> lambda = {1, 0, 0, 0};
  if (s->n == 2) {
    const Vector3d p = s->v[0].w, d = s->v[1].w - p;
    const double dd = d.squaredNorm();
    const double t = dd > 0.0 ? std::clamp(-p.dot(d) / dd, 0.0, 1.0) : 0.0;
    lambda = {1 - t, t, 0, 0};
  } else if (s->n == 3) {
    const auto l = TriangleWeights(s->v[0].w, s->v[1].w, s->v[2].w);
    lambda = {l[0], l[1], l[2], 0};
  } else if (s->n == 4) {
    // the faces the origin is outside of; the closest of their closest points
    static constexpr int kFaces[4][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 3, 2, 0}};
    double best = std::numeric_limits<double>::infinity();
    bool outside_any = false;
    for (const auto& f : kFaces) {
      const Vector3d& p = s->v[f[0]].w;
      const Vector3d n = (s->v[f[1]].w - p).cross(s->v[f[2]].w - p);
      const double side_origin = n.dot(-p), side_other = n.dot(s->v[f[3]].w - p);
      if (side_origin * side_other > 0.0) continue;  // same side as the fourth vertex
      outside_any = true;
      const auto l = TriangleWeights(p, s->v[f[1]].w, s->v[f[2]].w);
      const Vector3d c = l[0] * p + l[1] * s->v[f[1]].w + l[2] * s->v[f[2]].w;
      if (c.squaredNorm() < best) {
        best = c.squaredNorm();
        lambda = {0, 0, 0, 0};
        lambda[f[0]] = l[0];
        lambda[f[1]] = l[1];
        lambda[f[2]] = l[2];
      }
    }
    if (!outside_any) return false;
  }
  *v = Reduce(s, lambda, a, b);
  return true;
}

// True when the four vertices span (numerically) no volume.
bool Degenerate(const Simplex& s) {
  const Vector3d e1 = s.v[1].w - s.v[0].w, e2 = s.v[2].w - s.v[0].w, e3 = s.v[3].w - s.v[0].w;
  const double scale = e1.norm() * e2.norm() * e3.norm();
  return std::abs(e1.cross(e2).dot(e3)) <= 1e-9 * scale;
}

// Support point of the whole shape (core plus radius) in unit direction n.
Vector3d SupportFull(const ConvexShape& s, const Vector3d& n) { return Support(s, n) + Radius(s) * n; }

// Separation of A and B along unit n (from A to B): min over B of n.b minus
// max over A of n.a; the witnesses are the two support points.
double Separation(const ConvexShape& a, const ConvexShape& b, const Vector3d& n, Vector3d* qa, Vector3d* qb) {
  *qa = SupportFull(a, n);
  *qb = SupportFull(b, -n);
  return n.dot(*qb - *qa);
}

// Directions a separating axis of two overlapping primitives can take: face
// normals, cross products of edge (and axis) directions, the centres' line,
// the radial directions of round sides and the hint (GJK's last direction).
struct Axis {
  Vector3d n;
  int owner;  // 0: a face of a, 1: of b, 2: neither
};
std::vector<Axis> CandidateAxes(const ConvexShape& a, const ConvexShape& b, const Vector3d& hint) {
  std::vector<Vector3d> faces_a, faces_b, edges_a, edges_b;
  auto add = [](const ConvexShape& s, const ConvexShape& other, std::vector<Vector3d>* faces, std::vector<Vector3d>* edges) {
    const Vector3d axis = s.rotation.col(2);
    switch (s.type) {
      case ConvexType::kBox:
        for (int k = 0; k < 3; ++k) {
          faces->push_back(s.rotation.col(k));
          edges->push_back(s.rotation.col(k));
        }
        break;
      case ConvexType::kCylinder:
      case ConvexType::kCapsule: {
        if (s.type == ConvexType::kCylinder) faces->push_back(axis);
        edges->push_back(axis);
        Vector3d radial = other.center - s.center;
        radial -= radial.dot(axis) * axis;
        if (radial.norm() > 1e-9) faces->push_back(radial.normalized());
        break;
      }
      case ConvexType::kSphere: break;
    }
  };
  add(a, b, &faces_a, &edges_a);
  add(b, a, &faces_b, &edges_b);
  std::vector<Axis> axes;
  for (const Vector3d& f : faces_a) axes.push_back({f, 0});
  for (const Vector3d& f : faces_b) axes.push_back({f, 1});
  for (const Vector3d& ea : edges_a)
    for (const Vector3d& eb : edges_b) {
      const Vector3d c = ea.cross(eb);
      if (c.norm() > 1e-6) axes.push_back({c.normalized(), 2});
    }
  const Vector3d between = b.center - a.center;
  if (between.norm() > 1e-9) axes.push_back({between.normalized(), 2});
  if (hint.norm() > 1e-9) axes.push_back({hint.normalized(), 2});
  return axes;
}

// Signed distance of overlapping shapes: the largest separation over the
// candidate axes (SAT; exact for two boxes), polished by a pattern search on
// the sphere of directions for round sides. Negative: the penetration depth.
void Penetration(const ConvexShape& a, const ConvexShape& b, const Vector3d& hint, ConvexDistanceResult* out) {
  double best = -std::numeric_limits<double>::infinity();
  Vector3d n_best = Vector3d::UnitX(), qa, qb;
  int owner = 2;
  for (const Axis& axis : CandidateAxes(a, b, hint))
    for (double sign : {1.0, -1.0}) {
      const double sep = Separation(a, b, sign * axis.n, &qa, &qb);
      if (sep > best) {
        best = sep;
        n_best = sign * axis.n;
        owner = axis.owner;
      }
    }
  // pattern search: tilt the axis about two perpendiculars, halving the step
  const bool round = a.type != ConvexType::kBox || b.type != ConvexType::kBox;
  for (double step = round ? 0.1 : 0.0; step > 1e-6; step *= 0.5) {
    bool improved = true;
    while (improved) {
      improved = false;
      const Vector3d t1 = n_best.unitOrthogonal(), t2 = n_best.cross(t1);
      const Vector3d tilts[4] = {t1, -t1, t2, -t2};
      for (const Vector3d& t : tilts) {
        const Vector3d n = (n_best + step * t).normalized();
        const double sep = Separation(a, b, n, &qa, &qb);
        if (sep > best + 1e-15) {
          best = sep;
          n_best = n;
          owner = 2;
          improved = true;
        }
      }
    }
  }
  out->distance = Separation(a, b, n_best, &out->point1, &out->point2);
  out->normal = n_best;
  // The depth's first-order change: the axis turns with the body whose face
  // it is, so both bodies' velocities are taken at the other body's support
  // point (then n x (p2 - p1) terms cancel); between two edges or on a
  // round side, at the midpoint.
  const Vector3d at = owner == 0 ? out->point2 : owner == 1 ? out->point1 : 0.5 * (out->point1 + out->point2);
  out->jacobian_point1 = out->jacobian_point2 = at;
}

}  // namespace

ConvexDistanceResult ConvexDistance(const ConvexShape& shape_a, const ConvexShape& shape_b) {
  ConvexDistanceResult out;
  // start from the support vertex along the centres' line
  Vector3d d = shape_b.center - shape_a.center;
  if (d.squaredNorm() < kOverlap) d = Vector3d::UnitX();
  Simplex s;
  s.v[0] = {Vector3d::Zero(), Support(shape_a, d), Support(shape_b, -d)};
  s.v[0].w = s.v[0].a - s.v[0].b;
  s.n = 1;
  Vector3d v = s.v[0].w, a = s.v[0].a, b = s.v[0].b;
  if (v.squaredNorm() < kOverlap) {
    Penetration(shape_a, shape_b, Vector3d::Zero(), &out);
    return out;
  }
  for (out.iterations = 1; out.iterations < kMaxIterations; ++out.iterations) {
    Vertex p;
    p.a = Support(shape_a, -v);
    p.b = Support(shape_b, v);
    p.w = p.a - p.b;
    const double vv = v.squaredNorm();
    if (vv - v.dot(p.w) <= kRelativeTolerance * vv + kAbsoluteTolerance) break;  // converged
    bool repeated = false;
    for (int i = 0; i < s.n; ++i) repeated |= s.v[i].w == p.w;
    if (repeated) break;
    const Simplex held = s;
    const Vector3d held_v = v, held_a = a, held_b = b;
    s.v[s.n++] = p;
    if (s.n == 4 && Degenerate(s)) {  // a flat tetrahedron: its inside test is noise
      s = held;
      break;
    }
    if (!ClosestOnSimplex(&s, &v, &a, &b) || v.squaredNorm() < kOverlap) {  // cores overlap
      Penetration(shape_a, shape_b, -held_v, &out);
      return out;
    }
    if (v.squaredNorm() >= vv) {  // no progress (rounding on curved supports): keep the last point
      v = held_v;
      a = held_a;
      b = held_b;
      break;
    }
  }
  // a - b = v: the core witnesses; the surfaces lie the radii along the normal
  const double core = v.norm();
  const Vector3d normal = -v / core;  // from A towards B
  out.separated = true;
  out.distance = core - Radius(shape_a) - Radius(shape_b);
  out.point1 = a + Radius(shape_a) * normal;
  out.point2 = b - Radius(shape_b) * normal;
  out.normal = normal;
  out.jacobian_point1 = out.point1;
  out.jacobian_point2 = out.point2;
  return out;
}

}  // namespace odori
