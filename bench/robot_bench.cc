// Speed of the robot layer on models/hrp2_upper.xml. Run from the repo root:
//   build/bench/robot_bench   (or build-<area>/bench/robot_bench)
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "robot/mujoco_inverse_dynamics.h"
#include "robot/robot_model.h"

namespace odori {
namespace {

constexpr int kStates = 256;  // distinct random states cycled through

const RobotModel& Robot() {
  static const RobotModel robot = RobotModel::Load(kDefaultModelPath);
  return robot;
}

std::vector<Eigen::VectorXd> RandomVectors(double scale, bool in_range, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Eigen::VectorXd> out;
  for (int s = 0; s < kStates; ++s) {
    Eigen::VectorXd v(Robot().num_joints());
    for (int i = 0; i < v.size(); ++i) {
      const JointInfo& j = Robot().joints()[i];
      v[i] = in_range ? std::uniform_real_distribution<double>(j.range_lower, j.range_upper)(rng)
                      : std::uniform_real_distribution<double>(-scale, scale)(rng);
    }
    out.push_back(v);
  }
  return out;
}

void BM_InverseDynamicsCompute(benchmark::State& state) {
  MujocoInverseDynamics dynamics(Robot());
  const auto q = RandomVectors(0, true, 1), qd = RandomVectors(3, false, 2), qdd = RandomVectors(20, false, 3);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dynamics.Compute(q[k], qd[k], qdd[k]));
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_InverseDynamicsCompute);

// tau with d tau/dq and d tau/dqd: the MuJoCo override vs the generic default
void BM_ComputeWithDerivatives(benchmark::State& state) {
  MujocoInverseDynamics dynamics(Robot());
  const auto q = RandomVectors(0, true, 1), qd = RandomVectors(3, false, 2), qdd = RandomVectors(20, false, 3);
  Eigen::VectorXd tau;
  Eigen::MatrixXd dq, dqd;
  int k = 0;
  for (auto _ : state) {
    if (state.range(0) == 0) {
      dynamics.ComputeWithDerivatives(q[k], qd[k], qdd[k], &tau, &dq, &dqd);
    } else {
      dynamics.InverseDynamics::ComputeWithDerivatives(q[k], qd[k], qdd[k], &tau, &dq, &dqd);
    }
    benchmark::DoNotOptimize(dq.data());
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_ComputeWithDerivatives)->Arg(0)->Arg(1)->ArgName("generic");

// the same over one arm's 7 joints (an ipopt refit's torque sample of an arm
// window): the MuJoCo override vs the generic default
void BM_ComputeWithColumnDerivatives(benchmark::State& state) {
  MujocoInverseDynamics dynamics(Robot());
  const auto q = RandomVectors(0, true, 1), qd = RandomVectors(3, false, 2), qdd = RandomVectors(20, false, 3);
  std::vector<int> arm;
  for (int i = 0; i < Robot().num_joints(); ++i)
    if (Robot().joints()[i].name.rfind("RARM_", 0) == 0) arm.push_back(i);
  Eigen::VectorXd tau;
  Eigen::MatrixXd dq, dqd, mass;
  int k = 0;
  for (auto _ : state) {
    if (state.range(0) == 0) {
      dynamics.ComputeWithColumnDerivatives(q[k], qd[k], qdd[k], arm, &tau, &dq, &dqd,
                                            InverseDynamics::kDefaultDerivativeStep, &mass);
    } else {
      dynamics.InverseDynamics::ComputeWithColumnDerivatives(q[k], qd[k], qdd[k], arm, &tau, &dq, &dqd,
                                                             InverseDynamics::kDefaultDerivativeStep, &mass);
    }
    benchmark::DoNotOptimize(dq.data());
    k = (k + 1) % kStates;
  }
  state.counters["columns"] = static_cast<double>(arm.size());
}
BENCHMARK(BM_ComputeWithColumnDerivatives)->Arg(0)->Arg(1)->ArgName("generic");

void BM_MassMatrix(benchmark::State& state) {
  MujocoInverseDynamics dynamics(Robot());
  const auto q = RandomVectors(0, true, 1);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dynamics.MassMatrix(q[k]));
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_MassMatrix);

void BM_HandPosition(benchmark::State& state) {
  const auto q = RandomVectors(0, true, 1);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(Robot().HandPosition(Side::kRight, q[k]));
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_HandPosition);

void BM_HandJacobian(benchmark::State& state) {
  const auto q = RandomVectors(0, true, 1);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(Robot().HandJacobian(Side::kRight, q[k]));
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_HandJacobian);

void BM_LoadModel(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(RobotModel::Load(kDefaultModelPath));
}
BENCHMARK(BM_LoadModel)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace odori

BENCHMARK_MAIN();
