#include "experiment/sweep_command.h"

#include <unistd.h>

#include <filesystem>
#include <ostream>
#include <thread>

#include "experiment/results_dir.h"
#include "experiment/sweep_local.h"
#include "experiment/sweep_report.h"
#include "experiment/sweep_slurm.h"

namespace odori {
namespace {

namespace fs = std::filesystem;

// This odori binary, which runs the cells.
std::string ThisProgram() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("sweep: cannot find the odori binary (/proc/self/exe): " + ec.message());
  return self.string();
}

}  // namespace

SweepOutcome RunSweepCommand(const SweepCommandOptions& options) {
  const SweepSpec spec = LoadSweepSpec(options.sweep_file);
  const std::vector<SweepCell> cells = ExpandCells(spec, options.overrides);
  // every cell's config, before any work: a bad grid value fails the sweep, not a cell
  for (const SweepCell& cell : cells) {
    try {
      LoadConfig(cell.experiment, cell.overrides);
    } catch (const ConfigError& e) {
      throw ConfigError(options.sweep_file + ": cell " + cell.name + ": " + e.what());
    }
  }

  const std::string dir = options.out_dir ? *options.out_dir : (fs::path("results") / spec.name).string();
  using Mode = SweepFolder::Mode;
  const Mode mode = options.collect ? Mode::kMustExist : options.dry_run ? Mode::kCheckOnly : Mode::kCreate;
  const SweepFolder folder = SweepFolder::Open(dir, mode);
  std::optional<DirLock> lock;
  if (!options.dry_run) lock.emplace(folder.path());  // one sweep writes a folder at a time

  // a job of this folder still on the cluster would run the same cells twice
  if (!options.dry_run && !options.collect)
    if (const std::string job = ActiveSlurmJob(folder); !job.empty())
      throw OutputDirError("'" + folder.path() + "': Slurm job " + job + " of this sweep is still queued or running; " +
                           "wait for it (squeue -j " + job + ") or cancel it (scancel " + job + "), then rerun");

  const std::string program = ThisProgram();
  std::vector<std::vector<std::string>> commands;
  std::vector<LocalJob> todo;
  SweepOutcome outcome;
  outcome.folder = folder.path();
  outcome.cells = static_cast<int>(cells.size());
  for (const SweepCell& cell : cells) {
    commands.push_back(folder.CellCommand(program, cell, options.quick, options.no_render));
    const CellStatus status = folder.State(cell.name, commands.back()).status;
    if (status == CellStatus::kPass || status == CellStatus::kFail)
      ++outcome.skipped;
    else
      todo.push_back(LocalJob{cell.name, commands.back()});
  }
  std::ostream* log = options.log;

  if (!options.collect && !todo.empty()) {
    if (options.slurm) {
      const std::string script = SlurmScript(folder, spec.name, todo);
      if (options.dry_run) {
        if (options.out) *options.out << script;
        return outcome;
      }
      outcome.job_id = SubmitSlurm(folder, script, todo);
      if (log)
        *log << "odori: sweep: submitted Slurm job " << outcome.job_id << " (" << todo.size() << " of " << cells.size()
             << " cells; " << outcome.skipped << " finished before); when it ends: odori sweep " << options.sweep_file
             << " --collect" << (options.out_dir ? " --out " + *options.out_dir : "") << " (with the same --set, --quick, --no-render)\n";
      return outcome;
    }
    const int jobs = options.jobs > 0 ? options.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    if (log)
      *log << "odori: sweep: " << cells.size() << " cells, " << outcome.skipped << " finished before, " << todo.size()
           << " to run, " << jobs << " at a time, in " << folder.path() << "\n";
    std::ostream null_log(nullptr);
    RunLocalPool(folder, todo, jobs, log ? *log : null_log);
  } else if (options.dry_run) {
    if (log) *log << "odori: sweep: every cell is finished; nothing to submit\n";
    return outcome;
  }

  const std::vector<SweepRow> rows = CollectSweep(folder, cells, commands);
  WriteSweepReport(folder, spec, rows);
  outcome.collected = true;
  for (const SweepRow& row : rows) {
    const bool verdict = row.state.status == CellStatus::kPass || row.state.status == CellStatus::kFail;
    outcome.verdicts += verdict;
    outcome.passed += row.state.status == CellStatus::kPass;
    outcome.not_run += !verdict;
  }
  return outcome;
}

}  // namespace odori
