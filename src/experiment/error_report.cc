#include "experiment/error_report.h"

#include <new>
#include <string>

#include "base/error.h"
#include "motion/text_encoding.h"

namespace odori {

int ReportError(const std::exception_ptr& error, std::ostream& out) {
  auto line = [&](int status, const std::string& label, const std::string& message) {
    out << "odori: " << label << ": " << EscapeForTerminal(message) << "\n";
    return status;
  };
  // exit 3 is odori's own failure or a missing tool, never the user's input
  const std::string bug = "internal error (a bug in odori, not in your input; please report it with the command)";
  try {
    std::rethrow_exception(error);
  } catch (const Error& e) {
    return line(e.exit_status(), e.label(), e.what());
  } catch (const std::bad_alloc&) {
    return line(kExitInternal, bug, "out of memory (an input limit let too much through)");
  } catch (const std::exception& e) {
    return line(kExitInternal, bug, e.what());
  } catch (...) {
    return line(kExitInternal, bug, "unknown exception");
  }
}

}  // namespace odori
