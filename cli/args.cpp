#include "cli/args.h"

#include <climits>
#include <sstream>

#include "base/did_you_mean.h"
#include "base/number_text.h"

namespace squashpose::cli {

bool ParsedArgs::has(std::string_view name) const {
  for (const auto& [n, v] : given)
    if (n == name) return true;
  return false;
}

std::optional<std::string> ParsedArgs::value(std::string_view name) const {
  std::optional<std::string> out;
  for (const auto& [n, v] : given)
    if (n == name) out = v;
  return out;
}

ArgParser::ArgParser(std::string command, std::string synopsis, std::string description)
    : command_(std::move(command)), synopsis_(std::move(synopsis)), description_(std::move(description)) {}

ArgParser& ArgParser::flag(std::string name, std::string help) {
  options_.push_back({std::move(name), "", "", std::move(help), false});
  return *this;
}

ArgParser& ArgParser::option(std::string name, std::string metavar, std::string help, std::string alias) {
  options_.push_back({std::move(name), std::move(alias), std::move(metavar), std::move(help), true});
  return *this;
}

ArgParser& ArgParser::positional(std::string name, std::string help) {
  positionals_.emplace_back(std::move(name), std::move(help));
  return *this;
}

const ArgParser::Spec* ArgParser::find(std::string_view name) const {
  for (const Spec& s : options_)
    if (s.name == name || (!s.alias.empty() && s.alias == name)) return &s;
  return nullptr;
}

void ArgParser::fail(const std::string& message) const { throw ArgumentError(command_ + ": " + message); }

ParsedArgs ArgParser::parse(Args args) const {
  ParsedArgs out;
  bool optionsEnded = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const bool looksLikeOption = !optionsEnded && arg.size() > 1 && arg[0] == '-';
    if (!looksLikeOption) {
      out.positional.push_back(arg);
      continue;
    }
    if (arg == "--") {
      optionsEnded = true;
      continue;
    }
    if (arg == "--help" || arg == "-h") {
      out.helpRequested = true;
      return out;
    }
    std::string name = arg;
    std::optional<std::string> inlineValue;
    if (const size_t eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      name = arg.substr(0, eq);
      inlineValue = arg.substr(eq + 1);
    }
    const Spec* spec = find(name);
    if (spec == nullptr) {
      std::vector<std::string> names = {"--help"};
      for (const Spec& s : options_) {
        names.push_back(s.name);
        if (!s.alias.empty()) names.push_back(s.alias);
      }
      std::string message = "unknown option " + name;
      if (auto hint = didYouMean(name, names))
        message += " (did you mean " + *hint + "?)";
      else
        message += " (see squashpose " + command_ + " --help)";
      fail(message);
    }
    if (!spec->takesValue) {
      if (inlineValue) fail(spec->name + " takes no value");
      out.given.emplace_back(spec->name, "");
      continue;
    }
    if (!inlineValue) {
      if (i + 1 >= args.size()) fail(spec->name + " needs a value (" + spec->metavar + ")");
      inlineValue = args[++i];
    }
    out.given.emplace_back(spec->name, *inlineValue);
  }
  if (out.positional.size() < positionals_.size())
    fail("missing " + positionals_[out.positional.size()].first + " (see squashpose " + command_ + " --help)");
  if (out.positional.size() > positionals_.size())
    fail("unexpected argument '" + out.positional[positionals_.size()] + "'");
  return out;
}

std::string ArgParser::help() const {
  std::ostringstream s;
  s << "usage: squashpose " << command_ << (synopsis_.empty() ? "" : " ") << synopsis_ << "\n\n"
    << description_ << "\n";
  auto row = [&](const std::string& left, const std::string& text) {
    s << "  " << left;
    if (left.size() < 22)
      s << std::string(22 - left.size(), ' ');
    else
      s << "\n" << std::string(24, ' ');
    s << text << "\n";
  };
  if (!positionals_.empty()) {
    s << "\narguments:\n";
    for (const auto& [name, text] : positionals_) row(name, text);
  }
  s << "\noptions:\n";
  for (const Spec& o : options_) {
    std::string left = o.alias.empty() ? o.name : o.alias + ", " + o.name;
    if (o.takesValue) left += " " + o.metavar;
    row(left, o.help);
  }
  row("-h, --help", "show this help");
  return s.str();
}

int ArgParser::intValue(const ParsedArgs& parsed, std::string_view name, int fallback, int min, int max) const {
  const auto text = parsed.value(name);
  if (!text) return fallback;
  const std::optional<long long> v = parseInteger(*text, min, max);
  if (!v)
    fail(std::string(name) + ": " +
         expectedNumber("an integer " + std::to_string(min) + ".." + std::to_string(max), *text));
  return static_cast<int>(*v);
}

std::string ArgParser::choiceValue(const ParsedArgs& parsed, std::string_view name, const std::string& fallback,
                                   const std::vector<std::string>& choices) const {
  const auto text = parsed.value(name);
  if (!text) return fallback;
  for (const std::string& c : choices)
    if (c == *text) return c;
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : "|") + c;
  std::string message = std::string(name) + ": expected " + list + ", got '" + *text + "'";
  if (auto hint = didYouMean(*text, choices)) message += " (did you mean " + *hint + "?)";
  fail(message);
}

}  // namespace squashpose::cli
