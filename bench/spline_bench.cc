// Spline kernels and hierarchical refinement (run from the repository root,
// which holds models/ and sits beside ../shared/mocap).
//   spline_bench                   Google Benchmark timings
//   spline_bench --refine_report   per clip of ../shared/mocap, fit (alm, velocity 0.8,
//                                  torque 1.0 on every joint but the hands) and two
//                                  levels of refinement: RMS / max error per
//                                  level, windows, free control points, times
//   spline_bench --refine_report --no_torque   the same without the torque limit
//   spline_bench --refine_report --outer=N     fit.max_outer_iterations = N
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#include "fit/detectors.h"
#include "fit/refine.h"
#include "motion/retarget.h"
#include "robot/mujoco_inverse_dynamics.h"
#include "spline/sample_weights.h"
#include "spline/spline_extrema.h"
#include "spline/subdivide.h"

namespace {

constexpr char kModel[] = "models/hrp2_upper.xml";
// The five clips of ../shared/mocap, as the experiments cut them: the CMU
// files ramp in from another pose; the Bandai dancer stands still for 9 s.
struct Clip {
  const char* file;
  double trim_s;
  double duration_s;  // 0: to the end
};
constexpr Clip kClips[] = {{"cmu_60_12_salsa_lead.bvh", 0.05, 0.0},
                           {"cmu_61_12_salsa_follow.bvh", 0.05, 0.0},
                           {"bandai1_dance-short_normal_001.bvh", 9.0, 20.0},
                           {"bandai1_byebye_happy_001.bvh", 0.0, 0.0},
                           {"bandai2_raise-up-both-hands_active_001.bvh", 0.0, 0.0}};

// 60 s of 12 joints at T = 0.2 s
odori::CubicSpline RandomSpline(double seconds) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const int m = static_cast<int>(seconds / 0.2) + 3;
  Eigen::MatrixXd p(m, 12);
  for (int i = 0; i < p.size(); ++i) p.data()[i] = d(rng);
  std::vector<std::string> names;
  for (int j = 0; j < 12; ++j) names.push_back("J" + std::to_string(j));
  return odori::CubicSpline(0.0, 0.2, names, p);
}

void BM_EvaluateSamples60s(benchmark::State& state) {
  const odori::CubicSpline s = RandomSpline(60.0);
  const auto w = odori::ComputeSampleWeights(s, 0.0, 200.0, 12001);
  for (auto _ : state) benchmark::DoNotOptimize(odori::EvaluateSamples(s, w, odori::Derivative::kVelocity));
}
BENCHMARK(BM_EvaluateSamples60s)->Unit(benchmark::kMicrosecond);

void BM_ExactVelocityPeaks60s(benchmark::State& state) {
  const odori::CubicSpline s = RandomSpline(60.0);
  for (auto _ : state) {
    for (int j = 0; j < s.num_joints(); ++j) benchmark::DoNotOptimize(odori::VelocityPeak(s, j));
  }
}
BENCHMARK(BM_ExactVelocityPeaks60s)->Unit(benchmark::kMicrosecond);

void BM_Subdivide60s(benchmark::State& state) {
  const odori::CubicSpline s = RandomSpline(60.0);
  for (auto _ : state) benchmark::DoNotOptimize(odori::Subdivide(s));
}
BENCHMARK(BM_Subdivide60s)->Unit(benchmark::kMicrosecond);

void BM_DensityDetector60s(benchmark::State& state) {
  odori::JointTrajectory ref;
  const odori::CubicSpline s = RandomSpline(60.0);
  ref.joint_names = s.joint_names();
  ref.angles = odori::EvaluateSamples(s, odori::ComputeSampleWeights(s, 0.0, 200.0, 12001));
  for (auto _ : state) benchmark::DoNotOptimize(odori::DetectDensity(ref, ref.joint_names, odori::DensityOptions()));
}
BENCHMARK(BM_DensityDetector60s)->Unit(benchmark::kMillisecond);

int RefineReport(bool torque, int outer) {
  const odori::RobotModel robot = odori::RobotModel::Load(kModel);
  odori::MujocoInverseDynamics dynamics(robot);
  odori::FitOptions options;
  options.solver = odori::SolverKind::kAlm;  // the figures this report gave
  // fit.joints default: every joint but the hands (arms, chest, head), so the
  // certificate covers every joint it reports
  options.limits.velocity_scale = 0.8;
  if (outer > 0) options.max_outer_iterations = outer;
  if (torque) {
    options.limits.torque_scale = 1.0;
  } else {
    options.limits.torque_scale.reset();
  }
  std::printf("limits: velocity 0.8, torque %s, every joint but the hands\n", torque ? "1.0" : "off");
  for (const Clip& c : kClips) {
    const char* clip = c.file;
    odori::RetargetOptions retarget;
    retarget.trim_start_s = c.trim_s;
    odori::RetargetResult r = odori::RetargetFile(std::string("../shared/mocap/") + clip, robot, retarget);
    if (c.duration_s > 0.0) {
      const int keep = static_cast<int>(c.duration_s * r.trajectory.rate_hz) + 1;
      r.trajectory.angles = r.trajectory.angles.topRows(std::min<int>(keep, r.trajectory.num_samples())).eval();
      odori::ShiftTurnsIntoRange(robot.joints(), &r.trajectory);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const odori::FitResult base = odori::FitTrajectory(r.trajectory, nullptr, robot, dynamics, options);
    const auto t1 = std::chrono::steady_clock::now();
    const odori::RefineResult refined =
        odori::Refine(r.trajectory, nullptr, robot, dynamics, options, odori::RefineOptions(), base);
    const auto t2 = std::chrono::steady_clock::now();
    std::printf("%s (%.1f s): level 0 fit %.2f s, rms %.4f max %.4f rad, certified %s\n", clip,
                r.trajectory.duration_s(), std::chrono::duration<double>(t1 - t0).count(), base.stats.rms_error_rad,
                base.stats.max_error_rad, base.certificate.all_met ? "yes" : "NO");
    for (const odori::RefineLevel& level : refined.levels) {
      int error = 0, density = 0, both = 0;
      for (const odori::RefineWindow& w : level.windows) {
        error += w.cause == "error";
        density += w.cause == "density";
        both += w.cause == "error+density";
      }
      std::printf("  level %d (T=%.3f s): %zu windows (error %d, density %d, both %d), %d free control points, "
                  "rms %.4f -> %.4f, max %.4f -> %.4f rad, %.2f s, %s %s\n",
                  level.level, level.knot_period_s, level.windows.size(), error, density, both,
                  level.free_control_points, level.rms_error_before_rad, level.rms_error_after_rad,
                  level.max_error_before_rad, level.max_error_after_rad, level.time_s,
                  level.accepted ? "accepted" : "REJECTED", level.note.c_str());
    }
    std::printf("  refinement extra time %.2f s; final certified %s\n",
                std::chrono::duration<double>(t2 - t1).count(), refined.fit.certificate.all_met ? "yes" : "NO");
    for (const odori::Violation& v : refined.fit.certificate.violations) std::printf("    %s\n", odori::ViolationText(v).c_str());
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bool torque = true;
  int outer = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no_torque") == 0) torque = false;
    if (std::strncmp(argv[i], "--outer=", 8) == 0) outer = std::atoi(argv[i] + 8);
  }
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--refine_report") == 0) return RefineReport(torque, outer);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
