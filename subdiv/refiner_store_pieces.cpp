// The stores of the AVX2 and AVX-512 limit kernels (refiner_tables.h,
// StorePiece), made once per distinct run pattern when the tables are built.
// Float f of a block's 48 interleaved ones goes to 3 vertex[f / 3] + f % 3,
// which is f plus a shift that is the same along a run of consecutive
// vertices; a piece is a run's floats within one of the three registers, one
// store, masked unless it is the whole register (two, of half a register
// each, for AVX2).
#include <algorithm>
#include <cstdint>
#include <map>
#include <vector>

#include "subdiv/refiner_tables.h"

namespace squashpose::subdiv::detail {

namespace {

std::uint64_t key(const StorePiece& p) {
  return p.mask | std::uint64_t{p.run} << 16 | std::uint64_t{static_cast<std::uint16_t>(p.offset)} << 32 |
         std::uint64_t{p.q} << 48 | std::uint64_t{p.last} << 50;
}

}  // namespace

void StorePieceTable::add(GridPatch& g, const std::int32_t* vertex) {
  runOf_.assign(g.ordered, 0);
  runStart_.clear();
  g.runs = static_cast<std::int32_t>(runVertex_.size());
  for (int e = 0; e < g.ordered; ++e) {
    if (e == 0 || vertex[e] != vertex[e - 1] + 1) {
      runStart_.push_back(e);
      runVertex_.push_back(vertex[e]);
    }
    runOf_[static_cast<std::size_t>(e)] = static_cast<int>(runStart_.size()) - 1;
  }
  g.runCount = static_cast<std::uint16_t>(runStart_.size());
  scratch_.clear();
  for (int x0 = 0; x0 < g.ordered; x0 += 16)
    blockPieces(x0, std::min(16, g.ordered - x0), runOf_, runStart_,
                [this](const StorePiece& p) { scratch_.push_back(p); });
  std::vector<std::uint64_t> pattern;
  pattern.reserve(scratch_.size());
  for (const StorePiece& p : scratch_) pattern.push_back(key(p));
  const auto [at, added] = known_.try_emplace(std::move(pattern), static_cast<std::int32_t>(pieces_.size()));
  if (added) pieces_.insert(pieces_.end(), scratch_.begin(), scratch_.end());
  g.pieces = at->second;
  if (g.k == kCommonDepth && g.ordered == kCommonOrdered &&
      std::equal(runStart_.begin(), runStart_.end(), std::begin(kCommonRunStarts), std::end(kCommonRunStarts)))
    common_ = g.pieces;
}

}  // namespace squashpose::subdiv::detail
