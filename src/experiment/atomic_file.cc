#include "experiment/atomic_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace odori {

namespace fs = std::filesystem;

void WriteFileAtomically(const std::string& path, const std::function<void(const std::string& temp)>& write) {
  // hidden beside the target: same file system, and no reader takes it for the file
  const fs::path target(path);
  const std::string temp =
      (target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(static_cast<long>(::getpid()))))
          .string();
  std::error_code ignored;
  try {
    write(temp);
  } catch (const std::exception& e) {
    fs::remove(temp, ignored);
    throw std::runtime_error(path + ": cannot write: " + e.what());
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    fs::remove(temp, ignored);
    throw std::runtime_error(path + ": cannot write (rename from " + fs::path(temp).filename().string() +
                             " failed: " + ec.message() + ")");
  }
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  WriteFileAtomically(path, [&](const std::string& temp) {
    std::ofstream out(temp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot open " + temp + " for writing");
    out << text;
    out.close();
    if (!out) throw std::runtime_error("write to " + temp + " failed");
  });
}

std::string ReadSmallFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace odori
