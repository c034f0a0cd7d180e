#include "experiment/sweep_cells.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiment/atomic_file.h"
#include "experiment/results_dir.h"
#include "experiment/subprocess.h"

namespace odori {
namespace {

namespace fs = std::filesystem;

// The one error line `odori run` prints ("odori: config error: ..."): the
// last line of the log that starts with "odori: "; else the last line (the
// shell's or the scheduler's word when odori itself did not start).
std::string ErrorLine(const std::string& log) {
  std::string found, last;
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    if (const size_t cr = line.rfind('\r'); cr != std::string::npos) line = line.substr(cr + 1);  // a tty redraw
    if (line.rfind("odori: ", 0) == 0) found = line.substr(7);
    if (!line.empty()) last = line;
  }
  return found.empty() ? last : found;
}

fs::path CheckedSweepPath(const std::string& dir) {
  std::error_code ec;
  const fs::path path = fs::absolute(fs::path(dir).lexically_normal()).lexically_normal();
  const fs::path cwd = fs::current_path(ec);
  const fs::file_status status = fs::symlink_status(path, ec);
  if (status.type() == fs::file_type::not_found) return path;
  if (fs::is_symlink(status)) throw OutputDirError("'" + dir + "': is a symbolic link; a sweep folder must be a folder");
  if (!fs::is_directory(status)) throw OutputDirError("'" + dir + "': exists and is not a folder");
  if (fs::equivalent(path, cwd, ec))
    throw OutputDirError("'" + dir + "': is the current directory; a sweep needs a folder of its own");
  if (!fs::is_regular_file(path / kSweepMarker) && !fs::is_empty(path, ec))
    throw OutputDirError("'" + dir + "': exists and is not a sweep folder odori wrote (it lacks " + kSweepMarker +
                         "); remove it or choose another --out");
  return path;
}

}  // namespace

const char* CellStatusName(CellStatus status) {
  switch (status) {
    case CellStatus::kPass: return "pass";
    case CellStatus::kFail: return "fail";
    case CellStatus::kError: return "error";
    case CellStatus::kPending: return "pending";
    case CellStatus::kStale: return "stale";
  }
  return "?";
}

SweepFolder SweepFolder::Open(const std::string& dir, Mode mode) {
  const fs::path path = CheckedSweepPath(dir);
  if (mode == Mode::kCheckOnly) return SweepFolder(path.string());
  if (mode == Mode::kMustExist) {
    if (!fs::is_directory(path))
      throw OutputDirError("'" + dir + "': no such sweep folder (run the sweep first, or give its --out)");
    return SweepFolder(path.string());
  }
  std::error_code ec;
  fs::create_directories(path / "logs", ec);
  if (!fs::is_directory(path / "logs"))
    throw OutputDirError("'" + dir + "': cannot create the sweep folder" + (ec ? ": " + ec.message() : ""));
  if (!fs::is_regular_file(path / kSweepMarker)) {
    std::ofstream marker(path / kSweepMarker, std::ios::binary);
    marker << "odori sweep folder: odori sweep adds and re-runs cells in it\n";
    if (!marker) throw OutputDirError("'" + dir + "': cannot write " + kSweepMarker);
  }
  return SweepFolder(path.string());
}

std::string SweepFolder::CellDir(const std::string& cell) const { return (fs::path(path_) / cell).string(); }

std::string SweepFolder::LogFile(const std::string& cell, const char* extension) const {
  return (fs::path(path_) / "logs" / (cell + "." + extension)).string();
}

std::vector<std::string> SweepFolder::CellCommand(const std::string& program, const SweepCell& cell, bool quick,
                                                  bool no_render) const {
  std::vector<std::string> command = {program, "run", cell.experiment, "--out", CellDir(cell.name)};
  for (const ConfigOverride& o : cell.overrides) {
    command.push_back("--set");
    command.push_back(o.key + "=" + o.value);
  }
  if (quick) command.push_back("--quick");
  if (no_render) command.push_back("--no-render");
  return command;
}

void SweepFolder::MarkStarted(const std::string& cell, const std::vector<std::string>& command) const {
  std::error_code ec;
  fs::remove(LogFile(cell, "exit"), ec);
  WriteFileAtomically(LogFile(cell, "cmd"), ShellQuoted({command.begin() + 1, command.end()}) + "\n");
}

void SweepFolder::MarkEnded(const std::string& cell, int exit_status) const {
  WriteFileAtomically(LogFile(cell, "exit"), std::to_string(exit_status) + "\n");
}

CellState SweepFolder::State(const std::string& cell, const std::vector<std::string>& command) const {
  CellState state;
  const std::string exit_text = ReadSmallFile(LogFile(cell, "exit"));
  if (exit_text.empty()) return state;  // never started, or still running
  try {
    size_t used = 0;
    state.exit_status = std::stoi(exit_text, &used);
  } catch (const std::exception&) {
    state.message = LogFile(cell, "exit") + ": not an exit status";
    return state;
  }
  const bool same = ReadSmallFile(LogFile(cell, "cmd")) == ShellQuoted({command.begin() + 1, command.end()}) + "\n";
  const fs::path results(CellDir(cell));
  const bool finished = fs::is_regular_file(results / kResultsMarker) && fs::is_regular_file(results / "summary.json");
  const int code = *state.exit_status;
  if (code == 0 || code == 1) {
    if (!finished) {
      state.message = "exit " + std::to_string(code) + " but " + results.string() + " is not a finished results dir";
      return state;
    }
    state.status = !same ? CellStatus::kStale : code == 0 ? CellStatus::kPass : CellStatus::kFail;
    return state;
  }
  state.status = same ? CellStatus::kError : CellStatus::kStale;
  state.message = ErrorLine(ReadLogTail(LogFile(cell, "log")));
  if (state.message.empty())
    state.message = code < 0 ? "killed by signal " + std::to_string(-code) : "exit " + std::to_string(code);
  return state;
}

std::string ShellQuoted(const std::vector<std::string>& words) {
  std::string line;
  for (const std::string& w : words) {
    if (!line.empty()) line += ' ';
    const bool plain = !w.empty() && w.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                         "0123456789_./=:,+-@%") == std::string::npos;
    if (plain) {
      line += w;
      continue;
    }
    line += '\'';
    for (char c : w) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += '\'';
  }
  return line;
}

}  // namespace odori
