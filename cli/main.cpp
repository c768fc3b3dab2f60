// `squashpose`: a thin shell over the libraries. It dispatches to the
// registered subcommands (cli/command.h) and turns bad input into one line on
// stderr and exit code 2, so scripts and render farms can tell "your input is
// wrong" (2) from "it worked" (0).
#include <cstdio>
#include <exception>
#include <new>
#include <iostream>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/memory_limit.h"
#include "base/version.h"
#include "cli/args.h"
#include "cli/cage_options.h"
#include "cli/command.h"
#include "subdiv/refiner.h"
#include "base/did_you_mean.h"

namespace {

using squashpose::cli::commands;
using squashpose::cli::findCommand;

constexpr int kInputErrorExit = 2;

void printUsage(std::ostream& out) {
  out << "usage: squashpose COMMAND [arguments]\n\n"
         "Pose-space squash and stretch for subdivision surfaces.\n\ncommands:\n";
  for (const auto& c : commands()) {
    std::string name(c.name);
    out << "  " << name << std::string(name.size() < 10 ? 10 - name.size() : 1, ' ') << c.summary << "\n";
  }
  out << "\n  squashpose help COMMAND   (or COMMAND --help) describes one command\n"
         "  squashpose --version      prints the version and the commit it was built from\n";
}

[[noreturn]] void unknownCommand(const std::string& name) {
  std::vector<std::string> names;
  for (const auto& c : commands()) names.emplace_back(c.name);
  std::string message = "unknown command '" + name + "'";
  if (auto hint = squashpose::didYouMean(name, names))
    message += " (did you mean " + *hint + "?)";
  else
    message += " (see squashpose --help)";
  throw squashpose::cli::ArgumentError(message);
}

// A multi-line InputError (a scene with several problems) prints one
// `squashpose: error:` line per problem.
void printError(const std::string& message) {
  size_t start = 0;
  while (start <= message.size()) {
    const size_t end = message.find('\n', start);
    const std::string line = message.substr(start, end - start);
    if (!line.empty()) std::cerr << "squashpose: error: " << line << "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

int run(const std::vector<std::string>& argv) {
  if (argv.empty()) {  // a usage error: the usage goes where errors go
    printUsage(std::cerr);
    return kInputErrorExit;
  }
  if (argv[0] == "--help" || argv[0] == "-h") {
    printUsage(std::cout);
    return 0;
  }
  if (argv[0] == "--version") {
    std::cout << "squashpose " << squashpose::versionText() << "\n";
    return 0;
  }
  if (argv[0] == "help") {
    if (argv.size() == 1) {
      printUsage(std::cout);
      return 0;
    }
    if (argv.size() > 2) throw squashpose::cli::ArgumentError("help: expected one COMMAND");
    const auto* command = findCommand(argv[1]);
    if (command == nullptr) unknownCommand(argv[1]);
    const std::vector<std::string> helpArg = {"--help"};
    return command->run(helpArg);
  }
  const auto* command = findCommand(argv[0]);
  if (command == nullptr) {
    if (argv[0].rfind("-", 0) == 0)
      throw squashpose::cli::ArgumentError("unknown option " + argv[0] + " (see squashpose --help)");
    unknownCommand(argv[0]);
  }
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  return command->run(rest);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    squashpose::cli::applyMemoryEnvironment();
    const std::string kernelProblem = squashpose::subdiv::kernelBuildRequestProblem();
    if (!kernelProblem.empty()) std::cerr << "squashpose: warning: " << kernelProblem << "\n";
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const squashpose::MemoryLimitError& e) {
    std::cout.flush();
    printError(std::string(e.what()) + squashpose::cli::kRaiseMemoryLimit);
    return kInputErrorExit;
  } catch (const std::bad_alloc&) {
    // An estimate let it through but the machine had less to give: still the
    // input's size, not a fault of the program.
    std::cout.flush();
    printError(
        std::string("out of memory: the machine could not provide what this input needs; lower the "
                    "level, bake fewer frames, or lower --max-memory so that it is refused up front"));
    return kInputErrorExit;
  } catch (const squashpose::InputError& e) {
    std::cout.flush();
    printError(e.what());
    return kInputErrorExit;
  } catch (const std::exception& e) {
    // Not the user's fault: say so, so it is reported rather than worked around.
    std::cout.flush();
    std::cerr << "squashpose: internal error: " << e.what() << "\n";
    return 1;
  }
}
