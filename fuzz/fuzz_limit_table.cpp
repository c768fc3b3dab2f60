// The goldens of `squashpose limit` (limit tables: "# frame F" blocks of
// x,y,z,nx,ny,nz rows). Oracles: an error is one line; and a table that
// parses round-trips: written by limitTableText and read again it gives the
// same frames and the same values bit for bit (NaN for NaN), as the writer
// promises.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "base/error.h"
#include "regression/limit_table.h"

namespace {

bool sameValue(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

bool sameMatrix(const squashpose::regression::Points3d& a, const squashpose::regression::Points3d& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index r = 0; r < a.rows(); ++r)
    for (Eigen::Index c = 0; c < a.cols(); ++c)
      if (!sameValue(a(r, c), b(r, c))) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  namespace regression = squashpose::regression;
  regression::LimitTable table;
  try {
    table = regression::parseLimitTable(text, "fuzz.csv");
  } catch (const squashpose::InputError& e) {
    if (std::string_view(e.what()).find('\n') != std::string_view::npos) std::abort();
    return 0;
  }
  const std::string written = regression::limitTableText(table);
  regression::LimitTable again;
  try {
    again = regression::parseLimitTable(written, "again.csv");
  } catch (const squashpose::InputError& e) {
    std::fprintf(stderr, "the written table does not read back: %s\n", e.what());
    std::abort();
  }
  if (again.size() != table.size()) std::abort();
  for (std::size_t f = 0; f < table.size(); ++f)
    if (again[f].frame != table[f].frame || !sameMatrix(again[f].positions, table[f].positions) ||
        !sameMatrix(again[f].normals, table[f].normals)) {
      std::fprintf(stderr, "block %zu differs after the round trip\n", f);
      std::abort();
    }
  return 0;
}
