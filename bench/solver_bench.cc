// Solver against solver (issue 14): alm and ipopt on the same problems, the
// CMU salsa clips at 14 s with (a) velocity 0.8, (b) velocity 0.8 + torque
// 1.0, (c) the default limits (collision 1 cm included); the lead looped to
// 30 s and 60 s at (b); one level-2 refinement window (T/4 = 0.05 s, a
// FitStart warm start) with torque at (b); refinement (two levels) of the
// lead at (b) and (c), refits by ipopt with torque or by alm with torque
// blended back. Every joint but the hands.
//
// Run from the repository root (clips are read as ../shared/mocap/...):
//   build/bench/solver_bench --benchmark_counters_tabular=true
#include <algorithm>
#include <map>
#include <string>

#include <benchmark/benchmark.h>

#include "fit/fit.h"
#include "fit/refine.h"
#include "robot/mujoco_inverse_dynamics.h"
#include "salsa_clips.h"
#include "spline/subdivide.h"

namespace odori {
namespace {

using bench::Robot;

constexpr char kLead[] = "../shared/mocap/cmu_60_12_salsa_lead.bvh";
constexpr char kFollow[] = "../shared/mocap/cmu_61_12_salsa_follow.bvh";

const JointTrajectory& Clip(const std::string& path, double duration_s) { return bench::LoopedClip(path, duration_s); }

enum class Limits { kVelocity, kVelocityTorque, kDefaults };

FitOptions Options(Limits limits, SolverKind solver) {
  FitOptions options;  // the defaults: every joint but the hands, collision 1 cm
  options.solver = solver;
  if (limits != Limits::kDefaults) {
    options.limits.velocity_scale = 0.8;
    options.limits.collision_margin_m.reset();
    if (limits == Limits::kVelocity) {
      options.limits.torque_scale.reset();
    } else {
      options.limits.torque_scale = 1.0;
    }
  }
  return options;
}

// objective (5.1) summed over the optimized joints, and the counters
void Report(benchmark::State& state, const JointTrajectory& ref, const FitResult& fit, const FitOptions& options) {
  const std::vector<std::string> joints = OptimizedJoints(ref, options);
  double sum = 0.0;
  for (const std::string& name : joints) {
    const int col = ref.JointIndex(name), j = fit.spline.JointIndex(name);
    for (int n = 0; n < ref.num_samples(); ++n) {
      const double e = fit.spline.Value(j, ref.time(n)) - ref.angles(n, col);
      sum += e * e;
    }
  }
  double ratio = 0.0;
  for (const JointCertificate& jc : fit.certificate.joints)
    for (const LimitCheck* c : {&jc.angle, &jc.velocity, &jc.acceleration, &jc.torque})
      if (c->enabled) ratio = std::max(ratio, c->ratio);
  state.counters["objective"] = sum;
  state.counters["rms_rad"] = fit.stats.rms_error_rad;
  state.counters["max_viol"] = ratio - 1.0;
  if (fit.certificate.collision.enabled) state.counters["coll_min_mm"] = 1e3 * fit.certificate.collision.min_distance_m;
  state.counters["certified"] = fit.certificate.all_met && fit.infeasible.empty() ? 1 : 0;
  state.counters["outer"] = fit.stats.outer_iterations;
  state.counters["inner"] = fit.stats.inner_iterations;
}

void BM_Solve(benchmark::State& state, const std::string& path, double duration_s, Limits limits,
              SolverKind solver) {
  const JointTrajectory& ref = Clip(path, duration_s);
  const FitOptions options = Options(limits, solver);
  MujocoInverseDynamics dynamics(Robot());
  FitResult fit;
  for (auto _ : state) {
    fit = FitTrajectory(ref, nullptr, Robot(), dynamics, options);
    benchmark::DoNotOptimize(fit.spline.control_points().data());
  }
  Report(state, ref, fit, options);
}

// A level-2 refinement window: the alm fit at (b), subdivided twice
// (T/4 = 0.05 s), the arm joints freed over [4, 5] s, re-fit with torque.
void BM_RefineWindow(benchmark::State& state, SolverKind solver) {
  const JointTrajectory& ref = Clip(kLead, 0.0);
  MujocoInverseDynamics dynamics(Robot());
  static const FitResult base =
      FitTrajectory(ref, nullptr, Robot(), dynamics, Options(Limits::kVelocityTorque, SolverKind::kAlm));
  FitStart start;
  start.spline = Subdivide(Subdivide(base.spline));
  const CubicSpline& s = start.spline;
  start.free = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(s.num_control_points(), s.num_joints(), false);
  for (int j = 0; j < s.num_joints(); ++j) {
    if (s.joint_names()[j].find("ARM_") == std::string::npos) continue;
    for (int i = 0; i < s.num_control_points(); ++i) {
      const double t = s.t0_s() + (i - 1) * s.knot_period_s();  // centre of the support
      if (t >= 4.0 && t <= 5.0) start.free(i, j) = true;
    }
  }
  FitOptions options = Options(Limits::kVelocityTorque, solver);
  options.knot_period_s = s.knot_period_s();
  FitResult fit;
  for (auto _ : state) {
    fit = FitTrajectory(ref, nullptr, Robot(), dynamics, options, &start);
    benchmark::DoNotOptimize(fit.spline.control_points().data());
  }
  Report(state, ref, fit, options);
}

// Refinement, two levels, after the alm fit: the refits of the alm fit by
// ipopt with torque optimized (refit_solver ipopt) or by alm without torque
// and torque blended back. Time: refinement alone (the extra over the fit).
void BM_Refine(benchmark::State& state, const std::string& path, Limits limits, bool ipopt_refits) {
  const JointTrajectory& ref = Clip(path, 0.0);
  const FitOptions options = Options(limits, SolverKind::kAlm);
  MujocoInverseDynamics dynamics(Robot());
  const FitResult base = FitTrajectory(ref, nullptr, Robot(), dynamics, options);
  RefineOptions refine;
  refine.refit_solver = ipopt_refits ? RefineOptions::RefitSolver::kIpopt : RefineOptions::RefitSolver::kAuto;
  RefineResult result;
  for (auto _ : state) {
    result = Refine(ref, nullptr, Robot(), dynamics, options, refine, base);
    benchmark::DoNotOptimize(result.fit.spline.control_points().data());
  }
  Report(state, ref, result.fit, options);
  int accepted = 0, blended = 0;
  for (const RefineLevel& level : result.levels) {
    accepted += level.accepted;
    blended += level.note.find("blended") != std::string::npos;
  }
  state.counters["rms_base_rad"] = base.stats.rms_error_rad;
  state.counters["levels_kept"] = accepted;
  state.counters["levels_blended"] = blended;
}

#define ODORI_PAIR(name, ...)                                                                             \
  BENCHMARK_CAPTURE(BM_Solve, name##_alm, __VA_ARGS__, SolverKind::kAlm)->Unit(benchmark::kSecond)->Iterations(1); \
  BENCHMARK_CAPTURE(BM_Solve, name##_ipopt, __VA_ARGS__, SolverKind::kIpopt)->Unit(benchmark::kSecond)->Iterations(1)

ODORI_PAIR(lead_14s_vel, kLead, 0.0, Limits::kVelocity);
ODORI_PAIR(follow_14s_vel, kFollow, 0.0, Limits::kVelocity);
ODORI_PAIR(lead_14s_vel_tau, kLead, 0.0, Limits::kVelocityTorque);
ODORI_PAIR(follow_14s_vel_tau, kFollow, 0.0, Limits::kVelocityTorque);
ODORI_PAIR(lead_14s_defaults, kLead, 0.0, Limits::kDefaults);
ODORI_PAIR(follow_14s_defaults, kFollow, 0.0, Limits::kDefaults);
ODORI_PAIR(lead_30s_vel_tau, kLead, 30.0, Limits::kVelocityTorque);
ODORI_PAIR(lead_60s_vel_tau, kLead, 60.0, Limits::kVelocityTorque);
BENCHMARK_CAPTURE(BM_Refine, lead_14s_vel_tau_refine_ipopt, kLead, Limits::kVelocityTorque, true)
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Refine, lead_14s_vel_tau_refine_alm_blend, kLead, Limits::kVelocityTorque, false)
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Refine, lead_14s_defaults_refine_ipopt, kLead, Limits::kDefaults, true)
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Refine, lead_14s_defaults_refine_alm_blend, kLead, Limits::kDefaults, false)
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_RefineWindow, level2_window_alm, SolverKind::kAlm)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_RefineWindow, level2_window_ipopt, SolverKind::kIpopt)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace odori

BENCHMARK_MAIN();
