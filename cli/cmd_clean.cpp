// squashpose clean [DIR]: removes what interrupted runs left in a folder — the
// NAME.tmp.<pid> temporaries of atomic writes and the NAME.staging.<pid>
// folders of bakes and scene saves — but only those whose process is gone (a
// staging folder killed while moving its files is completed, not removed).
#include <filesystem>
#include <iostream>

#include "base/stale_files.h"
#include "cli/args.h"
#include "cli/command.h"

namespace squashpose::cli {
namespace {

int runClean(Args args) {
  ArgParser parser("clean", "[DIR]",
                   "Removes the leftovers of interrupted writes and bakes from DIR (default .):\n"
                   "files NAME.tmp.<pid> and folders NAME.staging.<pid> whose process is no longer\n"
                   "running. A staging folder killed while moving its files into place is completed\n"
                   "first (its listed files are moved into DIR). Leftovers of a running bake and\n"
                   "every other file are left alone.");
  parser.positional("DIR", "the folder to clean (default .)");
  // DIR is optional: an empty argument list is the current folder.
  const std::vector<std::string> withDefault =
      args.empty() ? std::vector<std::string>{"."} : std::vector<std::string>(args.begin(), args.end());
  const ParsedArgs parsed = parser.parse(withDefault);
  if (parsed.helpRequested) {
    std::cout << parser.help();
    return 0;
  }
  const std::string& dir = parsed.positional[0];
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) parser.fail(dir + ": not a folder");
  const std::vector<std::string> removed = removeStaleLeftovers(dir);
  for (const std::string& path : removed) std::cout << "clean: removed " << path << "\n";
  if (removed.empty()) std::cout << "clean: no leftovers in " << dir << "\n";
  return 0;
}

}  // namespace

SQUASHPOSE_COMMAND("clean", "remove leftovers of interrupted bakes and writes from a folder", runClean);

}  // namespace squashpose::cli
