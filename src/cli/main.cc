// odori: the command line. Thin: parse the arguments (cli/cli_args.h), call
// experiment/, map exceptions to the exit status of DESIGN.md §3:
// 0 pass, 1 fail, 2 bad input or config, 3 internal error.
#include <unistd.h>

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "experiment/commands.h"
#include "experiment/config.h"
#include "experiment/error_report.h"
#include "experiment/export_command.h"
#include "experiment/pipeline.h"
#include "experiment/sweep_command.h"

namespace odori {
namespace {

constexpr int kExitPass = 0;
constexpr int kExitFail = 1;

int Run(const CliArgs& cli) {
  ExperimentConfig config = LoadConfig(cli.target, cli.overrides);
  ApplyRunModes(config, cli.quick, cli.no_render);
  RunOptions options;
  if (cli.out) options.out_dir = *cli.out;
  options.quick = cli.quick;
  options.no_render = cli.no_render;
  options.log = &std::cerr;
  options.tty = isatty(STDERR_FILENO) == 1;
  const RunOutcome outcome = RunExperiment(config, options);
  for (const std::string& reason : outcome.reasons) std::cerr << "odori: fail: " << reason << "\n";
  std::cout << outcome.results_dir << "\n";
  if (outcome.pass != config.expect_pass)
    std::cerr << "odori: note: verdict " << (outcome.pass ? "pass" : "fail") << " but the config expects "
              << (config.expect_pass ? "pass" : "fail") << "\n";
  return outcome.pass ? kExitPass : kExitFail;
}

int Dispatch(const CliArgs& cli) {
  switch (cli.command) {
    case Command::kHelp:
      std::cout << HelpText(cli.help_topic);
      return kExitPass;
    case Command::kRun:
      return Run(cli);
    case Command::kRetarget: {
      RetargetCommandOptions options;
      options.clip = cli.target;
      options.out_dir = *cli.out;
      options.trim_s = cli.trim_s;
      options.model = cli.model;
      const int samples = RunRetargetCommand(options);
      std::cerr << "odori: " << samples << " samples at 200 Hz in " << options.out_dir << "/reference_raw.csv\n";
      return kExitPass;
    }
    case Command::kRender: {
      RenderCommandOptions options;
      options.results_dir = cli.target;
      options.camera = cli.camera;
      options.width = cli.width;
      options.height = cli.height;
      const int frames = RunRenderCommand(options);
      std::cerr << "odori: rendered " << frames << " frames into " << options.results_dir << "\n";
      return kExitPass;
    }
    case Command::kExport: {
      ExportCommandOptions options;
      options.results_dir = cli.target;
      options.format = cli.format;
      options.out_dir = *cli.out;
      options.force = cli.force;
      const ExportOutcome outcome = RunExportCommand(options);
      for (const std::string& reason : outcome.reasons)
        std::cerr << "odori: " << (outcome.exported ? "warning: exported although " : "refused: ") << reason << "\n";
      if (!outcome.exported) {
        std::cerr << "odori: refused: " << cli.target << " is not a passing, certified run; --force exports it anyway\n";
        return kExitFail;
      }
      for (const std::string& file : outcome.files) std::cout << file << "\n";
      return kExitPass;
    }
    case Command::kSweep: {
      SweepCommandOptions options;
      options.sweep_file = cli.target;
      options.out_dir = cli.out;
      options.slurm = cli.backend == SweepBackend::kSlurm;
      options.jobs = cli.jobs.value_or(0);
      options.dry_run = cli.dry_run;
      options.collect = cli.collect;
      options.quick = cli.quick;
      options.no_render = cli.no_render;
      options.overrides = cli.overrides;
      options.log = &std::cerr;
      options.out = &std::cout;
      const SweepOutcome outcome = RunSweepCommand(options);
      if (outcome.collected) {
        std::cerr << "odori: sweep: " << outcome.verdicts << " of " << outcome.cells << " cells have a verdict ("
                  << outcome.passed << " pass), " << outcome.not_run << " without (see sweep.csv), "
                  << outcome.skipped << " were finished before\n";
        std::cout << outcome.folder << "\n";
      }
      return outcome.exit_status();
    }
    case Command::kModelInfo:
      RunModelInfoCommand(cli.target, std::cout);
      return kExitPass;
  }
  return kExitInternal;
}

}  // namespace
}  // namespace odori

int main(int argc, char** argv) {
  using namespace odori;
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    return Dispatch(ParseCliArgs(args));
  } catch (...) {
    // one message on stderr; the exit status says which kind of failure
    return ReportError(std::current_exception(), std::cerr);
  }
}
