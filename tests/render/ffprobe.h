// Probe of an MP4 by the real `ffprobe` program (decodes every frame).
#pragma once

#include <cstdio>
#include <map>
#include <sstream>
#include <string>

namespace odori {
namespace testing {

// Keys codec_name, pix_fmt, width, height, nb_read_frames of the first video
// stream; empty when ffprobe cannot read the file.
inline std::map<std::string, std::string> ProbeVideo(const std::string& path) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,pix_fmt,width,height,nb_read_frames -of default=nw=1 '" +
      path + "' 2>/dev/null";
  std::map<std::string, std::string> fields;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return fields;
  char line[256];
  while (std::fgets(line, sizeof(line), pipe)) {
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    const size_t eq = s.find('=');
    if (eq != std::string::npos) fields[s.substr(0, eq)] = s.substr(eq + 1);
  }
  pclose(pipe);
  return fields;
}

}  // namespace testing
}  // namespace odori
