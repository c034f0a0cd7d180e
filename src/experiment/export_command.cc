#include "experiment/export_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>
#include <system_error>

#include <nlohmann/json.hpp>

#include "experiment/atomic_file.h"
#include "experiment/config.h"
#include "experiment/csv_table.h"
#include "experiment/joint_order.h"
#include "experiment/number_format.h"
#include "experiment/results_dir.h"
#include "experiment/spline_json.h"

namespace odori {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr char kSummaryFile[] = "summary.json";
constexpr char kSplineFile[] = "spline.json";
constexpr char kReferenceFile[] = "reference.csv";
// reference.csv must end on the 5 ms grid: |t_first + N/200 - t_last| <= this [s]
constexpr double kGridTolerance = 1e-9;

// ---- results directory ---------------------------------------------------

// A results file that must exist as a regular file.
fs::path ResultsFile(const fs::path& dir, const char* name) {
  const fs::path path = dir / name;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw ConfigError(path.string() + ": missing (a results directory of `odori run` holds summary.json, spline.json "
                      "and reference.csv)");
  return path;
}

struct RunSummary {
  std::string name;                  // the run's name, the basename of the files
  std::vector<std::string> reasons;  // why it may not be exported; empty = pass, certified
};

// The verdict of summary.json (DESIGN.md §3): verdict, reasons,
// certificate.all_met, certificate.violations, and name.
RunSummary ReadSummary(const fs::path& path) {
  const std::string origin = path.string();
  Json j;
  try {
    j = Json::parse(ReadSmallFile(path.string()));
  } catch (const Json::parse_error& e) {
    throw ConfigError(origin + ": not JSON: " + e.what());
  }
  auto fail = [&](const std::string& rule) { return ConfigError(origin + ": " + rule); };
  if (!j.is_object()) throw fail("must be a JSON object (the summary of an `odori run`)");

  // the fields the export decides on
  if (!j.contains("verdict") || !j["verdict"].is_string() || (j["verdict"] != "pass" && j["verdict"] != "fail"))
    throw fail("verdict = " + (j.contains("verdict") ? j["verdict"].dump() : std::string("(missing)")) +
               " must be \"pass\" or \"fail\"");
  auto strings = [&](const Json& list, const std::string& key) {
    if (!list.is_array()) throw fail(key + " must be a list of strings");
    std::vector<std::string> out;
    for (const Json& s : list) {
      if (!s.is_string()) throw fail(key + " must be a list of strings, has " + s.dump());
      out.push_back(s.get<std::string>());
    }
    return out;
  };
  if (!j.contains("reasons")) throw fail("reasons is missing (a list of strings)");
  const std::vector<std::string> reasons = strings(j["reasons"], "reasons");
  if (!j.contains("certificate") || !j["certificate"].is_object()) throw fail("certificate must be an object");
  const Json& certificate = j["certificate"];
  if (!certificate.contains("all_met") || !certificate["all_met"].is_boolean())
    throw fail("certificate.all_met must be true or false");
  if (!certificate.contains("violations") || !certificate["violations"].is_array())
    throw fail("certificate.violations must be a list of the certificate's findings");
  std::vector<std::string> violations;  // their texts
  for (const Json& v : certificate["violations"]) {
    if (!v.is_object() || !v.contains("subject") || !v["subject"].is_string() || !v.contains("kind") ||
        !v["kind"].is_string() || !v.contains("text") || !v["text"].is_string())
      throw fail("certificate.violations must hold objects with subject, kind and text, has " + v.dump());
    violations.push_back(v["text"].get<std::string>());
  }
  if (!j.contains("name") || !j["name"].is_string() ||
      !std::regex_match(j["name"].get<std::string>(), std::regex("[A-Za-z0-9_.-]+")))
    throw fail("name = " + (j.contains("name") ? j["name"].dump() : std::string("(missing)")) +
               " must be a run name [A-Za-z0-9_.-]+ (it names the exported files)");

  // the reasons: the verdict's, then what the certificate adds
  RunSummary summary;
  summary.name = j["name"].get<std::string>();
  summary.reasons = reasons;
  // a failing verdict already names its reasons; a passing one with findings
  // contradicts its certificate, whose findings are then the reasons
  if (j["verdict"] == "pass") {
    for (const std::string& v : violations) summary.reasons.push_back("limit not certified: " + v);
    if (!certificate["all_met"].get<bool>() && violations.empty())
      summary.reasons.push_back("certificate: a limit is not met (certificate.all_met = false)");
  }
  if (j["verdict"] == "fail" && summary.reasons.empty()) summary.reasons.push_back("verdict: fail");
  return summary;
}

// The export times: the 5 ms grid from the first to the last time of
// reference.csv (bit-identical to its times, which are t0 + i / 200 Hz).
std::vector<double> ExportTimes(const fs::path& path, const CubicSpline& spline, const std::string& spline_origin) {
  CsvTable table;
  try {
    table = ReadCsv(path.string());
  } catch (const CsvError& e) {
    throw ConfigError(e.what());
  }
  if (table.columns.empty() || table.columns[0] != "time_s")
    throw ConfigError(path.string() + ":1: the first column must be time_s");
  if (table.values.rows() < 1) throw ConfigError(path.string() + ": has no samples");
  const double first = table.values(0, 0);
  const double last = table.values(table.values.rows() - 1, 0);
  if (!std::isfinite(first) || !std::isfinite(last) || last < first)
    throw ConfigError(path.string() + ": time_s runs from " + FormatNumber(first) + " to " + FormatNumber(last) +
                      " s; it must be finite and increasing");

  // the last step is the end of the reference, on the 5 ms grid
  const double steps = std::round((last - first) * kExportRateHz);
  if (std::abs(first + steps / kExportRateHz - last) > kGridTolerance)
    throw ConfigError(path.string() + ": ends at t = " + FormatNumber(last) + " s, which is not on the 5 ms grid from " +
                      FormatNumber(first) + " s");
  if (first < spline.t0_s() - kGridTolerance || last > spline.end_time_s() + kGridTolerance)
    throw ConfigError(path.string() + ": covers [" + FormatNumber(first) + ", " + FormatNumber(last) + "] s but " +
                      spline_origin + " covers only [" + FormatNumber(spline.t0_s()) + ", " +
                      FormatNumber(spline.end_time_s()) + "] s (not from the same run?)");
  std::vector<double> times(static_cast<size_t>(steps) + 1);
  for (size_t k = 0; k < times.size(); ++k) times[k] = first + static_cast<double>(k) / kExportRateHz;
  return times;
}

// ---- output ---------------------------------------------------------------

// out_dir as a directory: created when missing, refused when it is anything else.
void PrepareOutDir(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(dir, ec)) && !fs::is_directory(dir, ec))
    throw OutputDirError(dir.string() + ": exists and is not a directory (--out names the directory the files go into)");
  fs::create_directories(dir, ec);
  if (ec) throw OutputDirError(dir.string() + ": cannot create the directory: " + ec.message());
}

void WriteText(const fs::path& path, const std::string& text) {
  try {
    WriteFileAtomically(path.string(), text);
  } catch (const std::runtime_error& e) {
    throw OutputDirError(e.what());
  }
}

// The note beside a forced export (no format here can carry a comment).
std::string NotCertifiedText(const std::string& results_dir, const std::string& written,
                             const std::vector<std::string>& reasons) {
  std::string text = "NOT CERTIFIED: " + written + " was exported with `odori export --force` from " + results_dir +
                     ",\na run that does not pass with every limit certified. Do not play it on the robot.\n"
                     "Reasons (from its summary.json):\n";
  for (const std::string& r : reasons) text += "  - " + r + "\n";
  text += "(This note is a separate file because hrpsys-base's .pos reader, interpolator::load,\n"
          "reads numbers only and odori's CSV has no comment lines.)\n";
  return text;
}

}  // namespace

ExportOutcome RunExportCommand(const ExportCommandOptions& options) {
  // the format, then the results directory
  if (options.format != "hrpsys" && options.format != "csv")
    throw ConfigError("--format " + options.format + ": unknown export format (known: hrpsys, csv)");
  const fs::path dir(options.results_dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw ConfigError(options.results_dir + ": " + (fs::exists(dir, ec) ? "is not a directory" : "no such directory") +
                      " (RESULTS_DIR is the output of `odori run`, holding summary.json, spline.json and reference.csv)");
  const RunSummary summary = ReadSummary(ResultsFile(dir, kSummaryFile));
  const fs::path spline_path = ResultsFile(dir, kSplineFile);
  CubicSpline spline;
  try {
    spline = ReadSplineJson(spline_path.string());
  } catch (const SplineFormatError& e) {
    throw ConfigError(e.what());
  }
  const std::vector<double> times = ExportTimes(ResultsFile(dir, kReferenceFile), spline, spline_path.string());

  // the whole-body samples (also checks the joint order before any refusal)
  const JointOrder order = LoadJointOrder(options.joint_order.empty() ? DefaultJointOrderPath() : options.joint_order);
  const WholeBodySamples samples = SampleWholeBody(spline, spline_path.string(), order, times);

  // only a passing, certified run exports, unless forced
  ExportOutcome outcome;
  outcome.reasons = summary.reasons;
  if (!summary.reasons.empty() && !options.force) return outcome;
  outcome.forced = !summary.reasons.empty();

  // the files: the note of a forced export first, so the pattern never exists without it
  const fs::path out(options.out_dir);
  PrepareOutDir(out);
  const bool hrpsys = options.format == "hrpsys";
  const fs::path written = out / (summary.name + (hrpsys ? kPosSuffix : kWholeBodyCsvSuffix));
  if (outcome.forced) {
    const fs::path note = out / (summary.name + kNotCertifiedSuffix);
    WriteText(note, NotCertifiedText(options.results_dir, written.filename().string(), summary.reasons));
    outcome.files.push_back(note.string());
  }
  if (hrpsys) {
    WriteText(written, HrpsysPosText(samples));
  } else {
    CsvTable table;
    table.columns.push_back("time_s");
    table.columns.insert(table.columns.end(), samples.joint_names.begin(), samples.joint_names.end());
    table.values.resize(samples.angles.rows(), samples.angles.cols() + 1);
    for (Eigen::Index k = 0; k < samples.angles.rows(); ++k) table.values(k, 0) = samples.time_s[static_cast<size_t>(k)];
    table.values.rightCols(samples.angles.cols()) = samples.angles;
    try {
      WriteFileAtomically(written.string(), [&](const std::string& temp) { WriteCsv(table, temp); });
    } catch (const std::runtime_error& e) {
      throw OutputDirError(e.what());
    }
  }
  outcome.files.push_back(written.string());
  outcome.exported = true;
  return outcome;
}

}  // namespace odori
