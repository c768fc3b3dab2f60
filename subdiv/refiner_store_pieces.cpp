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

/// The pieces of the block of `valid` (1..16) entries from entry x0 of a
/// list whose entry e is in run runOf[e], which starts at entry runStart[r], appended.
void appendBlockPieces(int x0, int valid, const std::vector<int>& runOf, const std::vector<int>& runStart,
                       std::vector<StorePiece>& pieces) {
  // A piece starts at every run's first float and at each register's first.
  std::uint64_t cuts = (std::uint64_t{1} << 16) | (std::uint64_t{1} << 32) | 1u;
  for (int a = 1; a < valid; ++a)
    if (runOf[x0 + a] != runOf[x0 + a - 1]) cuts |= std::uint64_t{1} << (3 * a);
  const std::uint64_t end = std::uint64_t{1} << (3 * valid);
  cuts &= end - 1;
  while (cuts != 0) {
    const int f = __builtin_ctzll(cuts);
    cuts &= cuts - 1;
    const int g = __builtin_ctzll(cuts | end), q = f / 16, run = runOf[x0 + f / 3];
    StorePiece piece{};
    piece.mask =
        static_cast<std::uint16_t>((((std::uint64_t{1} << g) - 1) ^ ((std::uint64_t{1} << f) - 1)) >> (16 * q));
    piece.run = static_cast<std::uint16_t>(run);
    // Float f of the block is 3 vertex[x0 + f / 3] + f % 3, and along run r
    // vertex[e] = runVertex[r] + e - runStart[r].
    piece.offset = static_cast<std::int16_t>(3 * (x0 - runStart[static_cast<std::size_t>(run)]) + 16 * q);
    piece.q = static_cast<std::uint8_t>(q);
    piece.last = cuts == 0;
    pieces.push_back(piece);
  }
}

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
    appendBlockPieces(x0, std::min(16, g.ordered - x0), runOf_, runStart_, scratch_);
  std::vector<std::uint64_t> pattern;
  pattern.reserve(scratch_.size());
  for (const StorePiece& p : scratch_) pattern.push_back(key(p));
  const auto [at, added] = known_.try_emplace(std::move(pattern), static_cast<std::int32_t>(pieces_.size()));
  if (added) pieces_.insert(pieces_.end(), scratch_.begin(), scratch_.end());
  g.pieces = at->second;
}

}  // namespace squashpose::subdiv::detail
