#include "robot/robot_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <utility>

#include <mujoco/mujoco.h>

#include "robot/mujoco_error.h"

namespace odori {
namespace {

constexpr int kErrorBufferSize = 2000;
constexpr int kUserVelocity = 0;  // jnt_user column: velocity limit [rad/s]
constexpr int kUserEffort = 1;    // jnt_user column: effort limit [N m]
constexpr double kForceRangeTolerance = 1e-9;  // [N m] forcerange vs effort limit
constexpr const char* kChestBody = "CHEST_LINK1";
constexpr const char* kWristBody[2] = {"RARM_LINK5", "LARM_LINK5"};
// name of the in-memory file FromXmlString loads (MuJoCo's VFS has no paths)
constexpr const char* kInlineFileName = "odori_inline_model.xml";

// MuJoCo's messages end in newlines; one exception line reads better.
std::string Trimmed(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  return text;
}

// One MuJoCo load with fatal errors turned into exceptions; warnings the
// parser returns with a model are re-raised through mju_warning so the
// installed warning hook (e.g. a test fixture) sees them.
mjModel* LoadOrThrow(const std::string& file, const mjVFS* vfs, const std::string& origin) {
  char error[kErrorBufferSize] = "";
  mjModel* model = nullptr;
  try {
    MujocoErrorScope scope;
    model = mj_loadXML(file.c_str(), vfs, error, kErrorBufferSize);
  } catch (const MujocoError& e) {
    throw ModelError(origin + ": cannot load MJCF: " + Trimmed(e.what()));
  }
  if (model == nullptr) {
    throw ModelError(origin + ": cannot load MJCF: " + (error[0] ? Trimmed(error) : "unknown MuJoCo error"));
  }
  if (error[0]) mju_warning_s("%s", (origin + ": " + Trimmed(error)).c_str());
  return model;
}

// index into wrist_body_ and kWristBody
int SideIndex(Side side) { return side == Side::kRight ? 0 : 1; }

}  // namespace

// A free list of mjData for HandPosition/HandJacobian: const methods of a
// shared RobotModel may run on several threads, each takes its own mjData.
class RobotModel::ScratchPool {
 public:
  explicit ScratchPool(const mjModel* model) : model_(model) {}
  ~ScratchPool() {
    for (mjData* d : free_) mj_deleteData(d);
  }
  mjData* Acquire() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!free_.empty()) {
        mjData* d = free_.back();
        free_.pop_back();
        return d;
      }
    }
    mjData* d = mj_makeData(model_);
    if (d == nullptr) throw std::runtime_error("RobotModel: mj_makeData failed");
    return d;
  }
  void Release(mjData* d) {
    std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(d);
  }

 private:
  const mjModel* model_;
  std::mutex mutex_;
  std::vector<mjData*> free_;
};

void RobotModel::ModelDeleter::operator()(mjModel* m) const { mj_deleteModel(m); }

RobotModel::RobotModel() = default;
RobotModel::RobotModel(RobotModel&&) noexcept = default;
RobotModel& RobotModel::operator=(RobotModel&&) noexcept = default;
RobotModel::~RobotModel() = default;

RobotModel RobotModel::Load(const std::string& path) {
  // clear messages for the most common mistakes, before MuJoCo's own
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ModelError(path + ": cannot load MJCF: it is a directory");
  if (!std::ifstream(path).good()) {
    throw ModelError(path + ": cannot load MJCF: file not found or not readable");
  }
  RobotModel robot;
  robot.path_ = path;
  robot.model_.reset(LoadOrThrow(path, nullptr, path));
  robot.ReadJointTable();
  robot.FindFrames();
  robot.scratch_ = std::make_unique<ScratchPool>(robot.model_.get());
  return robot;
}

RobotModel RobotModel::FromXmlString(const std::string& xml, const std::string& origin) {
  // the text becomes the one file of a MuJoCo virtual file system
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kInlineFileName, static_cast<int>(xml.size())) != 0) {
    throw ModelError(origin + ": cannot load MJCF: MuJoCo VFS refused the text");
  }
  int index = mj_findFileVFS(vfs.get(), kInlineFileName);
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[index]));
  RobotModel robot;
  robot.path_ = origin;
  try {
    robot.model_.reset(LoadOrThrow(kInlineFileName, vfs.get(), origin));
  } catch (...) {
    mj_deleteVFS(vfs.get());
    throw;
  }
  mj_deleteVFS(vfs.get());
  robot.ReadJointTable();
  robot.FindFrames();
  robot.scratch_ = std::make_unique<ScratchPool>(robot.model_.get());
  return robot;
}

void RobotModel::ReadJointTable() {
  const mjModel* m = model_.get();
  joints_.clear();
  for (int j = 0; j < m->njnt; ++j) {
    const char* raw_name = mj_id2name(m, mjOBJ_JOINT, j);
    const std::string name = raw_name ? raw_name : "joint #" + std::to_string(j);
    const std::string where = path_ + ": joint " + name + ": ";
    // the waist is fixed to the world: only hinges are expected
    if (m->jnt_type[j] != mjJNT_HINGE) {
      throw ModelError(where + "only hinge joints are supported (the waist is fixed to the world)");
    }
    JointInfo info;
    info.name = name;
    info.joint_id = j;
    info.qpos_adr = m->jnt_qposadr[j];
    info.dof_adr = m->jnt_dofadr[j];

    // range: the hinge must be limited
    if (!m->jnt_limited[j]) throw ModelError(where + "must be limited (limited=\"true\" with a range)");
    info.range_lower = m->jnt_range[2 * j];
    info.range_upper = m->jnt_range[2 * j + 1];
    if (!(info.range_lower < info.range_upper)) {
      std::ostringstream msg;
      msg << where << "range " << info.range_lower << " " << info.range_upper << " must have lower < upper";
      throw ModelError(msg.str());
    }

    // velocity and effort limits from the joint's user data
    if (m->nuser_jnt < 2) {
      throw ModelError(where + "needs user=\"velocity_limit effort_limit\" (model has nuser_jnt = " +
                       std::to_string(m->nuser_jnt) + ", needs <size nuser_jnt=\"2\"/>)");
    }
    info.velocity_limit = m->jnt_user[j * m->nuser_jnt + kUserVelocity];
    info.effort_limit = m->jnt_user[j * m->nuser_jnt + kUserEffort];
    if (!(info.velocity_limit > 0.0) || !(info.effort_limit > 0.0)) {
      std::ostringstream msg;
      msg << where << "user=\"" << info.velocity_limit << " " << info.effort_limit
          << "\" (velocity_limit effort_limit) must both be > 0";
      throw ModelError(msg.str());
    }

    // passive properties of the dof: D gain and rotor inertia
    info.kd = m->dof_damping[info.dof_adr];
    info.armature = m->dof_armature[info.dof_adr];

    // the joint's position servo, if any
    for (int a = 0; a < m->nu; ++a) {
      if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != j) continue;
      if (info.actuator_id >= 0) throw ModelError(where + "has more than one actuator");
      info.actuator_id = a;
      const mjtNum* gain = m->actuator_gainprm + a * mjNGAIN;
      const mjtNum* bias = m->actuator_biasprm + a * mjNBIAS;
      const bool is_position = m->actuator_gaintype[a] == mjGAIN_FIXED &&
                               m->actuator_biastype[a] == mjBIAS_AFFINE && bias[0] == 0.0 &&
                               bias[1] == -gain[0] && bias[2] == 0.0;
      if (!is_position) throw ModelError(where + "actuator must be a <position> servo");
      info.kp = gain[0];
      // the servo's force range is the effort limit
      const mjtNum* force = m->actuator_forcerange + 2 * a;
      if (!m->actuator_forcelimited[a] ||
          std::abs(force[0] + info.effort_limit) > kForceRangeTolerance ||
          std::abs(force[1] - info.effort_limit) > kForceRangeTolerance) {
        std::ostringstream msg;
        msg << where << "actuator forcerange " << force[0] << " " << force[1]
            << " (forcelimited " << int(m->actuator_forcelimited[a])
            << ") must be forcelimited with +-effort_limit = " << info.effort_limit;
        throw ModelError(msg.str());
      }
    }
    joints_.push_back(info);
  }
}

void RobotModel::FindFrames() {
  // kinematics needs the chest and both wrist-pitch bodies; a model without
  // them (small test models) loads, and HandPosition then throws
  chest_body_ = mj_name2id(model_.get(), mjOBJ_BODY, kChestBody);
  for (int s = 0; s < 2; ++s) wrist_body_[s] = mj_name2id(model_.get(), mjOBJ_BODY, kWristBody[s]);
}

int RobotModel::JointIndex(const std::string& name) const {
  for (int i = 0; i < num_joints(); ++i) {
    if (joints_[i].name == name) return i;
  }
  return -1;
}

const JointInfo& RobotModel::Joint(const std::string& name) const {
  const int i = JointIndex(name);
  if (i < 0) throw std::out_of_range(path_ + ": no joint named \"" + name + "\"");
  return joints_[i];
}

std::vector<std::string> RobotModel::JointNames() const {
  std::vector<std::string> names;
  names.reserve(joints_.size());
  for (const JointInfo& j : joints_) names.push_back(j.name);
  return names;
}

namespace {

// Takes an mjData from the pool and gives it back on every exit path.
template <typename Pool>
class ScratchLease {
 public:
  explicit ScratchLease(Pool& pool) : pool_(pool), data_(pool.Acquire()) {}
  ~ScratchLease() { pool_.Release(data_); }
  mjData* get() const { return data_; }

 private:
  Pool& pool_;
  mjData* data_;
};

}  // namespace

int RobotModel::CheckHandQuery(Side side, const Eigen::VectorXd& q, const char* caller) const {
  const int s = SideIndex(side);
  if (q.size() != num_joints()) {
    throw std::invalid_argument(path_ + ": " + caller + ": q has " + std::to_string(q.size()) +
                                " entries, the model has " + std::to_string(num_joints()) + " joints");
  }
  if (chest_body_ < 0 || wrist_body_[s] < 0) {
    throw std::invalid_argument(path_ + ": " + caller + " needs bodies " + kChestBody + " and " + kWristBody[s]);
  }
  return s;
}

void RobotModel::SetPoseKinematics(const Eigen::VectorXd& q, mjData* d) const {
  // joint angles into qpos (the rest at qpos0), then forward kinematics only
  const mjModel* m = model_.get();
  mju_copy(d->qpos, m->qpos0, m->nq);
  for (int i = 0; i < num_joints(); ++i) d->qpos[joints_[i].qpos_adr] = q[i];
  mj_kinematics(m, d);
}

Eigen::Vector3d RobotModel::HandPosition(Side side, const Eigen::VectorXd& q) const {
  const int s = CheckHandQuery(side, q, "HandPosition");
  ScratchLease<ScratchPool> lease(*scratch_);
  mjData* d = lease.get();
  SetPoseKinematics(q, d);

  // wrist point in the chest frame: R_c^T (x_w - o_c)
  Eigen::Map<const Eigen::Vector3d> wrist(d->xpos + 3 * wrist_body_[s]);
  Eigen::Map<const Eigen::Vector3d> chest(d->xpos + 3 * chest_body_);
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> chest_rotation(d->xmat + 9 * chest_body_);
  return chest_rotation.transpose() * (wrist - chest);
}

Eigen::Isometry3d RobotModel::ChestToWorld(const Eigen::VectorXd& q) const {
  CheckHandQuery(Side::kRight, q, "ChestToWorld");
  ScratchLease<ScratchPool> lease(*scratch_);
  mjData* d = lease.get();
  SetPoseKinematics(q, d);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * chest_body_);
  pose.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * chest_body_);
  return pose;
}

Eigen::Matrix3Xd RobotModel::HandJacobian(Side side, const Eigen::VectorXd& q) const {
  const int s = CheckHandQuery(side, q, "HandJacobian");
  const mjModel* m = model_.get();
  ScratchLease<ScratchPool> lease(*scratch_);
  mjData* d = lease.get();

  // kinematics and the com-based dof frames that mj_jacBody needs
  SetPoseKinematics(q, d);
  mj_comPos(m, d);

  // world-frame Jacobians of the wrist point and of the chest frame
  using RowJac = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;
  RowJac wrist_jacp(3, m->nv), chest_jacp(3, m->nv), chest_jacr(3, m->nv);
  mj_jacBody(m, d, wrist_jacp.data(), nullptr, wrist_body_[s]);
  mj_jacBody(m, d, chest_jacp.data(), chest_jacr.data(), chest_body_);

  // d/dq [R_c^T (x_w - o_c)] = R_c^T (J_w - J_c + [r]x J_rc), r = x_w - o_c
  Eigen::Map<const Eigen::Vector3d> wrist(d->xpos + 3 * wrist_body_[s]);
  Eigen::Map<const Eigen::Vector3d> chest(d->xpos + 3 * chest_body_);
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> chest_rotation(d->xmat + 9 * chest_body_);
  const Eigen::Vector3d r = wrist - chest;
  Eigen::Matrix3d r_cross;
  r_cross << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  const RowJac world = wrist_jacp - chest_jacp + r_cross * chest_jacr;

  Eigen::Matrix3Xd jacobian(3, num_joints());
  for (int i = 0; i < num_joints(); ++i) {
    jacobian.col(i) = chest_rotation.transpose() * world.col(joints_[i].dof_adr);
  }
  return jacobian;
}

}  // namespace odori
