#include "experiment/results_index.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "experiment/atomic_file.h"
#include "experiment/html_text.h"
#include "experiment/number_format.h"
#include "experiment/run_digest.h"

namespace odori {
namespace {

namespace fs = std::filesystem;

// A peak ratio within this of 1 prints as 1.000 and counts as at the limit,
// not over it (the certificate's own tolerance decides the verdict).
constexpr double kRatioSlack = 1e-6;

// The limit kinds of limits.<joint>, in column order.
constexpr const char* kKinds[] = {"angle", "velocity", "acceleration", "torque"};

// One finished run, as both index pages show it.
struct Row {
  std::string name;      // the directory's name
  bool readable = true;  // summary.json parsed to an object
  std::string expect = "—";
  std::string verdict = "?";
  std::optional<double> rms_rad;   // fit.rms_error_rad
  std::optional<double> peaks[4];  // max over joints of limits.<joint>.<kind>, nullopt = every joint off
  std::optional<double> self_distance_mm;  // limits.collision.min_distance_m
  std::optional<double> margin_mm;         // limits.collision.margin_m
  std::optional<bool> collision_met;       // limits.collision.met
  std::optional<double> tracking;          // max over joints of replay.error_ratio
  std::string stop = "—";
  std::string thumbnail;    // relative to the run: contact sheet, else first plot; "" = none
  bool has_report = false;  // <run>/report.html exists
};

std::string StringOr(const nlohmann::json& j, const char* key, const std::string& fallback) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : fallback;
}

// The contact sheet, else the first plot (by name), relative to `dir`.
std::string Thumbnail(const fs::path& dir) {
  if (fs::is_regular_file(dir / "contact_sheet.png")) return "contact_sheet.png";
  std::vector<std::string> plots;
  std::error_code ec;
  if (fs::is_directory(dir / "plots"))
    for (const auto& entry : fs::directory_iterator(dir / "plots", ec))
      if (entry.path().extension() == ".png") plots.push_back(entry.path().filename().string());
  std::sort(plots.begin(), plots.end());
  return plots.empty() ? std::string() : "plots/" + plots.front();
}

// Every <parent>/*/summary.json, sorted by directory name.
std::vector<Row> ReadRows(const std::string& parent) {
  std::vector<fs::path> dirs;
  std::error_code ec;
  if (fs::is_directory(parent))
    for (const auto& entry : fs::directory_iterator(parent, ec))
      if (entry.is_directory() && fs::is_regular_file(entry.path() / "summary.json"))
        dirs.push_back(entry.path());
  std::sort(dirs.begin(), dirs.end());

  std::vector<Row> rows;
  for (const fs::path& dir : dirs) {
    Row row;
    row.name = dir.filename().string();
    row.thumbnail = Thumbnail(dir);
    row.has_report = fs::is_regular_file(dir / "report.html");
    nlohmann::json summary;
    try {
      std::ifstream in(dir / "summary.json");
      summary = nlohmann::json::parse(in);
    } catch (const std::exception&) {
      row.readable = false;
    }
    if (!summary.is_object()) row.readable = false;
    if (!row.readable) {
      rows.push_back(row);
      continue;
    }
    const RunDigest digest = DigestSummary(summary);
    row.expect = StringOr(summary, "expect", "—");
    row.verdict = digest.verdict.empty() ? "?" : digest.verdict;
    row.rms_rad = digest.rms_error_rad;
    for (int k = 0; k < 4; ++k)
      if (const auto it = digest.peak_ratio.find(kKinds[k]); it != digest.peak_ratio.end()) row.peaks[k] = it->second;
    if (digest.self_distance_m) {
      row.self_distance_mm = 1000.0 * *digest.self_distance_m;
      if (digest.self_margin_m) row.margin_mm = 1000.0 * *digest.self_margin_m;
      row.collision_met = digest.self_met;
    }
    row.tracking = digest.tracking_ratio;
    row.stop = digest.stop.empty() ? "—" : digest.stop;
    rows.push_back(row);
  }
  return rows;
}

std::string OrDash(const std::optional<double>& v, int digits) { return v ? FormatFixed(*v, digits) : "—"; }

// "12.3 (≥ 10.0)": the smallest self-distance with the margin imposed.
std::string SelfDistanceText(const Row& row) {
  if (!row.self_distance_mm) return "—";
  std::string text = FormatFixed(*row.self_distance_mm, 1);
  if (row.margin_mm) text += " (≥ " + FormatFixed(*row.margin_mm, 1) + ")";
  return text;
}

// a file relative to the parent directory, percent-encoded and escaped for an attribute
std::string Href(const std::string& relative) { return html::Escape(html::UrlPath(relative)); }

// Writes `text` to parent/name via a temporary file and a rename.
std::string WriteAtomically(const std::string& parent, const std::string& name, const std::string& text) {
  const std::string target = (fs::path(parent) / name).string();
  WriteFileAtomically(target, text);
  return target;
}

}  // namespace

std::string ResultsIndexMarkdown(const std::string& parent) {
  std::ostringstream md;
  md << "# odori results\n\n"
     << "Generated by `odori run` after each run from every `*/summary.json` here. Ratios are peak/limit of "
        "the\n"
     << "final reference, the max over joints (1.000 = at the limit, — = limit off); self-distance is the "
        "smallest\n"
     << "signed distance between two links along the reference [mm] (the margin imposed in brackets); stop "
        "is the\n"
     << "servo stop.\n\n"
     << "| experiment | expect | verdict | RMS error [rad] | angle | velocity | acceleration | torque | "
        "self-distance [mm] | max tracking/threshold | stop | thumbnail |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& row : ReadRows(parent)) {
    const std::string& name = row.name;
    if (!row.readable) {
      md << "| [" << name << "](" << name << "/) | | unreadable summary.json | | | | | | | | | |\n";
      continue;
    }
    md << "| [" << name << "](" << name << "/) | " << row.expect << " | **" << row.verdict << "** | "
       << OrDash(row.rms_rad, 4);
    for (const auto& peak : row.peaks) md << " | " << OrDash(peak, 3);
    md << " | " << SelfDistanceText(row) << " | " << OrDash(row.tracking, 3) << " | " << row.stop << " | "
       << (row.thumbnail.empty() ? std::string("—")
                                 : "[![" + name + "](" + name + "/" + row.thumbnail + ")](" + name + "/)")
       << " |\n";
  }
  return md.str();
}

std::string ResultsIndexHtml(const std::string& parent, const IndexPage& page) {
  using html::Escape;
  const std::vector<Row> rows = ReadRows(parent);
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>"
      << Escape(page.title) << "</title>\n<style>"
      << html::kStyle << "</style>\n</head>\n<body>\n<h1>" << Escape(page.title) << "</h1>\n"
      << "<p>One row per finished run here (every <code>*/summary.json</code>), regenerated after each run. "
         "Ratios are "
         "peak/limit of the final reference, the max over joints (1.000 = at the limit, — = limit off); "
         "self-distance is the smallest signed distance between two links along the reference [mm] (the "
         "margin "
         "imposed in brackets); tracking is the largest servo error over its stop threshold; stop is the "
         "replay's "
         "stop. Click a header to sort.</p>\n";

  // a sweep: its data file and heatmap, each only when it is there
  const fs::path dir(parent);
  if (!page.csv.empty() && fs::is_regular_file(dir / page.csv))
    out << "<p id=\"csv\">Every cell as one CSV row: <a href=\"" << Href(page.csv) << "\">"
        << Escape(page.csv) << "</a></p>\n";
  if (!page.heatmap_png.empty() && fs::is_regular_file(dir / page.heatmap_png))
    out << "<section id=\"heatmap\">\n<h2>Heatmap</h2>\n<a href=\"" << Href(page.heatmap_png)
        << "\"><img src=\"" << Href(page.heatmap_png)
        << "\" alt=\"heatmap\" class=\"sheet\"></a>\n</section>\n";

  // the runs
  if (rows.empty()) {
    out << "<p class=\"muted\" id=\"no-runs\">No finished runs here yet.</p>\n";
  } else {
    out << "<table class=\"sortable\" "
           "id=\"runs\">\n<thead><tr><th>thumbnail</th><th>experiment</th><th>expect</th>"
           "<th>verdict</th><th data-sort=\"num\">RMS error [rad]</th>";
    for (const char* kind : kKinds) out << "<th data-sort=\"num\">" << kind << "</th>";
    out << "<th data-sort=\"num\">self-distance [mm]</th><th "
           "data-sort=\"num\">tracking</th><th>stop</th></tr></thead>\n"
           "<tbody>\n";
  }
  for (const Row& row : rows) {
    const std::string link = Href(row.name + (row.has_report ? "/report.html" : "/"));
    out << "<tr><td>";
    if (!row.thumbnail.empty())
      out << "<a href=\"" << link << "\"><img class=\"thumb\" src=\"" << Href(row.name + "/" + row.thumbnail)
          << "\" alt=\"" << Escape(row.name) << "\"></a>";
    out << "</td><td data-v=\"" << Escape(row.name) << "\"><a href=\"" << link << "\">" << Escape(row.name)
        << "</a></td>";
    if (!row.readable) {
      out << "<td></td><td data-v=\"\">unreadable summary.json</td>";
      for (int k = 0; k < 7; ++k) out << html::OffCell();  // RMS .. tracking
      out << "<td></td></tr>\n";
      continue;
    }
    const std::string badge = row.verdict == "pass" ? "pass" : "fail";
    out << "<td>" << Escape(row.expect) << "</td><td data-v=\"" << Escape(row.verdict)
        << "\"><span class=\"badge " << badge << "\">" << Escape(row.verdict) << "</span></td>";
    out << (row.rms_rad ? "<td class=\"n\" data-v=\"" + html::SortKey(*row.rms_rad) + "\">" +
                              FormatFixed(*row.rms_rad, 4) + "</td>"
                        : html::OffCell());
    for (const auto& peak : row.peaks)
      out << (peak ? html::RatioCell(*peak, *peak <= 1.0 + kRatioSlack, "") : html::OffCell());
    if (row.self_distance_mm) {
      const bool met = row.collision_met.value_or(true) && (!row.margin_mm || *row.self_distance_mm >= 0.0);
      out << "<td class=\"n" << (met ? "" : " over") << "\" data-v=\"" << html::SortKey(*row.self_distance_mm)
          << "\">" << Escape(SelfDistanceText(row)) << "</td>";
    } else {
      out << html::OffCell();
    }
    out << (row.tracking ? html::RatioCell(*row.tracking, *row.tracking <= 1.0, "") : html::OffCell());
    out << "<td>" << Escape(row.stop) << "</td></tr>\n";
  }
  if (!rows.empty()) out << "</tbody>\n</table>\n";

  // a sweep's cells that did not run to a verdict
  if (!page.failed_cells.empty()) {
    out << "<section id=\"failed-cells\">\n<h2>Cells that did not run</h2>\n<table>\n<thead><tr><th>cell</th>"
           "<th>message</th></tr></thead>\n<tbody>\n";
    for (const auto& [cell, message] : page.failed_cells)
      out << "<tr><td>" << Escape(cell) << "</td><td>" << Escape(message) << "</td></tr>\n";
    out << "</tbody>\n</table>\n</section>\n";
  }
  out << "<script>" << html::kSortScript << "</script>\n</body>\n</html>\n";
  return out.str();
}

std::string WriteResultsIndex(const std::string& parent) {
  return WriteAtomically(parent, "index.md", ResultsIndexMarkdown(parent));
}

std::string WriteResultsIndexHtml(const std::string& parent, const IndexPage& page) {
  return WriteAtomically(parent, "index.html", ResultsIndexHtml(parent, page));
}

}  // namespace odori
