#include "experiment/commands.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "experiment/config.h"
#include "experiment/csv_table.h"
#include "experiment/report_html.h"
#include "experiment/result_files.h"
#include "experiment/results_dir.h"
#include "experiment/retarget_report.h"
#include "motion/retarget.h"
#include "motion/text_encoding.h"
#include "render/render_replay.h"
#include "robot/joint_table_report.h"
#include "robot/robot_model.h"

namespace odori {

namespace fs = std::filesystem;

int RunRetargetCommand(const RetargetCommandOptions& options) {
  const std::string model =
      options.model ? *options.model : (fs::path(SourceRoot()) / "models" / "hrp2_upper.xml").string();
  const RobotModel robot = RobotModel::Load(model);
  RetargetOptions retarget;
  if (options.trim_s) retarget.trim_start_s = *options.trim_s;
  const bool demo = options.clip == kBuiltinDemo;  // a clip is checked where it is read (ParseBvhFile)
  if (!IsValidUtf8(options.clip))
    throw MotionInputError(options.clip + ": the clip's path is not UTF-8 (retarget.json names it)");
  const RetargetResult motion = demo ? MakeDemoDance(robot, retarget) : RetargetFile(options.clip, robot, retarget);

  // write both files next to each other, the directory created on demand
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (!fs::is_directory(options.out_dir))
    throw OutputDirError(options.out_dir + ": cannot create the output directory" + (ec ? ": " + ec.message() : ""));
  WriteCsv(TrajectoryTable(motion.trajectory), (fs::path(options.out_dir) / "reference_raw.csv").string());
  const std::string clip = demo ? options.clip : fs::path(options.clip).filename().string();
  std::ofstream out(fs::path(options.out_dir) / "retarget.json", std::ios::binary);
  out << RetargetJson(motion, clip);
  if (!out) throw std::runtime_error(options.out_dir + "/retarget.json: write failed");
  return motion.trajectory.num_samples();
}

int RunRenderCommand(const RenderCommandOptions& options) {
  const fs::path dir(options.results_dir);
  if (!fs::is_directory(dir)) throw ConfigError(options.results_dir + ": not a results directory (no such directory)");
  for (const char* file : {"config.resolved.yaml", "replay.csv", "summary.json"})
    if (!fs::is_regular_file(dir / file))
      throw ConfigError(options.results_dir + ": not a finished run (" + file + " is missing)");

  // what ran, how it replayed, and its verdict
  const ExperimentConfig config = LoadConfig((dir / "config.resolved.yaml").string());
  const ReplayTrack track = ReadReplayCsv((dir / "replay.csv").string());
  nlohmann::json summary;
  try {
    std::ifstream in(dir / "summary.json");
    summary = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw ConfigError((dir / "summary.json").string() + ": not valid JSON: " + e.what());
  }

  RenderInput input;
  input.scene_path = config.scene;
  input.clip_name = summary.value("clip", std::string());
  input.verdict = summary.value("verdict", std::string());
  input.joint_names = track.joint_names;
  input.time_s = track.time_s;
  input.actual = track.actual;
  input.commanded = track.commanded;
  if (summary.contains("replay") && summary["replay"].contains("stop") && summary["replay"]["stop"].is_object()) {
    input.stop_time_s = summary["replay"]["stop"].value("time_s", 0.0);
    input.stop_joint = summary["replay"]["stop"].value("joint", std::string());
    input.stop_body1 = summary["replay"]["stop"].value("body1", std::string());  // a self-contact
    input.stop_body2 = summary["replay"]["stop"].value("body2", std::string());
  }
  RenderOptions render = config.render.options;
  if (options.camera) render.camera = *options.camera;
  if (options.width) render.width = *options.width;
  if (options.height) render.height = *options.height;
  const int frames = RenderReplay(input, render, dir.string()).frames;
  WriteReportHtml(dir.string());  // the page shows the new video and contact sheet
  return frames;
}

void RunModelInfoCommand(const std::string& model_path, std::ostream& out) {
  PrintJointTable(RobotModel::Load(model_path), out);
}

}  // namespace odori
