#pragma once
// The subcommands of `squashpose`. Each command lives in its own cli/cmd_*.cpp
// and registers itself with a file-scope SQUASHPOSE_COMMAND(...), so adding a
// command is adding one file: main.cpp never lists them.
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace squashpose::cli {

/// Arguments after the command name, e.g. {"ball.obj", "--level", "3"}.
using Args = std::span<const std::string>;

struct Command {
  std::string_view name;     ///< what the user types: `squashpose NAME ...`
  std::string_view summary;  ///< one line for `squashpose --help`
  /// Runs the command; returns the exit code (0 success). Bad input is thrown
  /// as InputError (main prints `squashpose: error: …` and exits 2). Every
  /// command answers `--help` (main's `help NAME` passes exactly that).
  int (*run)(Args args);
};

/// All registered commands, sorted by name.
std::vector<Command> commands();

/// The command called `name`, or nullptr.
const Command* findCommand(std::string_view name);

/// Registers a command at static-initialisation time (see SQUASHPOSE_COMMAND).
struct CommandRegistration {
  explicit CommandRegistration(const Command& command);
};

}  // namespace squashpose::cli

#define SQUASHPOSE_CLI_CONCAT2(a, b) a##b
#define SQUASHPOSE_CLI_CONCAT(a, b) SQUASHPOSE_CLI_CONCAT2(a, b)
/// At file scope in cli/cmd_NAME.cpp:
///   SQUASHPOSE_COMMAND("bake", "bake a scene to GLB/OBJ/CSV/PNG", runBake);
/// The command's .cpp must be compiled into the executable itself (listed in
/// cli/CMakeLists.txt), not into a static library, or the registration is dropped.
#define SQUASHPOSE_COMMAND(name, summary, fn)                                                               \
  static const ::squashpose::cli::CommandRegistration SQUASHPOSE_CLI_CONCAT(squashposeCommand_, __LINE__) { \
    ::squashpose::cli::Command { name, summary, fn }                                                        \
  }
