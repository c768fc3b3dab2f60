#include "cli/cage_options.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "base/file_io.h"
#include "base/memory_limit.h"
#include "cage/cage_io.h"
#include "cage/scheme_names.h"
#include "base/error.h"

namespace squashpose::cli {

void addSchemeOption(ArgParser& parser) {
  parser.option("--scheme", "S",
                "subdivision scheme: catmark (Catmull-Clark, default), loop (triangles only) "
                "or bilinear");
}

cage::Scheme schemeValue(const ArgParser& parser, const ParsedArgs& args) {
  const std::string name =
      parser.choiceValue(args, "--scheme", std::string(cage::kSchemeNames[0].name), namesOf(cage::kSchemeNames));
  return valueNamed(cage::kSchemeNames, name).value_or(cage::Scheme::CatmullClark);
}

cage::Cage loadCageWithScheme(const ArgParser& parser, const ParsedArgs& args, const std::string& path) {
  cage::LoadReport report;
  cage::Cage cage = cage::loadCage(path, schemeValue(parser, args), &report);
  for (const std::string& w : report.warnings) std::cerr << "squashpose: warning: " << w << "\n";
  return cage;
}

void makeParentFolders(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) throw InputError(path + ": cannot create folder " + parent.string() + ": " + ec.message());
}

void writeOutputFile(const std::string& path, std::string_view bytes) {
  makeParentFolders(path);
  writeFileAtomically(path, bytes);
}

}  // namespace squashpose::cli

namespace squashpose::cli {

void addMemoryOption(ArgParser& parser) {
  parser.option("--max-memory", "SIZE",
                "memory the run may plan to use, e.g. 4G or 512M (default SQUASHPOSE_MAX_MEMORY, else the "
                "machine's memory)");
}

void applyMemoryOption(const ArgParser& parser, const ParsedArgs& args) {
  const auto text = args.value("--max-memory");
  if (!text) return;
  const auto bytes = parseByteSize(*text);
  if (!bytes) parser.fail("--max-memory " + *text + ": expected a size such as 4G, 512M or 2000000000");
  setMemoryLimit(*bytes);
}

void applyMemoryEnvironment() {
  const char* text = std::getenv("SQUASHPOSE_MAX_MEMORY");
  if (text == nullptr || *text == '\0') return;
  const auto bytes = parseByteSize(text);
  if (!bytes)
    throw InputError(std::string("SQUASHPOSE_MAX_MEMORY=") + text + ": expected a size such as 4G, 512M or 2000000000");
  setMemoryLimit(*bytes);
}

}  // namespace squashpose::cli
