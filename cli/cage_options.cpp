#include "cli/cage_options.h"

#include <charconv>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "base/file_io.h"
#include "cage/cage_io.h"
#include "cage/scheme_names.h"
#include "base/error.h"

namespace squashpose::cli {

void addSchemeOption(ArgParser& parser) {
  parser.option("--scheme", "S",
                "subdivision scheme: catmark (Catmull-Clark, default), loop (triangles only) "
                "or bilinear");
}

cage::Cage loadCageWithScheme(const ArgParser& parser, const ParsedArgs& args,
                              const std::string& path) {
  const std::string name = parser.choiceValue(args, "--scheme", std::string(cage::kSchemeNames[0].name),
                                              namesOf(cage::kSchemeNames));
  const cage::Scheme scheme = valueNamed(cage::kSchemeNames, name).value_or(cage::Scheme::CatmullClark);
  cage::LoadReport report;
  cage::Cage cage = cage::loadCage(path, scheme, &report);
  for (const std::string& w : report.warnings) std::cerr << "squashpose: warning: " << w << "\n";
  return cage;
}

namespace {
template <typename T>
void appendShortest(std::string& out, T value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  (void)ec;  // 64 characters always hold the shortest form of a float or double
  out.append(buffer, end);
}
}  // namespace

void appendNumber(std::string& out, double value) { appendShortest(out, value); }
void appendNumber(std::string& out, float value) { appendShortest(out, value); }

void writeOutputFile(const std::string& path, std::string_view bytes) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) throw InputError(path + ": cannot create folder " + parent.string() + ": " + ec.message());
  }
  writeFileAtomically(path, bytes);
}

}  // namespace squashpose::cli
