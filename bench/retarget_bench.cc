// Parse + retarget of real BVH clips (run from the repository root, which
// holds models/ and sits beside ../shared/mocap).
//   retarget_bench                      Google Benchmark timings
//   retarget_bench --clip_report        per clip: frames at 200 Hz, per arm
//                                       joint peak velocity / limit, the
//                                       share of samples outside the range,
//                                       the largest excess, the span (max -
//                                       min: a winding joint spans turns) and
//                                       the steps > pi (0: continuous)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "motion/bvh.h"
#include "motion/retarget.h"

namespace {

constexpr char kModel[] = "models/hrp2_upper.xml";
constexpr char kBandaiDance[] = "../shared/mocap/bandai1_dance-short_normal_001.bvh";

struct Clip {
  const char* file;
  double trim_s;  // the CMU files ramp in from another pose
};
constexpr Clip kClips[] = {{"cmu_60_12_salsa_lead.bvh", 0.05},
                           {"cmu_61_12_salsa_follow.bvh", 0.05},
                           {"bandai1_dance-short_normal_001.bvh", 0.0},
                           {"bandai1_byebye_happy_001.bvh", 0.0},
                           {"bandai2_raise-up-both-hands_active_001.bvh", 0.0}};

const odori::RobotModel& Robot() {
  static const odori::RobotModel robot = odori::RobotModel::Load(kModel);
  return robot;
}

void BM_ParseBandaiDance(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(odori::ParseBvhFile(kBandaiDance));
}
BENCHMARK(BM_ParseBandaiDance)->Unit(benchmark::kMillisecond);

// The Bandai clip with its rows repeated state.range(0) times: parse time
// must grow linearly (Google Benchmark fits the complexity).
void BM_ParseRepeatedRows(benchmark::State& state) {
  std::ifstream in(kBandaiDance);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const size_t frames_at = text.find("Frames:");
  const size_t rows_at = text.find('\n', text.find("Frame Time:")) + 1;
  const int frames = std::stoi(text.substr(frames_at + 7));
  std::string big = text.substr(0, frames_at) + "Frames: " + std::to_string(frames * state.range(0)) + "\n" +
                    text.substr(text.find("Frame Time:"), rows_at - text.find("Frame Time:"));
  for (int i = 0; i < state.range(0); ++i) big += text.substr(rows_at);
  for (auto _ : state) benchmark::DoNotOptimize(odori::ParseBvhString(big, "repeated.bvh"));
  state.SetComplexityN(state.range(0));
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(big.size()));
}
BENCHMARK(BM_ParseRepeatedRows)->RangeMultiplier(2)->Range(1, 8)->Unit(benchmark::kMillisecond)->Complexity();

void BM_ParseAndRetargetBandaiDance(benchmark::State& state) {
  const odori::RobotModel& robot = Robot();
  for (auto _ : state)
    benchmark::DoNotOptimize(odori::RetargetFile(kBandaiDance, robot, odori::RetargetOptions()));
}
BENCHMARK(BM_ParseAndRetargetBandaiDance)->Unit(benchmark::kMillisecond);

void BM_ParseAndRetargetCmuSalsa(benchmark::State& state) {
  const odori::RobotModel& robot = Robot();
  odori::RetargetOptions options;
  options.trim_start_s = 0.05;
  for (auto _ : state)
    benchmark::DoNotOptimize(odori::RetargetFile("../shared/mocap/cmu_60_12_salsa_lead.bvh", robot, options));
}
BENCHMARK(BM_ParseAndRetargetCmuSalsa)->Unit(benchmark::kMillisecond);

int ClipReport() {
  for (const Clip& clip : kClips) {
    odori::RetargetOptions options;
    options.trim_start_s = clip.trim_s;
    const odori::RetargetResult r =
        odori::RetargetFile(std::string("../shared/mocap/") + clip.file, Robot(), options);
    std::printf("%s: dialect %s, %d frames at %.4g Hz, trim %.2f s -> %d frames at 200 Hz\n", clip.file,
                r.dialect.c_str(), r.source_frames, r.source_rate_hz, clip.trim_s,
                r.trajectory.num_samples());
    std::printf("  %-12s %12s %10s %12s %10s %6s\n", "joint", "peak/limit", "outside", "excess_rad",
                "span_rad", "turns");
    for (const odori::JointExcess& e : r.excess) {
      if (e.joint.find("ARM") == std::string::npos || e.joint.back() == '6') continue;
      const Eigen::VectorXd q = r.trajectory.angles.col(r.trajectory.JointIndex(e.joint));
      std::printf("  %-12s %12.2f %9.1f%% %12.3f %10.2f %6d\n", e.joint.c_str(),
                  e.peak_velocity / e.velocity_limit, 100.0 * e.fraction_outside_range, e.range_excess_rad,
                  q.maxCoeff() - q.minCoeff(), e.turn_steps);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--clip_report") == 0) return ClipReport();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
