// Replay speed on models/hrp2_upper.xml: simulated seconds per second
// (counter "realtime_x"; target >= 50). The reference is a 20 s gentle dance
// of every joint inside its limits, so the replay runs to the end.
// "/real_time" runs divide by wall time (the target's figure); the others by
// the process's CPU time, which stays meaningful on a loaded machine.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "robot/robot_model.h"
#include "sim/replay.h"

namespace odori {
namespace {

constexpr double kDanceSeconds = 20.0;

const RobotModel& Hrp2() {
  static const RobotModel robot = RobotModel::Load(std::string(ODORI_SOURCE_DIR) + "/" + kDefaultModelPath);
  return robot;
}

// every joint swings around its mid-range by 15 % of its range, at 0.3-0.7 Hz
JointTrajectory GentleDance(const RobotModel& robot) {
  JointTrajectory trajectory;
  trajectory.joint_names = robot.JointNames();
  const int samples = static_cast<int>(kDanceSeconds * trajectory.rate_hz) + 1;
  trajectory.angles.resize(samples, robot.num_joints());
  for (int j = 0; j < robot.num_joints(); ++j) {
    const JointInfo& joint = robot.joints()[j];
    const double mid = 0.5 * (joint.range_lower + joint.range_upper);
    const double amplitude = 0.15 * joint.range();
    const double omega = 2.0 * M_PI * (0.3 + 0.4 * j / robot.num_joints());
    for (int r = 0; r < samples; ++r) {
      const double t = trajectory.time(r);
      // start at rest: the swing fades in over the first second
      const double fade = t < 1.0 ? 0.5 * (1.0 - std::cos(M_PI * t)) : 1.0;
      trajectory.angles(r, j) = mid + fade * amplitude * std::sin(omega * t);
    }
  }
  return trajectory;
}

void RunReplay(benchmark::State& state, const ReplayOptions& options) {
  const RobotModel& robot = Hrp2();
  const JointTrajectory dance = GentleDance(robot);
  double simulated = 0.0;
  for (auto _ : state) {
    const ReplayResult result = Replay(robot, dance, options);
    if (!result.completed) {
      state.SkipWithError(
          ("the benchmark dance did not complete: " + result.stop->joint + " " + result.stop->reason)
              .c_str());
      return;
    }
    simulated += result.simulated_s;
    benchmark::DoNotOptimize(result.actual.data());
  }
  state.counters["realtime_x"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

void BM_ReplayHrp2Linear(benchmark::State& state) { RunReplay(state, ReplayOptions()); }
BENCHMARK(BM_ReplayHrp2Linear)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReplayHrp2Linear)->Unit(benchmark::kMillisecond);

void BM_ReplayHrp2NoSelfCollision(benchmark::State& state) {
  ReplayOptions options;
  options.self_collision = false;
  RunReplay(state, options);
}
BENCHMARK(BM_ReplayHrp2NoSelfCollision)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReplayHrp2Hold(benchmark::State& state) {
  ReplayOptions options;
  options.interpolation = CommandInterpolation::kHold;
  RunReplay(state, options);
}
BENCHMARK(BM_ReplayHrp2Hold)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace odori

BENCHMARK_MAIN();
