// RobotModel: the HRP-2 upper-body MJCF loaded into MuJoCo, with the joint
// table (ranges, velocity and effort limits, servo gains) read from the model
// itself and forward kinematics of the hands in the chest frame.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "base/error.h"

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;

namespace odori {

// Thrown for a model that cannot be loaded; the message names the file and
// carries MuJoCo's own message.
class ModelError : public InputError {
 public:
  explicit ModelError(const std::string& message) : InputError("model error", message) {}
};

// One actuated hinge joint of the model.
struct JointInfo {
  std::string name;            // HRP-2 name, e.g. "RARM_JOINT3"
  int joint_id = -1;           // MuJoCo joint id
  int qpos_adr = -1;           // index into qpos
  int dof_adr = -1;            // index into qvel / qfrc
  int actuator_id = -1;        // the joint's position actuator, -1 if none
  double range_lower = 0.0;    // [rad]
  double range_upper = 0.0;    // [rad]
  double velocity_limit = 0.0; // [rad/s], > 0
  double effort_limit = 0.0;   // [N m], > 0
  double kp = 0.0;             // servo stiffness [N m/rad]
  double kd = 0.0;             // servo damping [N m s/rad]
  double armature = 0.0;       // reflected rotor inertia [kg m^2]
  double range() const { return range_upper - range_lower; }
};

enum class Side { kRight, kLeft };

// The model every tool uses unless told otherwise, relative to the repo root.
inline constexpr const char kDefaultModelPath[] = "models/hrp2_upper.xml";

class RobotModel {
 public:
  // Loads an MJCF file. @throws ModelError naming `path` on any failure
  // (missing file, MuJoCo parse/compile error, a hinge without limits data).
  static RobotModel Load(const std::string& path);
  // Loads MJCF text (tests); `origin` names it in error messages.
  static RobotModel FromXmlString(const std::string& xml, const std::string& origin);

  RobotModel(RobotModel&&) noexcept;
  RobotModel& operator=(RobotModel&&) noexcept;
  ~RobotModel();

  const mjModel* model() const { return model_.get(); }
  const std::string& path() const { return path_; }

  // Actuated hinge joints in model order (CHEST_JOINT0 ... LARM_JOINT6).
  const std::vector<JointInfo>& joints() const { return joints_; }
  int num_joints() const { return static_cast<int>(joints_.size()); }
  // True when the chest and both wrist-pitch bodies exist (HandPosition's need).
  bool has_hand_frames() const { return chest_body_ >= 0 && wrist_body_[0] >= 0 && wrist_body_[1] >= 0; }
  // Index into joints() of `name`, or -1.
  int JointIndex(const std::string& name) const;
  // @throws std::out_of_range naming `name` when absent.
  const JointInfo& Joint(const std::string& name) const;
  std::vector<std::string> JointNames() const;

  // Position of the hand's wrist point (the wrist pitch joint's origin) in
  // the chest frame (CHEST_LINK1 body frame), for joint angles q ordered as
  // joints(). [m]. Thread-safe (uses its own scratch data).
  // @throws std::invalid_argument when q.size() != num_joints().
  Eigen::Vector3d HandPosition(Side side, const Eigen::VectorXd& q) const;
  // The chest frame (CHEST_LINK1 body frame) in the model's world, for joint
  // angles q ordered as joints(): world point = ChestToWorld(q) * chest point.
  // Thread-safe. @throws std::invalid_argument when q.size() != num_joints()
  // or the model lacks the chest body.
  Eigen::Isometry3d ChestToWorld(const Eigen::VectorXd& q) const;
  // d HandPosition(side, q) / dq, 3 x num_joints(), columns ordered as
  // joints() [m/rad]. Exact (MuJoCo's mj_jacBody, chest-frame motion removed):
  // columns of chest joints, head joints and the other arm are zero.
  // Thread-safe. @throws std::invalid_argument when q.size() != num_joints().
  Eigen::Matrix3Xd HandJacobian(Side side, const Eigen::VectorXd& q) const;

 private:
  struct ModelDeleter { void operator()(mjModel* m) const; };
  class ScratchPool;  // mjData instances for const, thread-safe kinematics
  RobotModel();
  void ReadJointTable();
  // The side's index after checking q's size and the chest/wrist bodies; throws
  // std::invalid_argument naming `caller` otherwise.
  int CheckHandQuery(Side side, const Eigen::VectorXd& q, const char* caller) const;
  // The model at joint angles q (others at qpos0) with mj_kinematics run in d.
  void SetPoseKinematics(const Eigen::VectorXd& q, struct mjData_* d) const;
  void FindFrames();

  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::string path_;
  std::vector<JointInfo> joints_;
  int chest_body_ = -1;            // CHEST_LINK1
  int wrist_body_[2] = {-1, -1};   // RARM_LINK5, LARM_LINK5 (wrist pitch)
  std::unique_ptr<ScratchPool> scratch_;
};

}  // namespace odori
