// Files that readers see whole or not at all: written to `.<name>.tmp-<pid>`
// beside `path` and renamed over it (rename(2) is atomic within a file system).
#pragma once

#include <functional>
#include <string>

namespace odori {

// Calls write(temp) to fill the temporary file, then renames it to `path`;
// the temporary file is removed when either step fails.
// @throws std::runtime_error naming `path` and the cause.
void WriteFileAtomically(const std::string& path, const std::function<void(const std::string& temp)>& write);

// The same for a text.
void WriteFileAtomically(const std::string& path, const std::string& text);

// The whole file, "" when it cannot be read (small files odori wrote).
std::string ReadSmallFile(const std::string& path);

}  // namespace odori
