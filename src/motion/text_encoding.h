// Text that enters from files and command lines: UTF-8 validity, and the
// escaping that keeps a message about bad bytes from writing them raw to a
// terminal (an ESC in a clip must not become a terminal command).
#pragma once

#include <string>
#include <string_view>

namespace odori {

// True when `text` is well-formed UTF-8 (RFC 3629: no overlongs, no
// surrogates, nothing above U+10FFFF).
bool IsValidUtf8(std::string_view text);

// Offset of the first byte that breaks UTF-8, or std::string_view::npos.
size_t FirstInvalidUtf8(std::string_view text);

// `text` with every byte that is not printable UTF-8 written as \xNN:
// invalid sequences, C0 controls but tab and newline, DEL and C1 controls.
std::string EscapeForTerminal(std::string_view text);

}  // namespace odori
