// Error: what odori reports in one line and an exit status (DESIGN.md §3).
// Each failure odori foresees derives from it: InputError for the user's
// input (exit 2), Error itself for a tool or the machine failing (exit 3),
// so the command line catches one type. Header-only, below every library.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace odori {

inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInternal = 3;

class Error : public std::runtime_error {
 public:
  // `label` names what failed for the message's prefix ("config error").
  Error(int exit_status, std::string label, const std::string& message)
      : std::runtime_error(message), exit_status_(exit_status), label_(std::move(label)) {}
  int exit_status() const { return exit_status_; }
  const std::string& label() const { return label_; }

 private:
  int exit_status_;
  std::string label_;
};

// The user's input is at fault: the message names the file, field or line
// and the rule broken.
class InputError : public Error {
 public:
  InputError(std::string label, const std::string& message) : Error(kExitBadInput, std::move(label), message) {}
};

}  // namespace odori
