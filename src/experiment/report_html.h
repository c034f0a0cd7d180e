// report.html: one static page per results directory (issue 16), read from
// its summary.json (odori-summary/1) and the files beside it. It shows the
// verdict and reasons, the video, the contact sheet and plots, the
// certificate as tables with ratio bars (per joint and limit, per collision
// pair), the replay's tracking ratios and the timings per stage.
//
// The page is self-contained: relative links only, no server, no CDN, no
// external script; it opens from disk (file://). Every string taken from
// summary.json or from a file name is escaped for HTML. Same input, same
// bytes: nothing depends on the clock or on the directory listing order.
//
// The building blocks it shares with index.html are in html_text.h.
#pragma once

#include <string>
#include <vector>

namespace odori {

// The files of a results directory that the page shows or links, as paths
// relative to it. Only files that exist are listed, so the page has no
// broken link or image.
struct ReportFiles {
  bool video = false;              // video.mp4
  bool contact_sheet = false;      // contact_sheet.png
  std::vector<std::string> plots;  // "plots/<name>.png", sorted by name
  std::vector<std::string> links;  // data files present, in a fixed order (summary.json, spline.json, ...)
};

// What `results_dir` holds of the files above (no recursion beyond plots/).
ReportFiles FindReportFiles(const std::string& results_dir);

// The page for one run: `summary_json` is the text of summary.json. Missing
// fields show as "—"; a summary without a certificate falls back to the
// ratios of `limits`. @throws std::runtime_error ("not valid JSON: …" or
// "not a JSON object"; the caller names the file) for a bad summary_json.
std::string ReportHtml(const std::string& summary_json, const ReportFiles& files);

// Writes ReportHtml(<results_dir>/summary.json, FindReportFiles(results_dir))
// to <results_dir>/report.html (via a temporary file and a rename) and
// returns its path. Cheap (no image is read), so `odori render` can call it
// after re-rendering. @throws std::runtime_error naming the file when
// summary.json is missing or not valid JSON, or report.html cannot be written.
std::string WriteReportHtml(const std::string& results_dir);

}  // namespace odori
