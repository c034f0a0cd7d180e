// WriteResultsIndex: results/index.md, one row per finished experiment under
// a results parent directory (every <parent>/*/summary.json): verdict, RMS
// error, peak ratios (max over joints per limit), servo stop and a thumbnail.
// WriteResultsIndexHtml: the same rows as results/index.html, a static page
// (no server, no CDN; opens from file://) whose columns sort on a click; a
// sweep folder adds its title, heatmap, CSV and the cells that did not run.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace odori {

// The index text for `parent` (rows sorted by directory name). Directories
// without summary.json (e.g. unfinished `*.tmp-<pid>`) are skipped; an
// unreadable summary.json gets a row saying so.
std::string ResultsIndexMarkdown(const std::string& parent);

// Writes ResultsIndexMarkdown(parent) to parent/index.md (via a temporary
// file and a rename). Returns the path written. @throws std::runtime_error.
std::string WriteResultsIndex(const std::string& parent);

// What index.html shows besides the rows. Paths are relative to the parent
// directory; an empty one is left out (no broken image or link).
struct IndexPage {
  std::string title = "odori results";  // <title> and <h1>
  std::string heatmap_png;              // e.g. "heatmap.png" (a sweep)
  std::string csv;                      // e.g. "sweep.csv", linked above the table
  // cells that did not run to a verdict: (cell name, message), shown in order
  std::vector<std::pair<std::string, std::string>> failed_cells;
};

// The index.html text for `parent`: the rows of ResultsIndexMarkdown (same
// order, same figures) in a table sortable by every column, each row
// linking <run>/report.html (or <run>/ when it has none) with its contact
// sheet (or first plot) as thumbnail. Every string is escaped for HTML;
// same directory contents, same bytes.
std::string ResultsIndexHtml(const std::string& parent, const IndexPage& page = {});

// Writes ResultsIndexHtml(parent, page) to parent/index.html (via a
// temporary file and a rename). Returns the path written.
// @throws std::runtime_error naming the file.
std::string WriteResultsIndexHtml(const std::string& parent, const IndexPage& page = {});

}  // namespace odori
