#include "experiment/summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "experiment/number_format.h"
#include "sim/stop_rule.h"

namespace odori {
namespace {

using Json = nlohmann::ordered_json;

Json Optional(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

Json Check(const LimitCheck& c) {
  if (!c.enabled) return nullptr;
  return Json{{"peak", c.peak}, {"limit", c.limit}, {"ratio", c.ratio}, {"time_s", c.time_s}, {"met", c.met}};
}

// A number, or null where it is not finite (JSON has no infinity).
Json Finite(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json ViolationJson(const Violation& v) {
  return Json{{"subject", v.subject}, {"kind", LimitKindName(v.kind)}, {"peak", v.peak},   {"limit", v.limit},
              {"ratio", Finite(v.ratio)}, {"time_s", v.time_s},        {"text", ViolationText(v)}};
}

Json Ratio(const LimitCheck& c) { return c.enabled ? Json(c.ratio) : Json(nullptr); }

std::string Fixed(double v, int digits) { return FormatFixed(v, digits); }

}  // namespace

std::string ClipName(const ExperimentConfig& config) {
  if (config.motion.source_path.empty()) return config.motion.source;
  return std::filesystem::path(config.motion.source_path).filename().string();
}

bool Verdict(const FitResult& fit, const ReplayResult& replay, std::vector<std::string>* reasons) {
  std::vector<std::string> why;
  for (const std::string& line : fit.infeasible) why.push_back(line);
  for (const Violation& v : fit.certificate.violations) {
    // the fit already lists a violation its solver missed as infeasible
    if (std::find(fit.solver_missed.begin(), fit.solver_missed.end(), v) == fit.solver_missed.end())
      why.push_back("limit not certified: " + ViolationText(v));
  }
  if (!fit.certificate.all_met && fit.certificate.violations.empty()) why.push_back("certificate: a limit is not met");
  if (!replay.completed) {
    if (replay.stop) {
      const StopEvent& s = *replay.stop;
      if (s.reason == kStopReasonSelfContact)
        why.push_back("self-contact: " + s.body1 + " with " + s.body2 + " at t=" + Fixed(s.time_s, 3) + " s");
      else if (s.joint.empty())
        why.push_back("replay stopped at t=" + Fixed(s.time_s, 3) + " s: " + s.reason);
      else
        why.push_back("servo stop: " + s.joint + " " + s.reason + " " + Fixed(s.error_rad, 4) + " rad > threshold " +
                      Fixed(s.threshold_rad, 4) + " rad at t=" + Fixed(s.time_s, 3) + " s");
    } else {
      why.push_back("replay did not complete");
    }
  }
  const bool pass = why.empty();
  if (reasons) *reasons = why;
  return pass;
}

std::string SummaryJson(const RunRecord& r) {
  const ExperimentConfig& config = *r.config;
  const FitResult& fit = *r.final_fit;
  const FitResult& base = *r.base_fit;
  const ReplayResult& replay = *r.replay;
  Json j;
  j["format"] = "odori-summary/1";
  j["name"] = config.name;
  j["description"] = config.description;
  j["expect"] = config.expect_pass ? "pass" : "fail";
  j["verdict"] = r.pass ? "pass" : "fail";
  j["reasons"] = r.reasons;
  j["clip"] = ClipName(config);

  // the motion as used
  const JointTrajectory& reference = r.retarget->trajectory;
  j["motion"] = {{"source", ClipName(config)},
                 {"dialect", r.retarget->dialect},
                 {"source_rate_hz", r.retarget->source_rate_hz},
                 {"source_frames", r.retarget->source_frames},
                 {"trim_start_s", config.motion.trim_start_s},
                 {"duration_s", reference.duration_s()},
                 {"rate_hz", reference.rate_hz},
                 {"samples", reference.num_samples()}};

  // the fit: final figures plus the level-0 solve
  Json f;
  f["solver"] = SolverName(config.fit.solver);
  f["rms_error_rad"] = fit.stats.rms_error_rad;
  f["max_error_rad"] = fit.stats.max_error_rad;
  f["outer_iterations"] = base.stats.outer_iterations;
  f["inner_iterations"] = base.stats.inner_iterations;
  f["converged"] = base.stats.converged;
  f["knot_period_s"] = fit.spline.knot_period_s();
  f["base_knot_period_s"] = config.fit.knot_period_s;
  f["control_points"] = fit.spline.num_control_points();
  f["level0_rms_error_rad"] = base.stats.rms_error_rad;
  f["level0_max_error_rad"] = base.stats.max_error_rad;
  f["feasible"] = fit.infeasible.empty();
  f["infeasible"] = fit.infeasible;
  f["message"] = base.stats.message;
  j["fit"] = f;

  // limits: ratios for tools, then the certificate's details
  Json limits = Json::object();
  Json cert_joints = Json::object();
  for (const JointCertificate& c : fit.certificate.joints) {
    limits[c.joint] = {{"angle", Ratio(c.angle)},
                       {"velocity", Ratio(c.velocity)},
                       {"acceleration", Ratio(c.acceleration)},
                       {"torque", Ratio(c.torque)}};
    cert_joints[c.joint] = {{"angle", Check(c.angle)},
                            {"angle_margin_rad", c.angle_margin_rad},
                            {"velocity", Check(c.velocity)},
                            {"acceleration", Check(c.acceleration)},
                            {"torque", Check(c.torque)}};
  }
  const CollisionCheck& cc = fit.certificate.collision;
  const Json margin = cc.enabled ? Json(cc.margin_m) : Json(nullptr);
  // the closest pair; the certificate adds its settings and every pair
  const Json closest = {{"min_distance_m", cc.min_distance_m},
                        {"margin_m", margin},
                        {"pair", cc.pair},
                        {"time_s", cc.time_s},
                        {"between_samples_bound_m", cc.between_samples_bound_m},
                        {"met", cc.met}};
  limits["collision"] = closest;
  Json pairs = Json::array();
  for (const PairCheck& p : cc.pairs)
    pairs.push_back({{"pair", p.pair},
                     {"body1", p.body1},
                     {"body2", p.body2},
                     {"min_distance_m", p.min_distance_m},
                     {"time_s", p.time_s},
                     {"between_samples_bound_m", p.between_samples_bound_m},
                     {"met", p.met}});
  Json cert_collision = closest;
  cert_collision["enabled"] = cc.enabled;
  cert_collision["tolerance_m"] = kCollisionTolerance;
  cert_collision["query_radius_m"] = kCertificateQueryRadius;
  cert_collision["pairs"] = pairs;
  j["limits"] = limits;
  Json violations = Json::array();
  for (const Violation& v : fit.certificate.violations) violations.push_back(ViolationJson(v));
  j["certificate"] = {{"all_met", fit.certificate.all_met},
                      {"tolerance", kLimitTolerance},
                      {"violations", violations},
                      {"joints", cert_joints},
                      {"collision", cert_collision}};
  j["limit_options"] = {{"angle_buffer_rad", Optional(config.fit.limits.angle_buffer_rad)},
                        {"velocity_scale", Optional(config.fit.limits.velocity_scale)},
                        {"velocity_mode", config.fit.limits.velocity_mode == VelocityMode::kExact ? "exact" : "thesis"},
                        {"acceleration_limit", Optional(config.fit.limits.acceleration_limit)},
                        {"torque_scale", Optional(config.fit.limits.torque_scale)},
                        {"torque_servo_error_fraction", Optional(config.fit.limits.servo_error_fraction)},
                        {"torque_samples", config.fit.limits.torque_samples == TorqueSamples::kAll ? "all" : "knots"},
                        {"collision_margin_m", Optional(config.fit.limits.collision_margin_m)}};

  // refinement levels (their wall times are in timings_s.refine_levels)
  Json levels = Json::array();
  if (r.refine_levels) {
    for (const RefineLevel& level : *r.refine_levels) {
      Json windows = Json::array();
      for (const RefineWindow& w : level.windows)
        windows.push_back({{"joint", w.joint},
                           {"start_s", w.start_s},
                           {"end_s", w.end_s},
                           {"free_control_points", w.free_control_points},
                           {"cause", w.cause}});
      levels.push_back({{"level", level.level},
                        {"knot_period_s", level.knot_period_s},
                        {"windows", windows},
                        {"free_control_points", level.free_control_points},
                        {"rms_error_before_rad", level.rms_error_before_rad},
                        {"max_error_before_rad", level.max_error_before_rad},
                        {"rms_error_after_rad", level.rms_error_after_rad},
                        {"max_error_after_rad", level.max_error_after_rad},
                        {"accepted", level.accepted},
                        {"note", level.note}});
    }
  }
  j["refine"] = {{"levels_requested", config.refine.levels},
                 {"refit_solver", SolverName(RefitSolverFor(config.fit, config.refine.refit_solver))},
                 {"levels", levels}};

  // replay
  Json rp;
  rp["completed"] = replay.completed;
  if (replay.stop)
    rp["stop"] = {{"time_s", replay.stop->time_s},
                  {"joint", replay.stop->joint},
                  {"error_rad", replay.stop->error_rad},
                  {"threshold_rad", replay.stop->threshold_rad},
                  {"reason", replay.stop->reason},
                  {"body1", replay.stop->body1},
                  {"body2", replay.stop->body2}};
  else
    rp["stop"] = nullptr;
  rp["simulated_s"] = replay.simulated_s;
  Json max_err = Json::object(), threshold = Json::object(), ratio = Json::object(), torque_ratio = Json::object(),
       peak_torque = Json::object();
  for (const JointReplayStats& s : replay.joints) {
    max_err[s.joint] = s.max_tracking_error_rad;
    threshold[s.joint] = s.threshold_rad;
    ratio[s.joint] = s.monitored ? Json(s.error_ratio) : Json(nullptr);
    torque_ratio[s.joint] = s.torque_ratio;
    peak_torque[s.joint] = s.peak_torque;
  }
  rp["max_tracking_error_rad"] = max_err;
  rp["threshold_rad"] = threshold;
  rp["error_ratio"] = ratio;
  rp["torque_ratio"] = torque_ratio;
  rp["peak_torque_nm"] = peak_torque;
  Json contacts = Json::array();
  for (const ContactEvent& c : replay.contacts)
    contacts.push_back({{"time_s", c.time_s}, {"body1", c.body1}, {"body2", c.body2}});
  rp["contacts"] = contacts;
  j["replay"] = rp;

  // how far the raw retargeted motion is outside the robot
  Json excess = Json::object();
  for (const JointExcess& e : r.retarget->excess)
    excess[e.joint] = {{"peak_velocity_rad_s", e.peak_velocity},
                       {"velocity_limit_rad_s", e.velocity_limit},
                       {"velocity_ratio", e.velocity_limit > 0 ? Json(e.peak_velocity / e.velocity_limit) : Json(nullptr)},
                       {"range_excess_rad", e.range_excess_rad},
                       {"fraction_outside_range", e.fraction_outside_range}};
  j["retarget"] = {{"excess", excess}};

  // the model's table, for the plots
  Json model = Json::object();
  for (const JointInfo& info : r.robot->joints())
    model[info.name] = {{"range_rad", {info.range_lower, info.range_upper}},
                        {"velocity_limit_rad_s", info.velocity_limit},
                        {"effort_limit_nm", info.effort_limit}};
  j["model"] = {{"file", std::filesystem::path(config.model).filename().string()}, {"joints", model}};

  j["report"] = {{"plot_joints", config.report.plot_joints}};
  if (r.render)
    j["render"] = {{"frames", r.render->frames}, {"video", "video.mp4"}, {"contact_sheet", "contact_sheet.png"}};
  else
    j["render"] = nullptr;

  Json timings = Json::object();
  for (const auto& [stage, seconds] : r.timings_s) timings[stage] = seconds;
  timings["refine_levels"] = r.refine_level_times_s;
  j["timings_s"] = timings;
  return j.dump(2) + "\n";
}

}  // namespace odori
