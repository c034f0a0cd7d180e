// The self-collision limit's cost (issue 13): the level-0 alm fit at every
// default limit (angle, velocity 1.0, torque 1.0) with the collision margin at
// 1 cm against off, side by side in one run, on windows of the CMU salsa
// clips. Counters: RMS error, min self-distance along the fit, rounds.
//
// Run from the repository root (clips are read as ../shared/mocap/...):
//   build/bench/collision_bench --benchmark_counters_tabular=true
// (wall time: the fit's second thread works in the evaluation callback)
#include <algorithm>
#include <map>
#include <optional>
#include <string>

#include <benchmark/benchmark.h>

#include "fit/fit.h"
#include "motion/retarget.h"
#include "robot/mujoco_inverse_dynamics.h"
#include "salsa_clips.h"

namespace odori {
namespace {

using bench::Robot;

// The first `duration_s` of the clip (trim 0.05 s), cached per window.
const JointTrajectory& Clip(const std::string& path, double duration_s) {
  static std::map<std::pair<std::string, double>, JointTrajectory> cache;
  const auto key = std::make_pair(path, duration_s);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  JointTrajectory ref = bench::RetargetedClip(path);
  const int keep = std::min(ref.num_samples(), static_cast<int>(duration_s * ref.rate_hz) + 1);
  ref.angles = Eigen::MatrixXd(ref.angles.topRows(keep));
  return cache.emplace(key, std::move(ref)).first->second;
}

void BM_Fit(benchmark::State& state, const std::string& path, double duration_s, std::optional<double> margin) {
  const JointTrajectory& ref = Clip(path, duration_s);
  FitOptions options;  // every default limit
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

BENCHMARK_CAPTURE(BM_Fit, lead_4s_off, kLead, 4.0, std::nullopt)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_Fit, lead_4s_collision, kLead, 4.0, 0.01)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_Fit, follow_4s_off, kFollow, 4.0, std::nullopt)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_Fit, follow_4s_collision, kFollow, 4.0, 0.01)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_Fit, lead_14s_off, kLead, 14.2, std::nullopt)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_Fit, lead_14s_collision, kLead, 14.2, 0.01)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_Fit, follow_14s_off, kFollow, 14.2, std::nullopt)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_Fit, follow_14s_collision, kFollow, 14.2, 0.01)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
}  // namespace odori

BENCHMARK_MAIN();
