// The self-collision limit's cost (issue 13): the level-0 alm fit at every
// default limit (angle, velocity 1.0, torque 1.0) with the collision margin at
// 1 cm against off, side by side in one run, on the five clips of
// ../shared/mocap as their experiments cut them (and the salsa lead's first
// 4 s). Counters: RMS error, min self-distance along the fit, rounds. And
// the certificate alone with and without its self-collision check.
//
// Run from the repository root (clips are read as ../shared/mocap/...):
//   build/bench/collision_bench --benchmark_counters_tabular=true
// (wall time: the fit's second thread works in the evaluation callback)
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>
#include <string>

#include <benchmark/benchmark.h>

#include "fit/fit.h"
#include "motion/retarget.h"
#include "robot/mujoco_inverse_dynamics.h"
#include "salsa_clips.h"

namespace odori {
namespace {

using bench::Robot;

// `duration_s` of the clip from `trim_start_s` (the whole clip when longer),
// as the pipeline cuts it; cached per window.
const JointTrajectory& Clip(const std::string& path, double trim_start_s, double duration_s) {
  static std::map<std::tuple<std::string, double, double>, JointTrajectory> cache;
  const auto key = std::make_tuple(path, trim_start_s, duration_s);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  JointTrajectory ref = bench::RetargetedClip(path, trim_start_s);
  const int keep = static_cast<int>(std::min<double>(ref.num_samples(), std::floor(duration_s * ref.rate_hz) + 1));
  ref.angles = Eigen::MatrixXd(ref.angles.topRows(keep));
  ShiftTurnsIntoRange(Robot().joints(), &ref);
  return cache.emplace(key, std::move(ref)).first->second;
}

void BM_Fit(benchmark::State& state, const std::string& path, double trim_start_s, double duration_s,
            std::optional<double> margin) {
  const JointTrajectory& ref = Clip(path, trim_start_s, duration_s);
  FitOptions options;  // every default limit
  options.solver = SolverKind::kAlm;
  options.limits.collision_margin_m = margin;
  MujocoInverseDynamics dynamics(Robot(), 0.001);  // as the pipeline: the replay's 1 ms step
  FitResult fit;
  for (auto _ : state) {
    fit = FitTrajectory(ref, nullptr, Robot(), dynamics, options);
    benchmark::DoNotOptimize(fit.spline.control_points().data());
  }
  state.counters["clip_s"] = ref.duration_s();
  state.counters["rms_rad"] = fit.stats.rms_error_rad;
  state.counters["min_dist_mm"] = 1000.0 * fit.certificate.collision.min_distance_m;
  state.counters["outer"] = fit.stats.outer_iterations;
  state.counters["certified"] = fit.certificate.all_met && fit.infeasible.empty();
}

constexpr char kLead[] = "../shared/mocap/cmu_60_12_salsa_lead.bvh";
constexpr char kFollow[] = "../shared/mocap/cmu_61_12_salsa_follow.bvh";
constexpr char kByebye[] = "../shared/mocap/bandai1_byebye_happy_001.bvh";
constexpr char kRaiseHands[] = "../shared/mocap/bandai2_raise-up-both-hands_active_001.bvh";
constexpr char kDance[] = "../shared/mocap/bandai1_dance-short_normal_001.bvh";

// The certificate alone (CertifySpline) of the lead, looped to `duration_s`
// (0: the clip), fitted by `solver` at every default limit (none: the
// least-squares spline, deep in self-contact), with the self-collision check
// or without: what every fit, level and blend pays.
void BM_Certify(benchmark::State& state, double duration_s, SolverKind solver, bool collision) {
  const JointTrajectory& ref = bench::LoopedClip(kLead, duration_s);
  FitOptions options;  // every default limit
  options.solver = solver;
  MujocoInverseDynamics dynamics(Robot(), 0.001);
  const FitResult fit = FitTrajectory(ref, nullptr, Robot(), dynamics, options);
  Certificate cert;
  for (auto _ : state) {
    cert = CertifySpline(fit.spline, Robot(), dynamics, options.limits, ref.rate_hz, collision);
    benchmark::DoNotOptimize(cert.all_met);
  }
  state.counters["clip_s"] = ref.duration_s();
  state.counters["pairs_near"] = static_cast<double>(cert.collision.pairs.size());
  state.counters["min_dist_mm"] = 1000.0 * cert.collision.min_distance_m;
  state.counters["between_mm"] = 1000.0 * cert.collision.between_samples_bound_m;
}

#define ODORI_CERTIFY_PAIR(name, duration, solver)                                                          \
  BENCHMARK_CAPTURE(BM_Certify, name##_no_collision, duration, solver, false)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(BM_Certify, name##_collision, duration, solver, true)->Unit(benchmark::kMillisecond)

ODORI_CERTIFY_PAIR(lead_14s_least_squares, 0.0, SolverKind::kNone);
ODORI_CERTIFY_PAIR(lead_60s_least_squares, 60.0, SolverKind::kNone);
ODORI_CERTIFY_PAIR(lead_14s_ipopt_fit, 0.0, SolverKind::kIpopt);

// each clip as its experiment cuts it, off against a 1 cm margin, side by side
#define ODORI_CLIP_PAIR(name, path, trim, duration)                                                       \
  BENCHMARK_CAPTURE(BM_Fit, name##_off, path, trim, duration, std::nullopt)                             \
      ->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();                  \
  BENCHMARK_CAPTURE(BM_Fit, name##_collision, path, trim, duration, 0.01)                               \
      ->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime()

ODORI_CLIP_PAIR(lead_4s, kLead, 0.05, 4.0);
ODORI_CLIP_PAIR(salsa_lead_14s, kLead, 0.05, 1e9);
ODORI_CLIP_PAIR(salsa_follow_14s, kFollow, 0.05, 1e9);
ODORI_CLIP_PAIR(byebye_7s, kByebye, 0.0, 1e9);
ODORI_CLIP_PAIR(raise_hands, kRaiseHands, 0.0, 1e9);
ODORI_CLIP_PAIR(dance_9_29s, kDance, 9.0, 20.0);

}  // namespace
}  // namespace odori

BENCHMARK_MAIN();
