#include "cli/command.h"

#include <algorithm>
#include <cassert>

namespace squashpose::cli {
namespace {

// A function-local static, so registrations from other translation units work
// whatever the order of static initialisation.
std::vector<Command>& registry() {
  static std::vector<Command> all;
  return all;
}

}  // namespace

CommandRegistration::CommandRegistration(const Command& command) {
  assert(findCommand(command.name) == nullptr && "command registered twice");
  registry().push_back(command);
}

std::vector<Command> commands() {
  std::vector<Command> sorted = registry();
  std::sort(sorted.begin(), sorted.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  return sorted;
}

const Command* findCommand(std::string_view name) {
  for (const Command& c : registry())
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace squashpose::cli
