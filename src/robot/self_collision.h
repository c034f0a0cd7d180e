// SelfCollision: signed distances between the robot's own links, from
// MuJoCo's collision functions, with their gradients in joint space.
//
// The pairs are exactly those the replay can collide, derived once from the
// model by MuJoCo's own filter (engine_collision_driver.c): both geoms pass
// the contype/conaffinity bitmask test, their bodies are not welded together,
// not parent and child (mjDSBL_FILTERPARENT off; the world weld is exempt, as
// in MuJoCo), and not named by an <exclude>; plus every explicit <pair>.
// Pairs with a geom on the world body (a floor) are not robot self-contacts.
//
// Distances are exact where the shapes are apart: GJK on the primitives
// (robot/convex_distance.h), so d >= 0 agrees with the geometry and d < 0
// with MuJoCo's own contact test at margin 0 (what the replay collides;
// tested). Where the shapes' cores overlap, d is minus the penetration depth
// by separating axes. The gradient of a pair's distance is
// n^T (J(p2) - J(p1)), J = mj_jac at the witness points p1 on geom1 and p2 on
// geom2, n the unit normal from geom1 to geom2 (the first-order change of the
// distance between two rigid convex shapes).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "robot/robot_model.h"

struct mjData_;
typedef struct mjData_ mjData;

namespace odori {

struct CollisionPair {
  int geom1 = -1, geom2 = -1;  // MuJoCo geom ids, geom1 < geom2 unless an explicit <pair>
  int body1 = -1, body2 = -1;  // their bodies
  std::string geom1_name, geom2_name;  // "" for an unnamed geom: see name()
  std::string body1_name, body2_name;
  // "RARM_palm|LARM_palm" (an unnamed geom is "<body>#<geom id>")
  std::string name() const;
};

// The pairs of `m` that MuJoCo's collision detection can report (see above).
std::vector<CollisionPair> DeriveSelfCollisionPairs(const mjModel* m);

struct PairDistance {
  int pair = -1;            // index into SelfCollision::pairs()
  double distance_m = 0.0;  // signed: < 0 penetration
  Eigen::VectorXd gradient; // d distance / dq, robot joint order [m/rad]; empty unless asked
};

class SelfCollision {
 public:
  // `robot` must outlive this object. @throws ModelError when mj_copyModel or
  // mj_makeData fails, std::invalid_argument when query_radius_m is not > 0.
  SelfCollision(const RobotModel& robot, double query_radius_m);
  ~SelfCollision();
  SelfCollision(const SelfCollision&) = delete;
  SelfCollision& operator=(const SelfCollision&) = delete;

  // Another instance on the same model copy (one per thread).
  std::unique_ptr<SelfCollision> Clone() const;

  const std::vector<CollisionPair>& pairs() const { return pairs_; }
  double query_radius_m() const { return query_radius_m_; }

  // Pairs closer than query_radius_m() at joint angles q (robot joint order;
  // model joints not in robot.joints() at qpos0), one entry per pair: the
  // smallest distance of its contacts, in pair order. With `gradients`, each
  // entry carries d distance / dq. With `only` (ascending pair indices),
  // just those pairs are looked at. @throws std::invalid_argument for a q of
  // the wrong size.
  std::vector<PairDistance> Near(const Eigen::VectorXd& q, bool gradients, const std::vector<int>* only = nullptr);

  // Every pair's distance, capped at query_radius_m() for the pairs farther
  // than that (the certificate's view), in pair order.
  Eigen::VectorXd Distances(const Eigen::VectorXd& q);

  // An upper bound on |d distance / d q_j| [m/rad] for every pair and robot
  // joint (pairs x joints): zero for a joint that moves both bodies alike
  // (the distance is invariant under their common rigid motion) or neither,
  // else the longest lever from the joint's axis to the moving geom: the sum
  // of the body offsets down the chain plus the geom's offset and bounding
  // radius. Pose-independent, so between two samples the distance moves by
  // at most sum_j lever(p, j) |Δq_j|.
  const Eigen::MatrixXd& levers() const { return levers_; }

 private:
  SelfCollision(const RobotModel& robot, std::shared_ptr<const mjModel> model,
                std::vector<CollisionPair> pairs, Eigen::MatrixXd levers, double query_radius_m);
  void Pose(const Eigen::VectorXd& q, bool jacobians);

  const RobotModel& robot_;
  std::shared_ptr<const mjModel> model_;  // kinematics copy, shared by clones
  std::vector<CollisionPair> pairs_;
  Eigen::MatrixXd levers_;
  double query_radius_m_;
  mjData* data_;
  Eigen::VectorXd posed_q_;           // the q data_ holds (empty: none yet)
  bool posed_for_jacobians_ = false;  // mj_comPos done for it
};

}  // namespace odori
