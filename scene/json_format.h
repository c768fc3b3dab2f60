#pragma once
// Writing JSON for people and for diffs: small arrays and objects on one line
// ([0, 2, 0], one delta per line), larger ones one entry per line. Integral
// numbers are written without ".0"; others in the shortest form that reads
// back to the same double. Same document, same bytes. Internal to the library.
#include <string>

#include "scene/json_reader.h"

namespace squashpose::scene {

/// The text of `doc`, ending with a newline. The top level is always expanded.
std::string formatJson(const Json& doc);

}  // namespace squashpose::scene
