// Fit speed and quality (issue 4 closing note): solver alm against thesis at
// the same limits (velocity 0.8, torque 1.0 on all arm joints) on both CMU
// salsa clips (14 s) and on a 60 s loop of the lead clip.
//
// Run from the repository root (clips are read as ../shared/mocap/...):
//   build-fit/bench/fit_bench --benchmark_counters_tabular=true
#include <algorithm>
#include <map>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "fit/fit.h"
#include "motion/retarget.h"
#include "robot/mujoco_inverse_dynamics.h"
#include "salsa_clips.h"

namespace odori {
namespace {

using bench::Robot;

const JointTrajectory& Clip(const std::string& path, double duration_s) { return bench::LoopedClip(path, duration_s); }

FitOptions ArmLimits(SolverKind solver) {
  FitOptions options;
  options.solver = solver;
  options.joints = {"RARM_JOINT0", "RARM_JOINT1", "RARM_JOINT2", "RARM_JOINT3", "RARM_JOINT4", "RARM_JOINT5",
                    "LARM_JOINT0", "LARM_JOINT1", "LARM_JOINT2", "LARM_JOINT3", "LARM_JOINT4", "LARM_JOINT5"};
  options.limits.velocity_scale = 0.8;
  options.limits.torque_scale = 1.0;
  return options;
}

void BM_Fit(benchmark::State& state, const std::string& path, double duration_s, SolverKind solver) {
  const JointTrajectory& ref = Clip(path, duration_s);
  const FitOptions options = ArmLimits(solver);
  MujocoInverseDynamics dynamics(Robot());
  FitResult fit;
  for (auto _ : state) {
    fit = FitTrajectory(ref, nullptr, Robot(), dynamics, options);
    benchmark::DoNotOptimize(fit.spline.control_points().data());
  }
  // peak ratios over the optimized (arm) joints, from the certificate
  double velocity = 0.0, torque = 0.0;
  int broken = 0;
  for (const JointCertificate& jc : fit.certificate.joints) {
    if (std::find(options.joints.begin(), options.joints.end(), jc.joint) == options.joints.end()) continue;
    velocity = std::max(velocity, jc.velocity.ratio);
    torque = std::max(torque, jc.torque.ratio);
    broken += !jc.velocity.met + !jc.torque.met + !jc.angle.met;
  }
  state.counters["clip_s"] = ref.duration_s();
  state.counters["outer"] = fit.stats.outer_iterations;
  state.counters["inner"] = fit.stats.inner_iterations;
  state.counters["rms_rad"] = fit.stats.rms_error_rad;
  state.counters["max_rad"] = fit.stats.max_error_rad;
  state.counters["vel_ratio"] = velocity;
  state.counters["tau_ratio"] = torque;
  state.counters["arm_broken"] = broken;
  state.counters["infeasible"] = static_cast<double>(fit.infeasible.size());
}

constexpr char kLead[] = "../shared/mocap/cmu_60_12_salsa_lead.bvh";
constexpr char kFollow[] = "../shared/mocap/cmu_61_12_salsa_follow.bvh";

BENCHMARK_CAPTURE(BM_Fit, lead_14s_alm, kLead, 0.0, SolverKind::kAlm)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Fit, lead_14s_thesis, kLead, 0.0, SolverKind::kThesis)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Fit, follow_14s_alm, kFollow, 0.0, SolverKind::kAlm)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Fit, follow_14s_thesis, kFollow, 0.0, SolverKind::kThesis)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Fit, lead_30s_alm, kLead, 30.0, SolverKind::kAlm)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Fit, lead_60s_alm, kLead, 60.0, SolverKind::kAlm)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace odori

BENCHMARK_MAIN();
