// The AVX2 and AVX-512 limit kernels' stores (StorePiece), as the tables are
// built: each block's 48 interleaved floats covered once, in order, by pieces
// that stay within one register and one run of consecutive vertices, each
// placed where its floats' rows are; and grids whose runs start at the same
// entries share their pieces. Checked against the rule itself (float f of a
// block goes to 3 vertex[f / 3] + f % 3), not against the kernel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <vector>

#include "subdiv/refiner_tables.h"

namespace squashpose::subdiv::detail {
namespace {

/// Where each float of `g`'s blocks lands, by its pieces and runs; -1 for
/// none. Fails the test on a float placed twice or a piece that leaves its
/// register or its grid's runs.
std::vector<std::int64_t> placed(const GridPatch& g, const std::vector<StorePiece>& all,
                                 const std::vector<std::int32_t>& runVertex) {
  std::vector<std::int64_t> to(3 * static_cast<std::size_t>(g.ordered), -1);
  const StorePiece* piece = all.data() + g.pieces;
  for (int x0 = 0; x0 < g.ordered; x0 += 16) {
    const int valid = std::min(16, g.ordered - x0);
    for (;; ++piece) {
      EXPECT_LT(piece->q, 3);
      EXPECT_LT(piece->run, g.runCount);
      EXPECT_NE(piece->mask, 0);
      const std::int64_t base =
          3 * std::int64_t{runVertex[static_cast<std::size_t>(g.runs + piece->run)]} + piece->offset;
      for (int lane = 0; lane < 16; ++lane)
        if (piece->mask >> lane & 1) {
          const int f = 16 * piece->q + lane;
          EXPECT_LT(f, 3 * valid) << "a piece past the block's floats";
          if (f >= 3 * valid) continue;
          EXPECT_EQ(to[3 * x0 + f], -1) << "float " << f << " of block " << x0 / 16 << " stored twice";
          to[3 * x0 + f] = base + lane;
        }
      if (piece->last) {
        ++piece;
        break;
      }
    }
  }
  return to;
}

/// Every float of the list `vertex` placed on its row by the pieces, and
/// each block's vertices given back by blockVertices (the row-at-a-time stores').
void expectEveryFloatOnItsRow(const GridPatch& g, const std::vector<StorePiece>& all,
                              const std::vector<std::int32_t>& runVertex, const std::vector<std::int32_t>& vertex) {
  const std::vector<std::int64_t> to = placed(g, all, runVertex);
  for (int e = 0; e < g.ordered; ++e)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(to[3 * e + c], 3 * std::int64_t{vertex[e]} + c) << "entry " << e;
  const StorePiece* piece = all.data() + g.pieces;
  for (int x0 = 0; x0 < g.ordered; x0 += 16) {
    std::int32_t block[16];
    std::fill(std::begin(block), std::end(block), -1);
    piece = blockVertices(runVertex.data() + g.runs, piece, block);
    for (int a = 0; a < std::min(16, g.ordered - x0); ++a) EXPECT_EQ(block[a], vertex[x0 + a]) << "entry " << x0 + a;
  }
}

GridPatch orderedGrid(int count) {
  GridPatch g{};
  g.ordered = static_cast<std::uint16_t>(count);
  return g;
}

TEST(StorePieces, EveryFloatGoesToItsRowOnce) {
  // Runs of 1, 1, 2, 4, 4, 20, 16, 8, 8 entries (level 3's common pattern),
  // one across a block boundary, far apart in the output.
  std::vector<std::int32_t> level3;
  const int runs[] = {1, 1, 2, 4, 4, 20, 16, 8, 8};
  for (int r = 0, at = 0; r < 9; ++r, at += 1000)
    for (int i = 0; i < runs[r]; ++i) level3.push_back(at + i);
  // Every entry its own run; one run of all; a partial last block; the first vertex 0.
  std::vector<std::int32_t> apart, together, partial;
  for (int e = 0; e < 37; ++e) apart.push_back(5 * e + 3);
  for (int e = 0; e < 81; ++e) together.push_back(e);
  for (int e = 0; e < 21; ++e) partial.push_back(e < 7 ? e : 50 + e);
  std::vector<StorePiece> all;
  std::vector<std::int32_t> runVertex;
  StorePieceTable table(all, runVertex);
  for (const auto* list : {&level3, &apart, &together, &partial}) {
    GridPatch g = orderedGrid(static_cast<int>(list->size()));
    table.add(g, list->data());
    expectEveryFloatOnItsRow(g, all, runVertex, *list);
  }
}

TEST(StorePieces, GridsWithTheSameRunsShareTheirPieces) {
  std::vector<std::int32_t> a, b, c;
  for (int e = 0; e < 64; ++e) {
    a.push_back(e < 10 ? e : 500 + e);        // runs of 10 and 54
    b.push_back(e < 10 ? 7000 + e : 90 + e);  // the same starts, elsewhere in the output
    c.push_back(e < 11 ? e : 500 + e);        // one entry later
  }
  std::vector<StorePiece> all;
  std::vector<std::int32_t> runVertex;
  StorePieceTable table(all, runVertex);
  GridPatch ga = orderedGrid(64), gb = orderedGrid(64), gc = orderedGrid(64);
  table.add(ga, a.data());
  const std::size_t afterOne = all.size();
  table.add(gb, b.data());
  EXPECT_EQ(gb.pieces, ga.pieces);
  EXPECT_EQ(all.size(), afterOne);
  // Each keeps its own runs' first vertices.
  EXPECT_EQ(ga.runCount, 2);
  EXPECT_EQ(gb.runCount, 2);
  EXPECT_EQ(runVertex[static_cast<std::size_t>(gb.runs)], 7000);
  EXPECT_EQ(runVertex[static_cast<std::size_t>(gb.runs) + 1], 100);
  table.add(gc, c.data());
  EXPECT_NE(gc.pieces, ga.pieces);
  EXPECT_GT(all.size(), afterOne);
  expectEveryFloatOnItsRow(ga, all, runVertex, a);
  expectEveryFloatOnItsRow(gb, all, runVertex, b);
  expectEveryFloatOnItsRow(gc, all, runVertex, c);
}

TEST(StorePieces, TheCommonPatternIsFoundAndItsConstantPiecesAreTheTables) {
  // Runs starting at kCommonRunStarts, far apart in the output.
  std::vector<std::int32_t> common;
  for (int e = 0, r = -1; e < kCommonOrdered; ++e) {
    if (r + 1 < static_cast<int>(std::size(kCommonRunStarts)) && kCommonRunStarts[r + 1] == e) ++r;
    common.push_back(1000 * r + e);
  }
  std::vector<StorePiece> all;
  std::vector<std::int32_t> runVertex;
  StorePieceTable table(all, runVertex);
  GridPatch other = orderedGrid(kCommonOrdered), g = orderedGrid(kCommonOrdered);
  other.k = g.k = kCommonDepth;
  std::vector<std::int32_t> together(kCommonOrdered);
  for (int e = 0; e < kCommonOrdered; ++e) together[static_cast<std::size_t>(e)] = e;
  table.add(other, together.data());
  EXPECT_EQ(table.commonPieces(), -1);
  table.add(g, common.data());
  EXPECT_EQ(table.commonPieces(), g.pieces);
  EXPECT_EQ(g.runCount, static_cast<int>(std::size(kCommonRunStarts)));
  expectEveryFloatOnItsRow(g, all, runVertex, common);
  // The kernel's constants are the pieces the tables hold, block by block.
  const int n = kCommonPieces.blockBegin[kCommonOrdered / 16];
  for (int i = 0; i < n; ++i) {
    const StorePiece& a = kCommonPieces.piece[i];
    const StorePiece& b = all[static_cast<std::size_t>(g.pieces + i)];
    EXPECT_EQ(a.mask, b.mask) << "piece " << i;
    EXPECT_EQ(a.run, b.run) << "piece " << i;
    EXPECT_EQ(a.offset, b.offset) << "piece " << i;
    EXPECT_EQ(a.q, b.q) << "piece " << i;
    EXPECT_EQ(a.last, b.last) << "piece " << i;
  }
  for (int b = 0; b < kCommonOrdered / 16; ++b)
    EXPECT_TRUE(kCommonPieces.piece[kCommonPieces.blockBegin[b + 1] - 1].last);
}

}  // namespace
}  // namespace squashpose::subdiv::detail
