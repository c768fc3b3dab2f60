#pragma once
// What refine and limit share: the --scheme option and loading the cage for
// that scheme; the memory options; writing an output file.
#include <string>
#include <string_view>

#include "cage/cage.h"
#include "cli/args.h"

namespace squashpose::cli {

/// Adds --scheme catmark|loop|bilinear to a command.
void addSchemeOption(ArgParser& parser);

/// The --scheme given (default catmark), by the one scheme-name table.
cage::Scheme schemeValue(const ArgParser& parser, const ParsedArgs& args);

/// Loads the cage at `path` for the --scheme given (default catmark), printing
/// the loader's warnings to stderr (`squashpose: warning: …`).
/// The --scheme given (one of cage::kSchemeNames), Catmull-Clark by default.
cage::Scheme schemeValue(const ArgParser& parser, const ParsedArgs& args);
cage::Cage loadCageWithScheme(const ArgParser& parser, const ParsedArgs& args, const std::string& path);

/// Adds --max-memory SIZE (the memory a run may plan to use; see docs/limits.md).
void addMemoryOption(ArgParser& parser);
/// Applies --max-memory when given (it overrides SQUASHPOSE_MAX_MEMORY).
void applyMemoryOption(const ArgParser& parser, const ParsedArgs& args);
/// Applies the environment variable SQUASHPOSE_MAX_MEMORY when set; a bad
/// value is an InputError naming the variable.
void applyMemoryEnvironment();
/// How a MemoryLimitError's reader raises the limit.
inline constexpr const char* kRaiseMemoryLimit =
    " (raise it with --max-memory SIZE or SQUASHPOSE_MAX_MEMORY=SIZE, e.g. 16G)";

/// Every output of the CLI goes through writeFileAtomically, creating missing
/// parent folders first (so `-o out/ball.obj` works in a fresh checkout).
void writeOutputFile(const std::string& path, std::string_view bytes);
/// The missing parent folders of `path`, for an output written in pieces
/// (AtomicFile). Throws InputError naming the folder.
void makeParentFolders(const std::string& path);

}  // namespace squashpose::cli
