// WriteResultsIndex: results/index.md, one row per finished experiment under
// a results parent directory (every <parent>/*/summary.json): verdict, RMS
// error, peak ratios (max over joints per limit), servo stop and a thumbnail.
#pragma once

#include <string>

namespace odori {

// The index text for `parent` (rows sorted by directory name). Directories
// without summary.json (e.g. unfinished `*.tmp-<pid>`) are skipped; an
// unreadable summary.json gets a row saying so.
std::string ResultsIndexMarkdown(const std::string& parent);

// Writes ResultsIndexMarkdown(parent) to parent/index.md (via a temporary
// file and a rename). Returns the path written. @throws std::runtime_error.
std::string WriteResultsIndex(const std::string& parent);

}  // namespace odori
