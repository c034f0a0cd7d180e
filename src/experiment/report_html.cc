#include "experiment/report_html.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "experiment/atomic_file.h"
#include "experiment/html_text.h"
#include "experiment/number_format.h"

namespace odori {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;  // keeps summary.json's order (model order of joints)
using html::Escape;

// The data files linked at the end, in this order, when present.
constexpr const char* kDataFiles[] = {"summary.json",  "config.resolved.yaml", "spline.json",
                                      "reference.csv", "reference_raw.csv",    "replay.csv",
                                      "dynamics.csv",  "retarget.json"};

// The certificate's limit kinds, their headers and units.
struct LimitKind {
  const char* key;
  const char* unit;
};
constexpr LimitKind kLimitKinds[] = {
    {"angle", "rad"}, {"velocity", "rad/s"}, {"acceleration", "rad/s²"}, {"torque", "N·m"}};

// j at `path`, or nullptr when a key is missing or a parent is not an object.
const Json* Find(const Json& j, std::initializer_list<const char*> path) {
  const Json* at = &j;
  for (const char* key : path) {
    if (!at->is_object()) return nullptr;
    const auto it = at->find(key);
    if (it == at->end()) return nullptr;
    at = &*it;
  }
  return at;
}

std::optional<double> Number(const Json* j) {
  if (j && j->is_number()) return j->get<double>();
  return std::nullopt;
}

std::string String(const Json* j) { return j && j->is_string() ? j->get<std::string>() : std::string(); }

std::optional<bool> Bool(const Json* j) {
  if (j && j->is_boolean()) return j->get<bool>();
  return std::nullopt;
}

std::string OrDash(const std::optional<double>& v, int digits, double scale = 1.0) {
  return v ? FormatFixed(scale * *v, digits) : std::string("—");
}

// A numeric <td>: the text and data-v, "—" (sorted last) when missing.
std::string NumberCell(const std::optional<double>& v, int digits, double scale = 1.0) {
  if (!v) return html::OffCell();
  return "<td class=\"n\" data-v=\"" + html::SortKey(scale * *v) + "\">" + FormatFixed(scale * *v, digits) +
         "</td>";
}

// replay.stop as one line; "none" for a completed replay.
std::string StopLine(const Json& summary) {
  const Json* stop = Find(summary, {"replay", "stop"});
  if (!stop || !stop->is_object()) {
    const std::optional<bool> completed = Bool(Find(summary, {"replay", "completed"}));
    if (!completed) return "—";
    return *completed ? "none (the replay completed)" : "the replay did not complete";
  }
  const std::string at = "at t = " + OrDash(Number(Find(*stop, {"time_s"})), 3) + " s";
  const std::string body1 = String(Find(*stop, {"body1"})), body2 = String(Find(*stop, {"body2"}));
  if (!body1.empty()) return "self-contact " + body1 + "–" + body2 + " " + at;
  const std::string joint = String(Find(*stop, {"joint"})), reason = String(Find(*stop, {"reason"}));
  if (joint.empty()) return "simulator stop " + at + (reason.empty() ? "" : ": " + reason);
  return "servo stop: " + joint + " " + (reason.empty() ? std::string("tracking error") : reason) + " " +
         OrDash(Number(Find(*stop, {"error_rad"})), 4) + " rad > threshold " +
         OrDash(Number(Find(*stop, {"threshold_rad"})), 4) + " rad " + at;
}

void KeyRow(std::ostringstream& out, const std::string& key, const std::string& value) {
  out << "<tr><th>" << Escape(key) << "</th><td>" << Escape(value) << "</td></tr>\n";
}

// the header: name, verdict badge, description, clip and expectation
void WriteHeader(std::ostringstream& out, const Json& summary) {
  const std::string name = String(Find(summary, {"name"}));
  const std::string verdict = String(Find(summary, {"verdict"}));
  const std::string expect = String(Find(summary, {"expect"}));
  const std::string badge = verdict == "pass" || verdict == "fail" ? verdict : "fail";
  out << "<header>\n<h1>" << Escape(name.empty() ? "odori run" : name) << " <span class=\"badge " << badge
      << "\" id=\"verdict\">" << Escape(verdict.empty() ? "?" : verdict) << "</span></h1>\n";
  const std::string description = String(Find(summary, {"description"}));
  if (!description.empty()) out << "<p>" << Escape(description) << "</p>\n";
  out << "<p class=\"muted\">clip " << Escape(String(Find(summary, {"clip"})));
  if (!expect.empty())
    out << " · expected " << Escape(expect) << " · "
        << (expect == verdict ? "as expected" : "<b>not as expected</b>");
  out << "</p>\n</header>\n";
}

// reasons and the key figures of the fit and the replay
void WriteVerdict(std::ostringstream& out, const Json& summary) {
  out << "<section id=\"reasons\">\n<h2>Verdict</h2>\n";
  const Json* reasons = Find(summary, {"reasons"});
  if (reasons && reasons->is_array() && !reasons->empty()) {
    out << "<ul class=\"reasons\">\n";
    for (const Json& r : *reasons)
      out << "<li>" << Escape(r.is_string() ? r.get<std::string>() : r.dump()) << "</li>\n";
    out << "</ul>\n";
  } else {
    out << "<p>No reason to fail: the fit is feasible, every certified limit is met and the replay "
           "completed.</p>\n";
  }
  out << "<table class=\"figures\">\n";
  KeyRow(out, "solver", String(Find(summary, {"fit", "solver"})));
  KeyRow(out, "RMS error [rad]", OrDash(Number(Find(summary, {"fit", "rms_error_rad"})), 4));
  KeyRow(out, "max error [rad]", OrDash(Number(Find(summary, {"fit", "max_error_rad"})), 4));
  KeyRow(out, "knot period [s]", OrDash(Number(Find(summary, {"fit", "knot_period_s"})), 4));
  KeyRow(out, "control points", OrDash(Number(Find(summary, {"fit", "control_points"})), 0));
  const std::optional<bool> all_met = Bool(Find(summary, {"certificate", "all_met"}));
  KeyRow(out, "certificate", !all_met ? "—" : *all_met ? "every limit met" : "a limit is not met");
  KeyRow(out, "simulated [s]", OrDash(Number(Find(summary, {"replay", "simulated_s"})), 3));
  KeyRow(out, "stop", StopLine(summary));
  out << "</table>\n</section>\n";
}

// the video, the contact sheet and the plots, each only when present
void WriteMedia(std::ostringstream& out, const ReportFiles& files) {
  out << "<section id=\"video-section\">\n<h2>Video</h2>\n";
  if (files.video)
    out << "<video id=\"video\" src=\"video.mp4\" controls muted loop playsinline "
           "preload=\"auto\"></video>\n";
  else
    out << "<p class=\"muted\">Not rendered (<code>odori render</code> on this directory renders it).</p>\n";
  out << "</section>\n<section id=\"contact-sheet\">\n<h2>Contact sheet</h2>\n";
  if (files.contact_sheet)
    out << "<a href=\"contact_sheet.png\"><img class=\"sheet\" src=\"contact_sheet.png\" alt=\"contact "
           "sheet\"></a>\n";
  else
    out << "<p class=\"muted\">Not rendered.</p>\n";
  out << "</section>\n<section id=\"plots\">\n<h2>Plots</h2>\n";
  if (files.plots.empty()) out << "<p class=\"muted\">No plots.</p>\n";
  for (const std::string& plot : files.plots) {
    const std::string src = Escape(html::UrlPath(plot));
    const std::string caption = fs::path(plot).stem().string();
    out << "<figure><a href=\"" << src << "\"><img src=\"" << src << "\" alt=\"" << Escape(caption)
        << "\"></a><figcaption>" << Escape(caption) << "</figcaption></figure>\n";
  }
  out << "</section>\n";
}

// One certificate cell: certificate.joints.<joint>.<kind> ({peak, limit,
// ratio, time_s, met} or null = off), else limits.<joint>.<kind> (a ratio).
std::string LimitCell(const Json& summary, const std::string& joint, const LimitKind& kind,
                      double tolerance) {
  const Json* check = Find(summary, {"certificate", "joints", joint.c_str(), kind.key});
  if (check && check->is_object()) {
    const std::optional<double> ratio = Number(Find(*check, {"ratio"}));
    if (!ratio) return html::OffCell();
    const std::string title = "peak " + OrDash(Number(Find(*check, {"peak"})), 4) + " " + kind.unit +
                              ", limit " + OrDash(Number(Find(*check, {"limit"})), 4) + " " + kind.unit +
                              ", at t = " + OrDash(Number(Find(*check, {"time_s"})), 3) + " s";
    const bool met = Bool(Find(*check, {"met"})).value_or(*ratio <= 1.0 + tolerance);
    return html::RatioCell(*ratio, met, title);
  }
  const std::optional<double> ratio = Number(Find(summary, {"limits", joint.c_str(), kind.key}));
  if (!ratio) return html::OffCell();
  return html::RatioCell(*ratio, *ratio <= 1.0 + tolerance, "");
}

// the certificate per joint and limit, with the replay's tracking ratio
void WriteCertificate(std::ostringstream& out, const Json& summary) {
  out << "<section id=\"certificate\">\n<h2>Certificate</h2>\n";
  const double tolerance = Number(Find(summary, {"certificate", "tolerance"})).value_or(0.0);
  out << "<p>Peak/limit of the final reference per joint (1.000 = at the limit, — = limit off; hover a cell "
         "for the "
         "peak, the limit and the time), certified to a tolerance of "
      << Escape(html::SortKey(tolerance))
      << ". Tracking is the replay's largest servo error over its stop threshold. Click a header to "
         "sort.</p>\n";
  const Json* violations = Find(summary, {"certificate", "violations"});
  if (violations && violations->is_array() && !violations->empty()) {
    out << "<ul class=\"reasons\">\n";
    for (const Json& v : *violations)
      out << "<li>" << Escape(v.is_object() && v.contains("text") && v["text"].is_string() ? v["text"].get<std::string>()
                                                                                         : v.dump())
          << "</li>\n";
    out << "</ul>\n";
  }

  // joints in summary order: the certificate's, else the limits' (but collision)
  std::vector<std::string> joints;
  const Json* source = Find(summary, {"certificate", "joints"});
  if (!source || !source->is_object()) source = Find(summary, {"limits"});
  if (source && source->is_object())
    for (const auto& [joint, value] : source->items())
      if (joint != "collision" && value.is_object()) joints.push_back(joint);
  const std::string stop_joint = String(Find(summary, {"replay", "stop", "joint"}));

  out << "<table class=\"sortable\" id=\"limits-table\">\n<thead><tr><th>joint</th>";
  for (const LimitKind& kind : kLimitKinds) out << "<th data-sort=\"num\">" << kind.key << "</th>";
  out << "<th data-sort=\"num\">angle margin [rad]</th><th "
         "data-sort=\"num\">tracking</th></tr></thead>\n<tbody>\n";
  for (const std::string& joint : joints) {
    out << "<tr" << (joint == stop_joint ? " class=\"stopped\"" : "") << "><td>" << Escape(joint) << "</td>";
    for (const LimitKind& kind : kLimitKinds) out << LimitCell(summary, joint, kind, tolerance);
    out << NumberCell(Number(Find(summary, {"certificate", "joints", joint.c_str(), "angle_margin_rad"})), 4);
    const std::optional<double> tracking = Number(Find(summary, {"replay", "error_ratio", joint.c_str()}));
    if (tracking) {
      const std::string title =
          "max error " +
          OrDash(Number(Find(summary, {"replay", "max_tracking_error_rad", joint.c_str()})), 4) +
          " rad, threshold " + OrDash(Number(Find(summary, {"replay", "threshold_rad", joint.c_str()})), 4) +
          " rad";
      out << html::RatioCell(*tracking, *tracking <= 1.0 && joint != stop_joint, title);
    } else {
      out << html::OffCell();
    }
    out << "</tr>\n";
  }
  out << "</tbody>\n</table>\n</section>\n";
}

// every collision pair: its smallest distance along the reference and the margin
void WriteCollision(std::ostringstream& out, const Json& summary) {
  out << "<section id=\"collision\">\n<h2>Self-collision</h2>\n";
  const Json* collision = Find(summary, {"certificate", "collision"});
  const Json* pairs = collision ? Find(*collision, {"pairs"}) : nullptr;
  if (!pairs || !pairs->is_array() || pairs->empty()) {
    out << "<p class=\"muted\">No collision pairs in this summary.</p>\n</section>\n";
    return;
  }
  const std::optional<double> margin = Number(Find(*collision, {"margin_m"}));
  out << "<p>Closest pair " << Escape(String(Find(*collision, {"pair"}))) << " at "
      << OrDash(Number(Find(*collision, {"min_distance_m"})), 1, 1000.0)
      << " mm, t = " << OrDash(Number(Find(*collision, {"time_s"})), 3) << " s. ";
  if (margin)
    out << "Margin " << FormatFixed(1000.0 * *margin, 1)
        << " mm; the ratio is margin/distance (1.000 = at the margin, ∞ = touching or through).";
  else
    out << "The collision limit is off: distances are shown for information.";
  out << " The bound is the smallest distance guaranteed between samples.</p>\n";

  // a self-contact stop marks its pair (either order of the two links)
  const std::string stop1 = String(Find(summary, {"replay", "stop", "body1"}));
  const std::string stop2 = String(Find(summary, {"replay", "stop", "body2"}));
  out << "<table class=\"sortable\" id=\"collision-table\">\n<thead><tr><th>pair</th><th>links</th>"
         "<th data-sort=\"num\">min distance [mm]</th><th data-sort=\"num\">margin/distance</th>"
         "<th data-sort=\"num\">t [s]</th><th data-sort=\"num\">bound "
         "[mm]</th><th>met</th></tr></thead>\n<tbody>\n";
  for (const Json& pair : *pairs) {
    if (!pair.is_object()) continue;
    const std::string body1 = String(Find(pair, {"body1"})), body2 = String(Find(pair, {"body2"}));
    const bool stopped =
        !stop1.empty() && ((body1 == stop1 && body2 == stop2) || (body1 == stop2 && body2 == stop1));
    const std::optional<double> distance = Number(Find(pair, {"min_distance_m"}));
    const std::optional<bool> met = Bool(Find(pair, {"met"}));
    out << "<tr" << (stopped ? " class=\"stopped\"" : "") << "><td>" << Escape(String(Find(pair, {"pair"})))
        << "</td><td>" << Escape(body1) << "–" << Escape(body2) << "</td>" << NumberCell(distance, 1, 1000.0);
    if (margin && distance) {
      const double ratio = *distance > 0.0 ? *margin / *distance : std::numeric_limits<double>::infinity();
      out << html::RatioCell(ratio, met.value_or(ratio <= 1.0), "");
    } else {
      out << html::OffCell();
    }
    out << NumberCell(Number(Find(pair, {"time_s"})), 3)
        << NumberCell(Number(Find(pair, {"between_samples_bound_m"})), 1, 1000.0) << "<td>"
        << (!met   ? "—"
            : *met ? "yes"
                   : "<b>no</b>")
        << "</td></tr>\n";
  }
  out << "</tbody>\n</table>\n</section>\n";
}

// wall time per stage, with its share of the total
void WriteTimings(std::ostringstream& out, const Json& summary) {
  out << "<section id=\"timings\">\n<h2>Timings</h2>\n";
  const Json* timings = Find(summary, {"timings_s"});
  if (!timings || !timings->is_object()) {
    out << "<p class=\"muted\">No timings in this summary.</p>\n</section>\n";
    return;
  }
  const std::optional<double> total = Number(Find(*timings, {"total"}));
  auto row = [&](const std::string& stage, double seconds) {
    out << "<tr><td>" << Escape(stage) << "</td><td class=\"n\">" << FormatFixed(seconds, 3) << "</td>";
    if (total && *total > 0.0)
      out << "<td class=\"n ok\"><span class=\"bar\"><span style=\"width:"
          << FormatFixed(100.0 * std::clamp(seconds / *total, 0.0, 1.0), 1) << "%\"></span></span>"
          << FormatFixed(100.0 * seconds / *total, 1) << " %</td>";
    else
      out << html::OffCell();
    out << "</tr>\n";
  };
  out << "<table id=\"timings-table\">\n<thead><tr><th>stage</th><th>wall time "
         "[s]</th><th>share</th></tr></thead>\n"
         "<tbody>\n";
  // the refinement levels under "refine" (or last when it is missing), the total last
  const Json* levels = Find(*timings, {"refine_levels"});
  auto level_rows = [&] {
    if (!levels || !levels->is_array()) return;
    for (size_t k = 0; k < levels->size(); ++k)
      if ((*levels)[k].is_number()) row("refine level " + std::to_string(k + 1), (*levels)[k].get<double>());
    levels = nullptr;
  };
  for (const auto& [stage, value] : timings->items()) {
    if (stage == "total" || !value.is_number()) continue;
    row(stage, value.get<double>());
    if (stage == "refine") level_rows();
  }
  level_rows();
  if (total) row("total", *total);
  out << "</tbody>\n</table>\n</section>\n";
}

void WriteFiles(std::ostringstream& out, const ReportFiles& files) {
  out << "<section id=\"files\">\n<h2>Files</h2>\n<ul>\n";
  for (const std::string& link : files.links) {
    const std::string href = Escape(html::UrlPath(link));
    out << "<li><a href=\"" << href << "\">" << Escape(link) << "</a></li>\n";
  }
  out << "</ul>\n</section>\n";
}

}  // namespace

ReportFiles FindReportFiles(const std::string& results_dir) {
  const fs::path dir(results_dir);
  ReportFiles files;
  files.video = fs::is_regular_file(dir / "video.mp4");
  files.contact_sheet = fs::is_regular_file(dir / "contact_sheet.png");
  std::error_code ec;
  if (fs::is_directory(dir / "plots"))
    for (const auto& entry : fs::directory_iterator(dir / "plots", ec))
      if (entry.is_regular_file() && entry.path().extension() == ".png")
        files.plots.push_back("plots/" + entry.path().filename().string());
  std::sort(files.plots.begin(), files.plots.end());
  for (const char* name : kDataFiles)
    if (fs::is_regular_file(dir / name)) files.links.push_back(name);
  return files;
}

std::string ReportHtml(const std::string& summary_json, const ReportFiles& files) {
  Json summary;
  try {
    summary = Json::parse(summary_json);
  } catch (const Json::exception& e) {
    throw std::runtime_error(std::string("not valid JSON: ") + e.what());
  }
  if (!summary.is_object()) throw std::runtime_error("not a JSON object");

  // the page, top to bottom
  std::ostringstream out;
  const std::string name = String(Find(summary, {"name"}));
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      << "<title>odori: " << Escape(name.empty() ? "run" : name) << " — "
      << Escape(String(Find(summary, {"verdict"}))) << "</title>\n<style>"
      << html::kStyle << "</style>\n</head>\n<body>\n";
  WriteHeader(out, summary);
  WriteVerdict(out, summary);
  WriteMedia(out, files);
  WriteCertificate(out, summary);
  WriteCollision(out, summary);
  WriteTimings(out, summary);
  WriteFiles(out, files);
  out << "<script>" << html::kSortScript << "</script>\n</body>\n</html>\n";
  return out.str();
}

std::string WriteReportHtml(const std::string& results_dir) {
  const fs::path dir(results_dir);
  const fs::path summary_path = dir / "summary.json";
  std::ifstream in(summary_path, std::ios::binary);
  if (!in) throw std::runtime_error(summary_path.string() + ": cannot read the summary for report.html");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string page;
  try {
    page = ReportHtml(text, FindReportFiles(results_dir));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(summary_path.string() + ": " + e.what());
  }

  // a temporary file renamed into place: never half a page
  const fs::path target = dir / "report.html";
  WriteFileAtomically(target.string(), page);
  return target.string();
}

}  // namespace odori
