#include "experiment/sweep_report.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiment/atomic_file.h"
#include "experiment/config.h"
#include "experiment/number_format.h"
#include "experiment/plots.h"
#include "experiment/results_index.h"

namespace odori {
namespace {

namespace fs = std::filesystem;

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string Optional(const std::optional<double>& v, double scale = 1.0) {
  return v ? FormatNumber(*v * scale) : "";
}

const char* const kLimitKinds[] = {"angle", "velocity", "acceleration", "torque"};
const char* const kStages[] = {"total", "fit", "refine", "replay", "render", "report"};

}  // namespace

std::vector<SweepRow> CollectSweep(const SweepFolder& folder, const std::vector<SweepCell>& cells,
                                   const std::vector<std::vector<std::string>>& commands) {
  std::vector<SweepRow> rows;
  for (size_t k = 0; k < cells.size(); ++k) {
    SweepRow row;
    row.cell = cells[k];
    row.state = folder.State(cells[k].name, commands[k]);
    if (row.state.status == CellStatus::kPass || row.state.status == CellStatus::kFail) {
      const fs::path summary_path = fs::path(folder.CellDir(cells[k].name)) / "summary.json";
      try {
        std::ifstream in(summary_path);
        const nlohmann::json summary = nlohmann::json::parse(in);
        row.digest = DigestSummary(summary);
        if (summary.contains("reasons") && summary["reasons"].is_array())
          for (const auto& r : summary["reasons"])
            if (r.is_string()) row.fail_reasons += (row.fail_reasons.empty() ? "" : "; ") + r.get<std::string>();
      } catch (const std::exception& e) {
        row.state.status = CellStatus::kError;
        row.state.message = summary_path.string() + ": not valid JSON: " + e.what();
      }
    }
    rows.push_back(row);
  }
  return rows;
}

std::string SweepCsv(const SweepSpec& spec, const std::vector<SweepRow>& rows) {
  std::ostringstream csv;
  csv << "cell,experiment";
  for (const SweepAxis& a : spec.axes) csv << "," << CsvField(a.key);
  csv << ",status,exit_status,verdict,rms_error_rad,max_error_rad";
  for (const char* kind : kLimitKinds) csv << "," << kind << "_ratio";
  csv << ",self_distance_mm,self_margin_mm,tracking_ratio,stop,stop_time_s";
  for (const char* stage : kStages) csv << ",time_" << stage << "_s";
  csv << ",message\n";
  for (const SweepRow& row : rows) {
    const RunDigest& d = row.digest;
    csv << CsvField(row.cell.name) << "," << CsvField(fs::path(row.cell.experiment).stem().string());
    for (const std::string& v : row.cell.values) csv << "," << CsvField(v);
    csv << "," << CellStatusName(row.state.status) << ","
        << (row.state.exit_status ? std::to_string(*row.state.exit_status) : "") << "," << CsvField(d.verdict) << ","
        << Optional(d.rms_error_rad) << "," << Optional(d.max_error_rad);
    for (const char* kind : kLimitKinds) {
      const auto it = d.peak_ratio.find(kind);
      csv << "," << (it == d.peak_ratio.end() ? "" : FormatNumber(it->second));
    }
    csv << "," << Optional(d.self_distance_m, 1000.0) << "," << Optional(d.self_margin_m, 1000.0) << ","
        << Optional(d.tracking_ratio) << "," << CsvField(d.stop) << "," << Optional(d.stop_time_s);
    for (const char* stage : kStages) {
      const auto it = d.timings_s.find(stage);
      csv << "," << (it == d.timings_s.end() ? "" : FormatNumber(it->second));
    }
    const std::string message = row.state.status == CellStatus::kFail ? row.fail_reasons : row.state.message;
    csv << "," << CsvField(message) << "\n";
  }
  return csv.str();
}

void WriteSweepReport(const SweepFolder& folder, const SweepSpec& spec, const std::vector<SweepRow>& rows) {
  const fs::path dir(folder.path());
  WriteFileAtomically((dir / "sweep.csv").string(), SweepCsv(spec, rows));
  std::vector<std::string> args = {SourceRoot() + "/render/sweep_heatmap.py", (dir / "sweep.csv").string(),
                                   (dir / "heatmap.png").string()};
  for (const SweepAxis& a : spec.axes) args.push_back(a.key);
  RunPythonScript(args, (dir / ".heatmap.log").string(), "sweep heatmap");

  IndexPage page;
  page.title = "odori sweep " + spec.name;
  page.heatmap_png = "heatmap.png";
  page.csv = "sweep.csv";
  for (const SweepRow& row : rows)
    if (row.state.status != CellStatus::kPass && row.state.status != CellStatus::kFail)
      page.failed_cells.emplace_back(row.cell.name,
                                     std::string(CellStatusName(row.state.status)) +
                                         (row.state.message.empty() ? "" : ": " + row.state.message));
  WriteResultsIndex(dir.string());
  WriteResultsIndexHtml(dir.string(), page);
}

}  // namespace odori
