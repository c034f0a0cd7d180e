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
  return std::string("odori: HRP-2 upper-body dance validation (BVH -> certified spline -> MuJoCo replay -> video)\n\n") +
         "usage:\n  " + kRunUsage + "  " + kRetargetUsage + "  " + kRenderUsage + "  " + kModelInfoUsage +
         "  odori --help | odori help COMMAND\n\n" + kExitCodes;
}

CliArgs ParseCliArgs(const std::vector<std::string>& args) {
  CliArgs cli;
  if (args.empty()) throw UsageError("missing command (run, retarget, render, model-info); see odori --help");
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
  else
    throw UsageError("unknown command '" + name + "' (known: run, retarget, render, model-info); see odori --help");

  // options valid for this command; each value-taking option needs a value
  auto allowed = [&](const std::string& option) {
    switch (cli.command) {
      case Command::kRun: return option == "--out" || option == "--set" || option == "--no-render" || option == "--quick";
      case Command::kRetarget: return option == "--out" || option == "--trim" || option == "--model";
      case Command::kRender: return option == "--camera" || option == "--width" || option == "--height";
      default: return false;
    }
  };
  std::vector<std::string> positional;
  for (size_t i = 1; i < args.size(); ++i) {
    std::string arg = args[i];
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
    if (arg == "--no-render" || arg == "--quick") {
      if (inline_value) throw UsageError("odori " + name + ": " + arg + " takes no value");
      (arg == "--quick" ? cli.quick : cli.no_render) = true;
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
    }
  }

  // exactly one positional argument per command
  static const char* kWhat[] = {"", "EXPERIMENT.yaml", "CLIP.bvh", "RESULTS_DIR", "MJCF"};
  const char* what = kWhat[static_cast<int>(cli.command)];
  if (positional.empty()) throw UsageError("odori " + name + ": missing " + what + "; see odori help " + name);
  if (positional.size() > 1) throw UsageError("odori " + name + ": unexpected argument '" + positional[1] + "'");
  cli.target = positional[0];
  if (cli.command == Command::kRetarget && !cli.out) throw UsageError("odori retarget: --out DIR is required");
  if (cli.width.has_value() != cli.height.has_value())
    throw UsageError("odori render: --width and --height go together");
  return cli;
}

}  // namespace odori
