// The Slurm backend of `odori sweep`: one sbatch job array, one task per
// cell still to run. Each task runs its cell's `odori run` with the output
// in logs/<cell>.log and writes logs/<cell>.exit as the local pool does, so
// `odori sweep SWEEP.yaml --collect` reads both backends alike. The sweep
// folder and the odori binary must be on a file system every node sees.
#pragma once

#include <string>
#include <vector>

#include "base/error.h"
#include "experiment/sweep_local.h"

namespace odori {

// A failure of the Slurm tools (sbatch missing or refusing the job): not
// the user's input, exit 3 with sbatch's own message.
class SlurmError : public Error {
 public:
  explicit SlurmError(const std::string& message) : Error(kExitInternal, "internal error (slurm: sbatch failed)", message) {}
};

// The sbatch script for `list` (array index k runs list[k]). `job_name` is
// the sweep's name; each task asks for one CPU. @throws OutputDirError when
// the folder's path has a space or % (sbatch cannot quote its --output).
std::string SlurmScript(const SweepFolder& folder, const std::string& job_name, const std::vector<LocalJob>& list);

// The id in slurm/job_id when that job is still queued or running (squeue
// lists it), else "". Without squeue on PATH nothing can be running: "".
std::string ActiveSlurmJob(const SweepFolder& folder);

// Writes `script` to slurm/sweep.sbatch, marks every cell started, submits
// it with `sbatch --parsable` (found on PATH) and writes slurm/job_id.
// Returns the job id. @throws SlurmError with sbatch's output.
std::string SubmitSlurm(const SweepFolder& folder, const std::string& script, const std::vector<LocalJob>& list);

}  // namespace odori
