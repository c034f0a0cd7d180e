#include "experiment/run_digest.h"

#include <algorithm>

#include "experiment/number_format.h"

namespace odori {
namespace {

using Json = nlohmann::json;

std::optional<double> Number(const Json& j, const char* a, const char* b) {
  if (!j.contains(a) || !j[a].is_object() || !j[a].contains(b) || !j[a][b].is_number()) return std::nullopt;
  return j[a][b].get<double>();
}

}  // namespace

RunDigest DigestSummary(const Json& summary) {
  RunDigest d;
  if (!summary.is_object()) return d;
  if (summary.contains("verdict") && summary["verdict"].is_string()) d.verdict = summary["verdict"].get<std::string>();
  d.rms_error_rad = Number(summary, "fit", "rms_error_rad");
  d.max_error_rad = Number(summary, "fit", "max_error_rad");
  if (summary.contains("limits") && summary["limits"].is_object()) {
    for (const auto& [joint, limits] : summary["limits"].items()) {
      if (!limits.is_object()) continue;
      for (const char* kind : {"angle", "velocity", "acceleration", "torque"}) {
        if (!limits.contains(kind) || !limits[kind].is_number()) continue;
        const double r = limits[kind].get<double>();
        auto [it, inserted] = d.peak_ratio.emplace(kind, r);
        if (!inserted) it->second = std::max(it->second, r);
      }
    }
    d.self_distance_m = Number(summary["limits"], "collision", "min_distance_m");
    d.self_margin_m = Number(summary["limits"], "collision", "margin_m");
    const Json& limits = summary["limits"];
    if (limits.contains("collision") && limits["collision"].is_object() && limits["collision"].contains("met") &&
        limits["collision"]["met"].is_boolean())
      d.self_met = limits["collision"]["met"].get<bool>();
  }
  if (summary.contains("replay") && summary["replay"].is_object()) {
    const Json& replay = summary["replay"];
    if (replay.contains("error_ratio") && replay["error_ratio"].is_object())
      for (const auto& [joint, r] : replay["error_ratio"].items())
        if (r.is_number()) d.tracking_ratio = std::max(d.tracking_ratio.value_or(r.get<double>()), r.get<double>());
    d.replay_completed = replay.value("completed", false);
    if (replay.contains("stop") && replay["stop"].is_object()) {
      const Json& stop = replay["stop"];
      if (stop.contains("time_s") && stop["time_s"].is_number()) d.stop_time_s = stop["time_s"].get<double>();
      const std::string at = " at " + FormatFixed(d.stop_time_s.value_or(0.0), 3) + " s";
      const std::string body1 = stop.value("body1", std::string()), body2 = stop.value("body2", std::string());
      const std::string joint = stop.value("joint", std::string());
      d.stop = !body1.empty() ? "self-contact " + body1 + "–" + body2 + at : (joint.empty() ? "simulator" : joint) + at;
    } else if (d.replay_completed) {
      d.stop = "none";
    }
  }
  if (summary.contains("timings_s") && summary["timings_s"].is_object())
    for (const auto& [stage, t] : summary["timings_s"].items())
      if (t.is_number()) d.timings_s[stage] = t.get<double>();
  return d;
}

}  // namespace odori
