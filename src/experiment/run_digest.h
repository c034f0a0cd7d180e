// RunDigest: the figures of one finished run that tables across runs show
// (results/index.md and index.html, a sweep's sweep.csv), read once from
// its summary.json (odori-summary/1, experiment/summary.cc).
#pragma once

#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace odori {

struct RunDigest {
  std::string verdict;                           // "pass" | "fail"
  std::optional<double> rms_error_rad;           // fit.rms_error_rad
  std::optional<double> max_error_rad;           // fit.max_error_rad
  std::map<std::string, double> peak_ratio;      // angle, velocity, acceleration, torque: max over joints; absent = off
  std::optional<double> self_distance_m;         // limits.collision.min_distance_m
  std::optional<double> self_margin_m;           // limits.collision.margin_m
  std::optional<bool> self_met;                  // limits.collision.met
  std::optional<double> tracking_ratio;          // max over joints of replay.error_ratio
  bool replay_completed = false;                 // replay.completed
  std::string stop;                              // "none", "<joint> at t s", "self-contact A–B at t s", "" unknown
  std::optional<double> stop_time_s;             // replay.stop.time_s
  std::map<std::string, double> timings_s;       // timings_s.<stage> (numbers only)
};

// The digest of `summary`; fields the summary lacks stay empty.
RunDigest DigestSummary(const nlohmann::json& summary);

}  // namespace odori
