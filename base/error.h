#pragma once
// Errors caused by bad input (a file, a scene, an argument). Programming errors
// are asserts; these are for things a user can fix, so the message must name
// where the problem is ("ball.obj:12: face index 40 out of range (1..38)").
#include <stdexcept>
#include <string>

namespace squashpose {

/// Bad input from a user. what() is one line, already naming file/line or path.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace squashpose
