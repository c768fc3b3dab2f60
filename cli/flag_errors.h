// Turns the library's words for a value into the flag that gave it, so that
// the libraries speak of frame ranges and formats and the command line of
// its flags ("--frames: expected A:B …").
#pragma once

#include <string>
#include <string_view>

#include "base/error.h"

namespace squashpose::cli {

/// Runs `f`; an InputError that begins with `libraryWords` ("frame range",
/// "formats") is rethrown beginning with `flag` instead. Any other error
/// passes unchanged.
template <typename F>
auto namingFlag(std::string_view flag, std::string_view libraryWords, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    const std::string_view what = e.what();
    if (what.substr(0, libraryWords.size()) != libraryWords) throw;
    throw InputError(std::string(flag) + std::string(what.substr(libraryWords.size())));
  }
}

}  // namespace squashpose::cli
