#pragma once
// A small argument parser for the subcommands: flags (--limit), options with a
// value (--level 3, --level=3, -o out.obj), required positionals, and --help.
// Each command declares its arguments once; the same declaration parses and
// prints the help, so the two cannot disagree.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "cli/command.h"

namespace squashpose::cli {

/// A bad command line. An InputError, so main reports it like bad input:
/// `squashpose: error: refine: unknown option --levle (did you mean --level?)`, exit 2.
class ArgumentError : public InputError {
 public:
  using InputError::InputError;
};

class ParsedArgs {
 public:
  bool helpRequested = false;           ///< --help / -h was given: print help, do nothing else
  std::vector<std::string> positional;  ///< in declaration order, all present unless helpRequested

  bool has(std::string_view name) const;  ///< a flag or option was given
  /// Value of an option, if given (the last one wins when repeated).
  std::optional<std::string> value(std::string_view name) const;

  std::vector<std::pair<std::string, std::string>> given;  ///< (canonical name, value or "")
};

class ArgParser {
 public:
  /// command: "refine"; synopsis: "CAGE [options]"; description: a paragraph.
  ArgParser(std::string command, std::string synopsis, std::string description);

  /// A boolean flag, e.g. "--limit".
  ArgParser& flag(std::string name, std::string help);
  /// An option taking a value, e.g. ("--level", "L", "..."); `alias` e.g. "-o".
  ArgParser& option(std::string name, std::string metavar, std::string help, std::string alias = "");
  /// A required positional argument, e.g. ("CAGE", "the cage (OBJ, OFF or PLY)").
  ArgParser& positional(std::string name, std::string help);

  /// Throws ArgumentError ("<command>: ...") for unknown options (with a "did
  /// you mean"), a missing value, a value given to a flag, missing or extra
  /// positionals. `--` ends options.
  ParsedArgs parse(Args args) const;

  /// The text printed for `squashpose <command> --help`.
  std::string help() const;

  /// Error helper: ArgumentError "<command>: <message>".
  [[noreturn]] void fail(const std::string& message) const;

  /// Parses an integer option value in [min, max]; fails naming the option.
  int intValue(const ParsedArgs& parsed, std::string_view name, int fallback, int min, int max) const;
  /// The option's value, which must be one of `choices`; fails with a hint.
  std::string choiceValue(const ParsedArgs& parsed, std::string_view name, const std::string& fallback,
                          const std::vector<std::string>& choices) const;

 private:
  struct Spec {
    std::string name, alias, metavar, help;
    bool takesValue = false;
  };
  const Spec* find(std::string_view name) const;

  std::string command_, synopsis_, description_;
  std::vector<Spec> options_;
  std::vector<std::pair<std::string, std::string>> positionals_;
};

}  // namespace squashpose::cli
