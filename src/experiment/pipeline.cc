#include "experiment/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <ostream>
#include <string_view>

#include <mujoco/mujoco.h>

#include "experiment/human_skeleton.h"
#include "experiment/performed_level.h"
#include "experiment/plots.h"
#include "experiment/progress.h"
#include "experiment/report_html.h"
#include "experiment/result_files.h"
#include "experiment/results_dir.h"
#include "experiment/results_index.h"
#include "experiment/retarget_report.h"
#include "experiment/servo_torque_caps.h"
#include "experiment/spline_json.h"
#include "experiment/summary.h"
#include "fit/fit.h"
#include "fit/refine.h"
#include "motion/retarget.h"
#include "motion/text_encoding.h"
#include "render/render_replay.h"
#include "render/scene_model.h"
#include "robot/mujoco_inverse_dynamics.h"
#include "robot/robot_model.h"
#include "sim/replay.h"

namespace odori {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << text;
  if (!out) throw std::runtime_error(path + ": write failed");
}

// Keeps the first `duration_s` of the motion (samples 0 .. duration * rate);
// the config bounds duration_s to [kMinDurationSeconds, 24 h].
void Crop(RetargetResult& motion, double duration_s) {
  JointTrajectory& t = motion.trajectory;
  const double wanted = std::floor(duration_s * t.rate_hz + 1e-9) + 1;  // in double: no int overflow
  const int keep = wanted < t.num_samples() ? static_cast<int>(wanted) : t.num_samples();
  if (keep >= t.num_samples()) return;
  t.angles.conservativeResize(keep, Eigen::NoChange);
  for (Eigen::MatrixXd* points : {&motion.hands.right, &motion.hands.left, &motion.elbows.right, &motion.elbows.left})
    if (points->rows() > keep) points->conservativeResize(keep, Eigen::NoChange);
}

void CheckJoints(const ExperimentConfig& config, const std::string& key, const std::vector<std::string>& names,
                 const std::vector<std::string>& model_joints) {
  for (const std::string& name : names) {
    if (std::find(model_joints.begin(), model_joints.end(), name) != model_joints.end()) continue;
    std::string known;
    for (const std::string& m : model_joints) known += (known.empty() ? "" : ", ") + m;
    throw ConfigError(config.origin + ": " + key + ": " + name + " is not a joint of " + config.model + " (joints: " +
                      known + ")");
  }
}

}  // namespace

void ApplyRunModes(ExperimentConfig& config, bool quick, bool no_render) {
  if (quick) {
    config.motion.duration_s = config.motion.duration_s ? std::min(*config.motion.duration_s, config.quick.duration_s)
                                                        : config.quick.duration_s;
    config.render.options.width = config.quick.width;
    config.render.options.height = config.quick.height;
  }
  if (no_render) config.render.enabled = false;
}

namespace {

// Every name in the model (bodies, geoms, joints) reaches summary.json: the
// MJCF's text must be UTF-8 there as everywhere.
void RequireUtf8Names(const RobotModel& robot) {
  const mjModel* m = robot.model();
  for (int start = 0; start < m->nnames;) {
    const std::string_view name(m->names + start);
    if (!IsValidUtf8(name)) throw ModelError(robot.path() + ": the model has a name that is not UTF-8 text");
    start += static_cast<int>(name.size()) + 1;
  }
}

}  // namespace

void ValidateAgainstModel(const ExperimentConfig& config, const std::vector<std::string>& model_joints) {
  CheckJoints(config, "fit.joints", config.fit.joints, model_joints);
  CheckJoints(config, "report.plot_joints", config.report.plot_joints, model_joints);
  if (config.render.enabled) {
    // the scene and camera are config: fail before any work
    SceneSettings settings;
    settings.width = config.render.options.width;
    settings.height = config.render.options.height;
    if (!fs::is_regular_file(config.scene))
      throw ConfigError(config.origin + ": scene = " + config.scene + " must name an existing MJCF scene");
    SceneModel::Load(config.scene, settings).CameraId(config.render.options.camera);
  }
}

RunOutcome RunExperiment(const ExperimentConfig& config, const RunOptions& options) {
  const Clock::time_point start = Clock::now();
  std::unique_ptr<Progress> progress;
  if (options.log)
    progress = std::make_unique<Progress>(*options.log, options.tty,
                                          std::vector<std::pair<std::string, double>>{{"retarget", 5},
                                                                                      {"fit", 45},
                                                                                      {"refine", 25},
                                                                                      {"replay", 10},
                                                                                      {"render", 10},
                                                                                      {"report", 5}});
  auto begin = [&](const char* stage) {
    if (progress) progress->Begin(stage);
    return Clock::now();
  };
  RunRecord record;
  record.config = &config;

  // the model and everything the config names in it
  Clock::time_point t = begin("retarget");
  const RobotModel robot = RobotModel::Load(config.model);
  record.robot = &robot;
  RequireRetargetModel(robot);
  RequireUtf8Names(robot);
  ValidateAgainstModel(config, robot.JointNames());
  const std::string out = options.out_dir.empty() ? (fs::path("results") / config.name).string() : options.out_dir;
  ResultsDir dir(out);

  // retarget: the clip (or the demo) to 200 Hz joint angles
  RetargetOptions retarget_options;
  retarget_options.trim_start_s = config.motion.trim_start_s;
  retarget_options.dialect_file = config.motion.dialect_file;
  retarget_options.hand_opening_rad = config.motion.hand_opening_rad;
  RetargetResult motion = config.motion.source_path.empty()
                              ? MakeDemoDance(robot, retarget_options)
                              : RetargetFile(config.motion.source_path, robot, retarget_options);
  if (config.motion.duration_s) {
    Crop(motion, *config.motion.duration_s);
    ShiftTurnsIntoRange(robot.joints(), &motion.trajectory);  // the turn that suits the kept window
    motion.excess = MeasureExcess(motion.trajectory, robot.joints());
  }
  record.retarget = &motion;
  record.timings_s.emplace_back("retarget", Since(t));

  // fit: level 0 with every limit
  t = begin("fit");
  // the torque the replay's servos must deliver: its D gain at the physics
  // step counts as rotor inertia (robot/mujoco_inverse_dynamics.h)
  MujocoInverseDynamics dynamics(robot, config.replay.physics_dt_s);
  const HandTargets* hands = config.fit.hand.intervals_s.empty() ? nullptr : &motion.hands;
  const FitOptions fit_options = WithServoTorqueCaps(config.fit, robot, config.replay);
  const FitResult base = FitTrajectory(motion.trajectory, hands, robot, dynamics, fit_options);
  record.timings_s.emplace_back("fit", Since(t));

  // refine: hierarchical levels where the fit misses (not for the raw control)
  t = begin("refine");
  RefineResult refined;
  const bool refine = config.refine.levels > 0 && config.fit.solver != SolverKind::kNone && base.infeasible.empty();
  if (refine) {
    refined = Refine(motion.trajectory, hands, robot, dynamics, fit_options, config.refine, base);
    for (const RefineLevel& level : refined.levels) record.refine_level_times_s.push_back(level.time_s);
  }
  record.base_fit = &base;
  record.refine_levels = &refined.levels;
  record.timings_s.emplace_back("refine", Since(t));

  // replay: the final reference on the servoed model. Where the finest
  // level's replay stops and an earlier level's spline completes, the run
  // keeps the finest that HRP-2 performs, and the levels dropped say why.
  t = begin("replay");
  std::vector<const FitResult*> candidates;
  for (auto it = refined.level_fits.rbegin(); it != refined.level_fits.rend(); ++it) candidates.push_back(&*it);
  candidates.push_back(&base);
  if (!config.refine.keep_performed_level) candidates.resize(1);  // the finest alone
  PerformedLevel performed = FinestPerformed(candidates, motion.trajectory, robot, config.replay);
  const int kept = std::max(performed.index, 0);
  for (int k = 0; k < kept; ++k) {
    RefineLevel& level = refined.levels[refined.levels.size() - 1 - k];
    level.accepted = false;
    std::string why;
    for (const std::string& reason : performed.failed[k]) why += (why.empty() ? "" : "; ") + reason;
    level.note = "rejected: HRP-2 does not perform it (" + why + ")" + (level.note.empty() ? "" : "; " + level.note);
  }
  const FitResult& final_fit = *candidates[kept];
  record.final_fit = &final_fit;
  const JointTrajectory reference = SampleSpline(final_fit.spline, motion.trajectory);
  const ReplayResult replay = std::move(performed.replay);
  record.replay = &replay;
  record.pass = performed.index >= 0;  // FinestPerformed judged it (Verdict)
  record.reasons = std::move(performed.reasons);
  record.timings_s.emplace_back("replay", Since(t));

  // the files of DESIGN.md §3 (the report stage), then the plots, which read
  // them and the summary's limits, drawn while the video renders
  t = Clock::now();
  WriteSplineJson(final_fit.spline, dir.File("spline.json"));
  WriteCsv(TrajectoryTable(motion.trajectory), dir.File("reference_raw.csv"));
  WriteCsv(TrajectoryTable(reference), dir.File("reference.csv"));
  WriteCsv(DynamicsTable(final_fit.spline, motion.trajectory, robot.JointNames(), dynamics), dir.File("dynamics.csv"));
  WriteCsv(ReplayTable(replay), dir.File("replay.csv"));
  WriteText(dir.File("config.resolved.yaml"), ResolvedConfigYaml(config));
  WriteText(dir.File("retarget.json"), RetargetJson(motion, ClipName(config)));
  WriteText(dir.File("summary.json"), SummaryJson(record));
  std::optional<PythonScript> plots;
  if (options.plots) plots.emplace(StartPlots(dir.temp_path()));
  const double files_s = Since(t);

  // render: frames, video and contact sheet of the replay
  t = begin("render");
  if (config.render.enabled) {
    RenderInput input;
    input.scene_path = config.scene;
    input.clip_name = ClipName(config);
    input.verdict = record.pass ? "pass" : "fail";
    input.joint_names = replay.joint_names;
    input.time_s = replay.time_s;
    input.actual = replay.actual;
    input.commanded = replay.commanded;
    if (replay.stop) {
      input.stop_time_s = replay.stop->time_s;
      input.stop_joint = replay.stop->joint;
      input.stop_body1 = replay.stop->body1;  // set for a self-contact only
      input.stop_body2 = replay.stop->body2;
    }
    if (config.render.options.draw_skeleton) input.skeleton = HumanSkeleton(motion, robot, replay.time_s);
    record.render = RenderReplay(input, config.render.options, dir.temp_path());
  }
  record.timings_s.emplace_back("render", Since(t));

  // report: wait for the plots, then the summary last
  t = begin("report");
  if (plots) plots->Finish();
  record.timings_s.emplace_back("report", files_s + Since(t));
  record.timings_s.emplace_back("total", Since(start));
  WriteText(dir.File("summary.json"), SummaryJson(record));
  WriteReportHtml(dir.temp_path());  // reads the final summary; part of the renamed directory

  // complete: rename into place, then the index across runs
  dir.Commit();
  RunOutcome outcome;
  outcome.pass = record.pass;
  outcome.reasons = record.reasons;
  outcome.results_dir = dir.final_path();
  if (options.write_index) {
    const fs::path parent = fs::path(dir.final_path()).parent_path();
    outcome.index_path = WriteResultsIndex(parent.empty() ? "." : parent.string());
    WriteResultsIndexHtml(parent.empty() ? "." : parent.string());
  }
  if (progress) progress->Finish(std::string("verdict ") + (record.pass ? "pass" : "fail") + ", results in " + outcome.results_dir);
  return outcome;
}

}  // namespace odori
