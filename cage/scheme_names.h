#pragma once
// The subdivision schemes' names, spelled once: as the scene file's "scheme",
// the CLI's --scheme and every message write them.
#include <array>
#include <string_view>

#include "base/name_table.h"
#include "cage/cage.h"

namespace squashpose::cage {

/// Every scheme, the default (Catmull-Clark) first.
inline constexpr std::array<Named<Scheme>, 3> kSchemeNames = {{
    {"catmark", Scheme::CatmullClark},
    {"loop", Scheme::Loop},
    {"bilinear", Scheme::Bilinear},
}};

constexpr std::string_view schemeName(Scheme scheme) { return nameOf(kSchemeNames, scheme); }

}  // namespace squashpose::cage
