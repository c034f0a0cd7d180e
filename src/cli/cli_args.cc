#include "cli/cli_args.h"

#include <cmath>
#include <cstdlib>

namespace odori {
namespace {

constexpr char kRunUsage[] =
    "odori run EXPERIMENT.yaml [--out DIR] [--set key=value]... [--no-render] [--quick]\n"
    "    parse -> retarget -> fit -> refine -> replay -> render -> report into DIR\n"
    "    (default results/<name>, written as DIR.tmp-<pid> and renamed when complete).\n"
    "    --set overrides any config key by its dotted path (value parsed as YAML);\n"
    "    --quick uses the first quick.duration_s of the clip and renders small;\n"
    "    --no-render skips frames and video.\n";
constexpr char kRetargetUsage[] =
    "odori retarget CLIP.bvh|builtin:demo --out DIR [--trim S] [--model MJCF]\n"
    "    writes DIR/reference_raw.csv (200 Hz joint angles) and DIR/retarget.json.\n";
constexpr char kRenderUsage[] =
    "odori render RESULTS_DIR [--camera NAME] [--width W --height H]\n"
    "    re-renders a finished run from its config.resolved.yaml, replay.csv and summary.json.\n";
constexpr char kModelInfoUsage[] =
    "odori model-info MJCF\n"
    "    prints the joint table (ranges, velocity and effort limits, gains).\n";
constexpr char kExportUsage[] =
    "odori export RESULTS_DIR --format hrpsys|csv --out DIR [--force]\n"
    "    writes a passing, certified run as hrpsys-base SequencePlayer patterns\n"
    "    (<name>.pos ..., 5 ms steps, the whole-body joint order of models/hrp2_joint_order.yaml)\n"
    "    or as a whole-body CSV; a failing run is refused (exit 1) unless --force.\n";
constexpr char kSweepUsage[] =
    "odori sweep SWEEP.yaml [--backend local|slurm] [-j N] [--dry-run] [--collect]\n"
    "            [--out DIR] [--set key=value]... [--no-render] [--quick]\n"
    "    one `odori run` per cell of experiments x grid into DIR (default results/<sweep>),\n"
    "    then sweep.csv, heatmap.png and index.html; cells already finished are skipped.\n"
    "    local: N cells at once (default: the number of cores); slurm: an sbatch job array\n"
    "    (--dry-run prints the script; --collect gathers the finished cells afterwards).\n"
    "    --set, --quick and --no-render apply to every cell.\n";
constexpr char kExitCodes[] =
    "exit status: 0 verdict pass, 1 verdict fail, 2 bad input or config, 3 internal error.\n";

double ParseNumber(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw UsageError(option + " " + text + ": must be a number");
  return v;
}

int ParsePixels(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || v < 16 || v > 4096)
    throw UsageError(option + " " + text + ": must be an integer in [16, 4096]");
  return static_cast<int>(v);
}

}  // namespace

std::string HelpText(const std::string& topic) {
  if (topic == "run") return kRunUsage;
  if (topic == "retarget") return kRetargetUsage;
  if (topic == "render") return kRenderUsage;
  if (topic == "model-info") return kModelInfoUsage;
  if (topic == "export") return kExportUsage;
  if (topic == "sweep") return kSweepUsage;
  return std::string("odori: HRP-2 upper-body dance validation (BVH -> certified spline -> MuJoCo replay -> video)\n\n") +
         "usage:\n  " + kRunUsage + "  " + kRetargetUsage + "  " + kRenderUsage + "  " + kModelInfoUsage +
         "  " + kExportUsage + "  " + kSweepUsage +
         "  odori --help | odori help COMMAND\n\n" + kExitCodes;
}

CliArgs ParseCliArgs(const std::vector<std::string>& args) {
  CliArgs cli;
  if (args.empty()) throw UsageError("missing command (run, retarget, render, model-info, export, sweep); see odori --help");
  const std::string& name = args[0];
  if (name == "--help" || name == "-h" || name == "help") {
    cli.command = Command::kHelp;
    if (args.size() > 1) cli.help_topic = args[1];
    return cli;
  }
  if (name == "run")
    cli.command = Command::kRun;
  else if (name == "retarget")
    cli.command = Command::kRetarget;
  else if (name == "render")
    cli.command = Command::kRender;
  else if (name == "model-info")
    cli.command = Command::kModelInfo;
  else if (name == "export")
    cli.command = Command::kExport;
  else if (name == "sweep")
    cli.command = Command::kSweep;
  else
    throw UsageError("unknown command '" + name + "' (known: run, retarget, render, model-info, export, sweep); see odori --help");

  // options valid for this command; each value-taking option needs a value
  auto allowed = [&](const std::string& option) {
    switch (cli.command) {
      case Command::kRun: return option == "--out" || option == "--set" || option == "--no-render" || option == "--quick";
      case Command::kRetarget: return option == "--out" || option == "--trim" || option == "--model";
      case Command::kRender: return option == "--camera" || option == "--width" || option == "--height";
      case Command::kExport: return option == "--format" || option == "--out" || option == "--force";
      case Command::kSweep:
        return option == "--backend" || option == "--jobs" || option == "--dry-run" || option == "--collect" ||
               option == "--out" || option == "--set" || option == "--no-render" || option == "--quick";
      default: return false;
    }
  };
  std::vector<std::string> positional;
  for (size_t i = 1; i < args.size(); ++i) {
    std::string arg = args[i];
    if (arg == "-j") arg = "--jobs";  // make's spelling
    if (arg == "--help" || arg == "-h") {
      cli.help_topic = name;
      cli.command = Command::kHelp;
      return cli;
    }
    if (arg.rfind("--", 0) != 0 || arg == "--") {
      positional.push_back(arg);
      continue;
    }
    // --option=value is the same as --option value
    std::optional<std::string> inline_value;
    if (const size_t eq = arg.find('='); eq != std::string::npos) {
      inline_value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
    }
    if (!allowed(arg)) throw UsageError("odori " + name + ": unknown option " + arg + "; see odori help " + name);
    if (arg == "--no-render" || arg == "--quick" || arg == "--force" || arg == "--dry-run" || arg == "--collect") {
      if (inline_value) throw UsageError("odori " + name + ": " + arg + " takes no value");
      bool& flag = arg == "--quick"     ? cli.quick
                   : arg == "--no-render" ? cli.no_render
                   : arg == "--force"     ? cli.force
                   : arg == "--dry-run"   ? cli.dry_run
                                          : cli.collect;
      flag = true;
      continue;
    }
    std::string value;
    if (inline_value) {
      value = *inline_value;
    } else {
      if (i + 1 >= args.size()) throw UsageError("odori " + name + ": " + arg + " needs a value");
      value = args[++i];
    }
    if (arg == "--out") {
      if (value.empty()) throw UsageError("odori " + name + ": --out needs a directory");
      cli.out = value;
    } else if (arg == "--set") {
      try {
        cli.overrides.push_back(ParseOverride(value));
      } catch (const ConfigError& e) {
        throw UsageError(e.what());
      }
    } else if (arg == "--trim") {
      cli.trim_s = ParseNumber(arg, value);
      if (*cli.trim_s < 0.0) throw UsageError("--trim " + value + ": must be >= 0 [s]");
    } else if (arg == "--model") {
      cli.model = value;
    } else if (arg == "--camera") {
      if (value.empty()) throw UsageError("--camera needs a camera name");
      cli.camera = value;
    } else if (arg == "--width") {
      cli.width = ParsePixels(arg, value);
    } else if (arg == "--height") {
      cli.height = ParsePixels(arg, value);
    } else if (arg == "--format") {
      if (value != "hrpsys" && value != "csv")
        throw UsageError("odori export: --format " + value + ": unknown format (known: hrpsys, csv)");
      cli.format = value;
    } else if (arg == "--backend") {
      if (value != "local" && value != "slurm")
        throw UsageError("odori sweep: --backend " + value + ": unknown backend (known: local, slurm)");
      cli.backend = value == "slurm" ? SweepBackend::kSlurm : SweepBackend::kLocal;
    } else if (arg == "--jobs") {
      char* end = nullptr;
      const long v = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || end != value.c_str() + value.size() || v < 1 || v > 1024)
        throw UsageError("odori sweep: -j " + value + ": must be an integer in [1, 1024]");
      cli.jobs = static_cast<int>(v);
    }
  }

  // exactly one positional argument per command
  static const char* kWhat[] = {"", "EXPERIMENT.yaml", "CLIP.bvh", "RESULTS_DIR", "MJCF", "RESULTS_DIR", "SWEEP.yaml"};
  const char* what = kWhat[static_cast<int>(cli.command)];
  if (positional.empty()) throw UsageError("odori " + name + ": missing " + what + "; see odori help " + name);
  if (positional.size() > 1) throw UsageError("odori " + name + ": unexpected argument '" + positional[1] + "'");
  cli.target = positional[0];
  if (cli.command == Command::kRetarget && !cli.out) throw UsageError("odori retarget: --out DIR is required");
  if (cli.command == Command::kExport) {
    if (cli.format.empty()) throw UsageError("odori export: --format hrpsys|csv is required");
    if (!cli.out) throw UsageError("odori export: --out DIR is required");
  }
  if (cli.command == Command::kSweep) {
    if (cli.jobs && cli.backend != SweepBackend::kLocal)
      throw UsageError("odori sweep: -j applies to --backend local (Slurm schedules the cells itself)");
    if (cli.dry_run && cli.backend != SweepBackend::kSlurm)
      throw UsageError("odori sweep: --dry-run applies to --backend slurm (it prints the sbatch script)");
    if (cli.dry_run && cli.collect) throw UsageError("odori sweep: --dry-run and --collect exclude each other");
  }
  if (cli.width.has_value() != cli.height.has_value())
    throw UsageError("odori render: --width and --height go together");
  return cli;
}

}  // namespace odori
