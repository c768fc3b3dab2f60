// The memory limit: sizes as users write them, the message an estimate over
// the limit gives, and arithmetic that cannot wrap an estimate back to small.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "base/memory_limit.h"

namespace squashpose {
namespace {

TEST(MemoryLimit, ParsesSizesAsWritten) {
  EXPECT_EQ(parseByteSize("2000000"), 2000000u);
  EXPECT_EQ(parseByteSize("512M"), 512000000u);
  EXPECT_EQ(parseByteSize("8G"), 8000000000u);
  EXPECT_EQ(parseByteSize("8GB"), 8000000000u);
  EXPECT_EQ(parseByteSize("1.5G"), 1500000000u);
  EXPECT_EQ(parseByteSize("64 MiB"), 64u << 20);
  EXPECT_EQ(parseByteSize("2GiB"), std::uint64_t{2} << 30);
  EXPECT_EQ(parseByteSize("1T"), 1000000000000u);
  EXPECT_EQ(parseByteSize("100B"), 100u);
  // The number takes the one grammar of number_text.h, exponent and sign too.
  EXPECT_EQ(parseByteSize("1e3"), 1000u);
  EXPECT_EQ(parseByteSize("+2.5e-1K"), 250u);
  for (const char* bad :
       {"", "0", "G", "-1G", "lots", "8 G B", "8g", "0.0000001", "99999999999T", "nan", "infG", "0x10M", "1e400"})
    EXPECT_FALSE(parseByteSize(bad)) << bad;
}

TEST(MemoryLimit, RefusesAnEstimateOverTheLimitNamingBoth) {
  setMemoryLimit(1000000);
  EXPECT_EQ(memoryLimit(), 1000000u);
  EXPECT_NO_THROW(checkMemoryEstimate("x", 1000000));
  try {
    checkMemoryEstimate("refining 6 faces to level 6", 9100000000);
    FAIL();
  } catch (const MemoryLimitError& e) {
    EXPECT_STREQ(e.what(),
                 "refining 6 faces to level 6 needs an estimated 9.10 GB of memory, over the limit of 1.00 MB");
  }
  setMemoryLimit(0);  // back to the machine's memory
  EXPECT_GT(memoryLimit(), 1000000u);
}

TEST(MemoryLimit, SizesReadAsText) {
  EXPECT_EQ(byteSizeText(0), "0 bytes");
  EXPECT_EQ(byteSizeText(999), "999 bytes");
  EXPECT_EQ(byteSizeText(1000), "1.00 kB");
  EXPECT_EQ(byteSizeText(45600000), "45.6 MB");
  EXPECT_EQ(byteSizeText(952000000), "952 MB");
  EXPECT_EQ(byteSizeText(std::numeric_limits<std::uint64_t>::max()), "18.4 EB");
}

TEST(MemoryLimit, EstimatesSaturateInsteadOfWrapping) {
  constexpr auto kMax = std::numeric_limits<std::uint64_t>::max();
  EXPECT_EQ(saturatingMulAdd(3, 4, 5), 17u);
  EXPECT_EQ(saturatingMulAdd(std::uint64_t{1} << 40, std::uint64_t{1} << 40), kMax);
  EXPECT_EQ(saturatingMulAdd(1, kMax - 1, 2), kMax);
  EXPECT_EQ(saturatingMulAdd(0, kMax, 7), 7u);
}

}  // namespace
}  // namespace squashpose
