#pragma once
// What refine and limit share: the --scheme option, loading the cage for that
// scheme, and the output formatting of numbers.
#include <string>
#include <string_view>

#include "cage/cage.h"
#include "cli/args.h"

namespace squashpose::cli {

/// Adds --scheme catmark|loop|bilinear to a command.
void addSchemeOption(ArgParser& parser);

/// Loads the cage at `path` for the --scheme given (default catmark), printing
/// the loader's warnings to stderr (`squashpose: warning: …`).
cage::Cage loadCageWithScheme(const ArgParser& parser, const ParsedArgs& args,
                              const std::string& path);

/// Shortest text that reads back to the same value (deterministic output).
void appendNumber(std::string& out, double value);
void appendNumber(std::string& out, float value);

/// Every output of the CLI goes through writeFileAtomically, creating missing
/// parent folders first (so `-o out/ball.obj` works in a fresh checkout).
void writeOutputFile(const std::string& path, std::string_view bytes);

}  // namespace squashpose::cli
