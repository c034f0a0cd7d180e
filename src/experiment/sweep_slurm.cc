#include "experiment/sweep_slurm.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiment/atomic_file.h"
#include "experiment/results_dir.h"
#include "experiment/subprocess.h"

namespace odori {
namespace {

namespace fs = std::filesystem;

// The first executable `name` on PATH, or "" when there is none.
std::string FindOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate)) return candidate.string();
  }
  return "";
}

std::string Trimmed(const std::string& text) {
  const size_t end = text.find_last_not_of(" \t\r\n");
  return end == std::string::npos ? "" : text.substr(0, end + 1);
}

}  // namespace

std::string SlurmScript(const SweepFolder& folder, const std::string& job_name, const std::vector<LocalJob>& list) {
  const std::string logs = (fs::path(folder.path()) / "logs").string();
  // sbatch reads #SBATCH lines unquoted, and % starts its filename patterns
  if (logs.find_first_of(" \t\n%") != std::string::npos)
    throw OutputDirError("'" + folder.path() + "': the Slurm backend needs a sweep folder path without spaces or %" +
                         " (sbatch's --output line cannot quote it); choose another --out");
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# odori sweep " << job_name << ": one array task per cell; written by odori sweep --backend slurm.\n"
    << "# Each task runs one `odori run`, its output in logs/<cell>.log and its exit\n"
    << "# status in logs/<cell>.exit; then `odori sweep SWEEP.yaml --collect` gathers them.\n"
    << "#SBATCH --job-name=" << ShellQuoted({"odori-" + job_name}) << "\n"
    << "#SBATCH --array=0-" << (list.size() - 1) << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << logs << "/slurm-%A_%a.out\n"
    << "set -u\n"
    << "cells=(";
  for (const LocalJob& job : list) s << "\n  " << ShellQuoted({job.cell});
  s << "\n)\n"
    << "cell=${cells[$SLURM_ARRAY_TASK_ID]}\n"
    << "logs=" << ShellQuoted({logs}) << "\n"
    << "case $SLURM_ARRAY_TASK_ID in\n";
  for (size_t k = 0; k < list.size(); ++k) s << "  " << k << ") " << ShellQuoted(list[k].command) << " ;;\n";
  s << "esac >\"$logs/$cell.log\" 2>&1\n"
    << "code=$?\n"
    << "echo \"$code\" >\"$logs/$cell.exit.tmp-$$\" && mv -f \"$logs/$cell.exit.tmp-$$\" \"$logs/$cell.exit\"\n"
    << "exit \"$code\"\n";
  return s.str();
}

std::string ActiveSlurmJob(const SweepFolder& folder) {
  const fs::path dir = fs::path(folder.path()) / "slurm";
  const std::string id = Trimmed(ReadSmallFile((dir / "job_id").string()));
  const std::string squeue = FindOnPath("squeue");
  if (id.empty() || squeue.empty()) return "";
  // squeue -h -j ID prints the job's pending or running tasks; an ended job
  // prints nothing (or fails as an unknown id once slurmctld forgot it)
  const std::string log = (dir / "squeue.log").string();
  const int code = WaitFor(SpawnLogged({squeue, "-h", "-j", id}, log));
  const std::string output = Trimmed(ReadLogTail(log));
  std::error_code ec;
  fs::remove(log, ec);
  return code == 0 && !output.empty() ? id : "";
}

std::string SubmitSlurm(const SweepFolder& folder, const std::string& script, const std::vector<LocalJob>& list) {
  const std::string sbatch = FindOnPath("sbatch");
  if (sbatch.empty())
    throw SlurmError("sbatch is not on PATH: --backend slurm runs on a Slurm login node (or use --backend local)");
  const fs::path dir = fs::path(folder.path()) / "slurm";
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path script_path = dir / "sweep.sbatch";
  {
    std::ofstream out(script_path, std::ios::binary);
    out << script;
    if (!out) throw std::runtime_error(script_path.string() + ": cannot write");
  }
  for (const LocalJob& job : list) folder.MarkStarted(job.cell, job.command);

  const std::string log = (dir / "sbatch.log").string();
  const int code = WaitFor(SpawnLogged({sbatch, "--parsable", script_path.string()}, log));
  const std::string output = Trimmed(ReadLogTail(log));
  if (code != 0) throw SlurmError("sbatch " + script_path.string() + " failed (exit " + std::to_string(code) + "): " + output);
  // --parsable prints "<job id>" or "<job id>;<cluster>", possibly after warnings
  const std::string last = output.substr(output.find_last_of('\n') == std::string::npos ? 0 : output.find_last_of('\n') + 1);
  const std::string id = last.substr(0, last.find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw SlurmError("sbatch printed no job id: " + output);
  std::ofstream(dir / "job_id", std::ios::binary) << id << "\n";
  return id;
}

}  // namespace odori
