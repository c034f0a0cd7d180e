#include "robot/self_collision.h"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <utility>

#include <mujoco/mujoco.h>

#include "robot/convex_distance.h"

namespace odori {
namespace {

std::string GeomLabel(const mjModel* m, int g) {
  const char* name = mj_id2name(m, mjOBJ_GEOM, g);
  if (name && *name) return name;
  const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
  return std::string(body ? body : "body") + "#" + std::to_string(g);
}

std::string BodyName(const mjModel* m, int b) {
  const char* name = mj_id2name(m, mjOBJ_BODY, b);
  return name && *name ? name : "body#" + std::to_string(b);
}

// An <exclude>'s signature is ((body1 + 1) << 16) + body2 + 1, body1 < body2
// (MuJoCo 2.2's compiler, user_model.cc).
bool Excluded(const mjModel* m, int b1, int b2) {
  const int signature = ((std::min(b1, b2) + 1) << 16) + std::max(b1, b2) + 1;
  for (int i = 0; i < m->nexclude; ++i)
    if (m->exclude_signature[i] == signature) return true;
  return false;
}

// MuJoCo's body filter (engine_collision_driver.c): welded together, or
// parent and child unless one of them is welded to the world.
bool FilteredBodies(const mjModel* m, int b1, int b2) {
  const int w1 = m->body_weldid[b1], w2 = m->body_weldid[b2];
  if (w1 == w2) return true;
  const int p1 = m->body_weldid[m->body_parentid[w1]], p2 = m->body_weldid[m->body_parentid[w2]];
  const bool filter_parent = !(m->opt.disableflags & mjDSBL_FILTERPARENT);
  return filter_parent && w1 != 0 && w2 != 0 && (w1 == p2 || w2 == p1);
}

CollisionPair MakePair(const mjModel* m, int g1, int g2) {
  CollisionPair p;
  p.geom1 = g1;
  p.geom2 = g2;
  p.body1 = m->geom_bodyid[g1];
  p.body2 = m->geom_bodyid[g2];
  p.geom1_name = GeomLabel(m, g1);
  p.geom2_name = GeomLabel(m, g2);
  p.body1_name = BodyName(m, p.body1);
  p.body2_name = BodyName(m, p.body2);
  return p;
}

ConvexShape Shape(const mjModel* m, const mjData* d, int g) {
  ConvexShape s;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE: s.type = ConvexType::kSphere; break;
    case mjGEOM_CAPSULE: s.type = ConvexType::kCapsule; break;
    case mjGEOM_BOX: s.type = ConvexType::kBox; break;
    default: s.type = ConvexType::kCylinder; break;
  }
  for (int k = 0; k < 3; ++k) {
    s.center[k] = d->geom_xpos[3 * g + k];
    s.size[k] = m->geom_size[3 * g + k];
    for (int c = 0; c < 3; ++c) s.rotation(k, c) = d->geom_xmat[9 * g + 3 * k + c];
  }
  return s;
}

bool IsAncestorOrSelf(const mjModel* m, int ancestor, int body) {
  for (int b = body; b > 0; b = m->body_parentid[b])
    if (b == ancestor) return true;
  return ancestor == 0;
}

// Longest lever from hinge `joint`'s axis to any point of geom g, which the
// joint moves: see SelfCollision::levers().
double Lever(const mjModel* m, int joint, int g) {
  const int joint_body = m->jnt_bodyid[joint];
  double lever = mju_norm3(m->jnt_pos + 3 * joint) + mju_norm3(m->geom_pos + 3 * g) + m->geom_rbound[g];
  for (int b = m->geom_bodyid[g]; b != joint_body && b > 0; b = m->body_parentid[b])
    lever += mju_norm3(m->body_pos + 3 * b);
  return lever;
}

}  // namespace

std::string CollisionPair::name() const { return geom1_name + "|" + geom2_name; }

std::vector<CollisionPair> DeriveSelfCollisionPairs(const mjModel* m) {
  std::vector<CollisionPair> pairs;
  std::set<std::pair<int, int>> seen;
  for (int i = 0; i < m->npair; ++i) {
    const int g1 = m->pair_geom1[i], g2 = m->pair_geom2[i];
    if (m->geom_bodyid[g1] == 0 || m->geom_bodyid[g2] == 0) continue;
    if (seen.insert({std::min(g1, g2), std::max(g1, g2)}).second) pairs.push_back(MakePair(m, g1, g2));
  }
  for (int g1 = 0; g1 < m->ngeom; ++g1) {
    for (int g2 = g1 + 1; g2 < m->ngeom; ++g2) {
      const int b1 = m->geom_bodyid[g1], b2 = m->geom_bodyid[g2];
      if (b1 == 0 || b2 == 0) continue;
      const bool bitmask = (m->geom_contype[g1] & m->geom_conaffinity[g2]) ||
                           (m->geom_contype[g2] & m->geom_conaffinity[g1]);
      if (!bitmask || FilteredBodies(m, b1, b2) || Excluded(m, b1, b2)) continue;
      if (seen.insert({g1, g2}).second) pairs.push_back(MakePair(m, g1, g2));
    }
  }
  return pairs;
}

SelfCollision::SelfCollision(const RobotModel& robot, double query_radius_m)
    : SelfCollision(robot, nullptr, {}, {}, query_radius_m) {}

SelfCollision::SelfCollision(const RobotModel& robot, std::shared_ptr<const mjModel> model,
                             std::vector<CollisionPair> pairs, Eigen::MatrixXd levers, double query_radius_m)
    : robot_(robot), model_(std::move(model)), pairs_(std::move(pairs)), levers_(std::move(levers)),
      query_radius_m_(query_radius_m), data_(nullptr) {
  if (!(query_radius_m > 0.0))
    throw std::invalid_argument("SelfCollision: query radius " + std::to_string(query_radius_m) + " m must be > 0");
  if (!model_) {
    mjModel* copy = mj_copyModel(nullptr, robot.model());
    if (copy == nullptr) throw ModelError(robot.path() + ": mj_copyModel failed");
    model_ = std::shared_ptr<const mjModel>(copy, [](const mjModel* m) { mj_deleteModel(const_cast<mjModel*>(m)); });
    pairs_ = DeriveSelfCollisionPairs(copy);
    const auto& joints = robot.joints();
    levers_ = Eigen::MatrixXd::Zero(static_cast<int>(pairs_.size()), robot.num_joints());
    for (size_t p = 0; p < pairs_.size(); ++p) {
      for (int j = 0; j < robot.num_joints(); ++j) {
        const int body = copy->jnt_bodyid[joints[j].joint_id];
        const bool moves1 = IsAncestorOrSelf(copy, body, pairs_[p].body1);
        const bool moves2 = IsAncestorOrSelf(copy, body, pairs_[p].body2);
        if (moves1 == moves2) continue;
        levers_(p, j) = Lever(copy, joints[j].joint_id, moves1 ? pairs_[p].geom1 : pairs_[p].geom2);
      }
    }
  }
  data_ = mj_makeData(model_.get());
  if (data_ == nullptr) throw ModelError(robot.path() + ": mj_makeData failed");
}

SelfCollision::~SelfCollision() { mj_deleteData(data_); }

std::unique_ptr<SelfCollision> SelfCollision::Clone() const {
  return std::unique_ptr<SelfCollision>(new SelfCollision(robot_, model_, pairs_, levers_, query_radius_m_));
}

void SelfCollision::Pose(const Eigen::VectorXd& q, bool jacobians) {
  const int n = robot_.num_joints();
  if (q.size() != n)
    throw std::invalid_argument(robot_.path() + ": SelfCollision: q has " + std::to_string(q.size()) +
                                " entries, the model has " + std::to_string(n) + " joints");
  const mjModel* m = model_.get();
  // the same pose again (distances, then gradients of the active rows): reuse it
  if (posed_q_.size() == n && posed_q_ == q) {
    if (jacobians && !posed_for_jacobians_) mj_comPos(m, data_);
    posed_for_jacobians_ |= jacobians;
    return;
  }
  posed_q_ = q;
  posed_for_jacobians_ = jacobians;
  mju_copy(data_->qpos, m->qpos0, m->nq);
  const auto& joints = robot_.joints();
  for (int i = 0; i < n; ++i) data_->qpos[joints[i].qpos_adr] = q[i];
  mj_kinematics(m, data_);
  if (jacobians) mj_comPos(m, data_);  // cdof and subtree_com, which mj_jac reads
}

std::vector<PairDistance> SelfCollision::Near(const Eigen::VectorXd& q, bool gradients, const std::vector<int>* only) {
  Pose(q, gradients);
  const mjModel* m = model_.get();
  std::vector<PairDistance> out;
  std::vector<mjtNum> jac1(3 * m->nv), jac2(3 * m->nv);
  const auto& joints = robot_.joints();
  const size_t count = only ? only->size() : pairs_.size();
  for (size_t i = 0; i < count; ++i) {
    const size_t p = only ? static_cast<size_t>((*only)[i]) : i;
    const int g1 = pairs_[p].geom1, g2 = pairs_[p].geom2;
    // bounding spheres first: most pairs are far apart
    mjtNum between[3];
    mju_sub3(between, data_->geom_xpos + 3 * g1, data_->geom_xpos + 3 * g2);
    if (mju_norm3(between) - m->geom_rbound[g1] - m->geom_rbound[g2] >= query_radius_m_) continue;
    const ConvexDistanceResult exact = ConvexDistance(Shape(m, data_, g1), Shape(m, data_, g2));
    if (exact.distance >= query_radius_m_) continue;
    PairDistance pd;
    pd.pair = static_cast<int>(p);
    pd.distance_m = exact.distance;
    mjtNum n[3], p1[3], p2[3];
    for (int k = 0; k < 3; ++k) {
      n[k] = exact.normal[k];
      p1[k] = exact.jacobian_point1[k];
      p2[k] = exact.jacobian_point2[k];
    }
    if (gradients) {
      // d distance = n . (v2 - v1) at the witness points
      mj_jac(m, data_, jac1.data(), nullptr, p1, pairs_[p].body1);
      mj_jac(m, data_, jac2.data(), nullptr, p2, pairs_[p].body2);
      pd.gradient.setZero(robot_.num_joints());
      for (int j = 0; j < robot_.num_joints(); ++j) {
        const int v = joints[j].dof_adr;
        double g = 0.0;
        for (int k = 0; k < 3; ++k) g += n[k] * (jac2[k * m->nv + v] - jac1[k * m->nv + v]);
        pd.gradient[j] = g;
      }
    }
    out.push_back(std::move(pd));
  }
  return out;
}

Eigen::VectorXd SelfCollision::Distances(const Eigen::VectorXd& q) {
  Eigen::VectorXd d = Eigen::VectorXd::Constant(static_cast<int>(pairs_.size()), query_radius_m_);
  for (const PairDistance& pd : Near(q, false)) d[pd.pair] = std::min(pd.distance_m, query_radius_m_);
  return d;
}

}  // namespace odori
