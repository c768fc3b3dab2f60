// HugePageAllocator: small blocks are ordinary memory, blocks of 2 MB or more
// start on a 2 MB boundary; either way a vector holds what is put in it,
// through growth and copies.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

#include "base/huge_page_allocator.h"

namespace sp = squashpose;

namespace {

TEST(HugePageAllocator, LargeBlocksStartOnAHugePage) {
  sp::HugePageVector<int> large(sp::kHugePageBytes / sizeof(int) + 1);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(large.data()) % sp::kHugePageBytes, 0u);
  std::iota(large.begin(), large.end(), 0);
  EXPECT_EQ(large.back(), static_cast<int>(large.size()) - 1);
}

TEST(HugePageAllocator, VectorsKeepTheirValuesThroughGrowthAndCopies) {
  sp::HugePageVector<std::int64_t> values;
  for (std::int64_t i = 0; i < 600000; ++i) values.push_back(i * 3);  // through the 2 MB boundary
  const sp::HugePageVector<std::int64_t> copy = values;
  ASSERT_EQ(copy.size(), 600000u);
  for (std::size_t i = 0; i < copy.size(); i += 997) EXPECT_EQ(copy[i], static_cast<std::int64_t>(i) * 3);
  values.resize(5);
  values.shrink_to_fit();
  EXPECT_EQ(values, (sp::HugePageVector<std::int64_t>{0, 3, 6, 9, 12}));
  sp::HugePageVector<char> empty;
  EXPECT_TRUE(empty.empty());
}

}  // namespace
