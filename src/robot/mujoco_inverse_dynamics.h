// InverseDynamics through MuJoCo's mj_inverse, which includes armature and
// passive joint forces (mj_rne does not). Owns its mjData, so one instance per
// thread; Clone() makes another.
#pragma once

#include <memory>

#include "robot/inverse_dynamics.h"
#include "robot/robot_model.h"

struct mjData_;
typedef struct mjData_ mjData;

namespace odori {

class MujocoInverseDynamics : public InverseDynamics {
 public:
  // `robot` must outlive this object. Joints are robot.joints() in order.
  explicit MujocoInverseDynamics(const RobotModel& robot);
  ~MujocoInverseDynamics() override;

  int num_joints() const override;
  Eigen::VectorXd Compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const Eigen::VectorXd& qdd) override;
  Eigen::MatrixXd MassMatrix(const Eigen::VectorXd& q) override;
  std::unique_ptr<InverseDynamics> Clone() const override;

 private:
  const RobotModel& robot_;
  mjData* data_;
};

}  // namespace odori
