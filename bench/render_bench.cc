// Frames per second of RenderReplay end to end: drawing with OSMesa
// (llvmpipe), PNG frames, video.mp4 through ffmpeg/libx264 and the contact
// sheet, on scenes/stage.xml with a moving robot and its ghost.
// Run from the repository root: build-render/bench/render_bench
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "render/render_replay.h"

namespace odori {
namespace {

constexpr char kScene[] = "scenes/stage.xml";
constexpr double kClipSeconds = 10.0;  // 301 frames at 30 fps, a short dance
constexpr double kRateHz = 200.0;

// CPU time of this process and its waited-for children (ffmpeg) [s].
double CpuSeconds() {
  double total = 0.0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage usage;
    getrusage(who, &usage);
    total += usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
             1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  }
  return total;
}

// Every hinge of the scene swinging with its own phase; the command leads.
RenderInput MovingInput() {
  char error[1000] = "";
  mjModel* m = mj_loadXML(kScene, nullptr, error, sizeof(error));
  if (m == nullptr) throw std::runtime_error(std::string(kScene) + ": " + error);
  RenderInput input;
  input.scene_path = kScene;
  input.clip_name = "bench_swing";
  input.verdict = "pass";
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] == mjJNT_HINGE) input.joint_names.push_back(mj_id2name(m, mjOBJ_JOINT, j));
  const int n = static_cast<int>(kClipSeconds * kRateHz) + 1;
  const int nj = static_cast<int>(input.joint_names.size());
  input.time_s.resize(n);
  input.actual.resize(n, nj);
  input.commanded.resize(n, nj);
  for (int i = 0; i < n; ++i) {
    const double t = i / kRateHz;
    input.time_s(i) = t;
    for (int j = 0; j < nj; ++j) {
      const int id = mj_name2id(m, mjOBJ_JOINT, input.joint_names[j].c_str());
      const double mid = 0.5 * (m->jnt_range[2 * id] + m->jnt_range[2 * id + 1]);
      const double amp = 0.3 * (m->jnt_range[2 * id + 1] - m->jnt_range[2 * id]);
      input.actual(i, j) = mid + amp * std::sin(2.0 * t + j);
      input.commanded(i, j) = mid + amp * std::sin(2.0 * t + j + 0.3);
    }
  }
  mj_deleteModel(m);
  return input;
}

void BM_RenderReplay(benchmark::State& state) {
  const RenderInput input = MovingInput();
  RenderOptions options;
  options.width = static_cast<int>(state.range(0));
  options.height = static_cast<int>(state.range(1));
  options.threads = static_cast<int>(state.range(2));
  options.camera = "three_quarter";
  // outputs: 0 draw only, 1 + PNG frames, 2 + video.mp4 and contact sheet (all, the default)
  const int outputs = static_cast<int>(state.range(3));
  // quality: 0 the defaults (no shadows, no reflections), 1 shadows and reflections on
  options.shadows = state.range(4) != 0;
  options.reflections = state.range(4) != 0;
  options.write_frames = outputs >= 1;
  options.write_video = outputs >= 2;
  options.write_contact_sheet = outputs >= 2;
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("odori_render_bench_" + std::to_string(getpid()));
  std::filesystem::create_directories(out);
  int frames = 0;
  const double cpu_start = CpuSeconds();
  for (auto _ : state) {
    const RenderStats stats = RenderReplay(input, options, out.string());
    frames += stats.frames;
  }
  std::filesystem::remove_all(out);
  // fps is wall clock; cpu_ms_per_frame counts every thread and ffmpeg, so
  // 2000 / cpu_ms_per_frame bounds the fps on two otherwise idle cores
  state.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_frame"] = 1000.0 * (CpuSeconds() - cpu_start) / frames;
  state.counters["frames"] = frames / static_cast<double>(state.iterations());
  const char* kOutputs[] = {"draw only", "draw+png", "draw+png+mp4+sheet"};
  state.SetLabel(std::string(kOutputs[outputs]) + ", " + std::to_string(options.width) + "x" +
                 std::to_string(options.height) + ", " + std::to_string(options.threads) +
                 " render thread(s), offsamples " + std::to_string(options.offscreen_samples) + ", shadows " +
                 (options.shadows ? "on " + std::to_string(options.shadow_size) : std::string("off")) +
                 ", reflections " + (options.reflections ? "on" : "off") + ", x264 " + options.x264_preset +
                 " crf " + std::to_string(options.x264_crf) + ", png level " +
                 std::to_string(options.png_compression));
}
BENCHMARK(BM_RenderReplay)
    ->ArgNames({"width", "height", "threads", "outputs", "quality"})
    ->Args({640, 480, 2, 2, 0})
    ->Args({1280, 720, 2, 2, 0})
    ->Args({640, 480, 2, 2, 1})
    ->Args({1280, 720, 2, 2, 1})
    ->Args({640, 480, 1, 2, 0})
    ->Args({640, 480, 2, 0, 0})
    ->Args({640, 480, 2, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// The fixed cost of a render: scene load, two contexts (textures, fonts,
// shader compilation), ffmpeg start and finish, for a single frame.
void BM_RenderStartup(benchmark::State& state) {
  const RenderInput input = MovingInput();
  RenderOptions options;
  options.width = static_cast<int>(state.range(0));
  options.height = static_cast<int>(state.range(1));
  options.camera = "three_quarter";
  options.max_duration_s = 0.0;
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("odori_render_bench_" + std::to_string(getpid()));
  std::filesystem::create_directories(out);
  for (auto _ : state) RenderReplay(input, options, out.string());
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_RenderStartup)
    ->ArgNames({"width", "height"})
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace
}  // namespace odori

BENCHMARK_MAIN();
