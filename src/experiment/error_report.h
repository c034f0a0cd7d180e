// ReportError: the one line and the exit status of a failed command
// (DESIGN.md §3): 2 for bad input, 3 for odori's own failure or a tool's.
#pragma once

#include <exception>
#include <ostream>

namespace odori {

// Writes "odori: <label>: <message>" for `error` to `out`, the message
// escaped for the terminal (it may quote input bytes), and returns the exit
// status: Error::exit_status() for odori's errors, 3 for anything else.
int ReportError(const std::exception_ptr& error, std::ostream& out);

}  // namespace odori
