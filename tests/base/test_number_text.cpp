// Number text: the shortest form that reads back to the same value, checked by
// reading it back with strtod/strtof (an independent parser), at rounding
// level and at the ends of the ranges.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <limits>
#include <random>

#include "base/number_text.h"

using squashpose::numberText;
using squashpose::writeNumber;

TEST(NumberText, SimpleValuesAreShort) {
  EXPECT_EQ(numberText(0.1), "0.1");
  EXPECT_EQ(numberText(1.0), "1");
  EXPECT_EQ(numberText(-2.5), "-2.5");
  EXPECT_EQ(numberText(0.1f), "0.1");
  EXPECT_EQ(numberText(1e-30f), "1e-30");
}

TEST(NumberText, NegativeZeroIsZeroAndNonFiniteIsNamed) {
  EXPECT_EQ(numberText(-0.0), "0");
  EXPECT_EQ(numberText(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(numberText(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(numberText(-std::numeric_limits<float>::infinity()), "-inf");
}

TEST(NumberText, EveryDoubleReadsBackExactly) {
  std::mt19937_64 random(7);
  const double edges[] = {DBL_MIN, DBL_MAX, DBL_TRUE_MIN, 1.0 + DBL_EPSILON, 1.0 / 3.0, 1e-16};
  for (double v : edges) EXPECT_EQ(std::strtod(numberText(v).c_str(), nullptr), v) << v;
  for (int i = 0; i < 10000; ++i) {
    std::uint64_t bits = random();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    EXPECT_EQ(std::strtod(numberText(v).c_str(), nullptr), v) << numberText(v);
  }
}

TEST(NumberText, EveryFloatReadsBackExactly) {
  std::mt19937 random(11);
  for (int i = 0; i < 10000; ++i) {
    std::uint32_t bits = random();
    float v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    EXPECT_EQ(std::strtof(numberText(v).c_str(), nullptr), v) << numberText(v);
  }
  EXPECT_EQ(std::strtof(numberText(FLT_TRUE_MIN).c_str(), nullptr), FLT_TRUE_MIN);
}

TEST(NumberText, WriteNumberFitsItsBuffer) {
  char buffer[squashpose::kMaxNumberChars];
  const double longest = -2.2250738585072014e-308;
  char* end = writeNumber(buffer, longest);
  EXPECT_LE(end - buffer, squashpose::kMaxNumberChars);
  EXPECT_EQ(std::string(static_cast<const char*>(buffer), static_cast<const char*>(end)), numberText(longest));
}

// The bounds writers size their buffers by: the longest float and double, each
// in a buffer of exactly its bound, come out whole and read back.
TEST(NumberText, LongestValuesFitTheirTypesBounds) {
  char floatBuffer[squashpose::kMaxFloatChars];
  for (float v : {-1.17549435e-38f, -3.40282347e+38f, -1.17549421e-38f, -FLT_TRUE_MIN}) {
    char* end = writeNumber(floatBuffer, v);
    ASSERT_LE(end - floatBuffer, squashpose::kMaxFloatChars);
    EXPECT_EQ(std::strtof(std::string(floatBuffer, end).c_str(), nullptr), v);
  }
  char doubleBuffer[squashpose::kMaxDoubleChars];
  for (double v : {-2.2250738585072014e-308, -1.7976931348623157e+308, -2.2250738585072009e-308}) {
    char* end = writeNumber(doubleBuffer, v);
    ASSERT_LE(end - doubleBuffer, squashpose::kMaxDoubleChars);
    EXPECT_EQ(std::strtod(std::string(doubleBuffer, end).c_str(), nullptr), v);
  }
}

// The one rule for negative zero holds on every entry point: "0", never "-0".
TEST(NumberText, NegativeZeroIsWrittenAsZeroEverywhere) {
  std::string appended;
  squashpose::appendNumber(appended, -0.0f);
  appended += ' ';
  squashpose::appendNumber(appended, -0.0);
  EXPECT_EQ(appended, "0 0");
  char buffer[squashpose::kMaxNumberChars];
  EXPECT_EQ(std::string(buffer, writeNumber(buffer, -0.0f)), "0");
  EXPECT_EQ(std::string(buffer, writeNumber(buffer, -0.0)), "0");
  EXPECT_EQ(numberText(-0.0f), "0");
}

TEST(NumberText, ReadableNumbersHaveFourSignificantDigits) {
  EXPECT_EQ(squashpose::readableNumber(0.0425531914), "0.04255");
  EXPECT_EQ(squashpose::readableNumber(1.48936), "1.489");
  EXPECT_EQ(squashpose::readableNumber(-1.0), "-1");
  EXPECT_EQ(squashpose::readableNumber(12345.0), "1.234e+04");
  EXPECT_EQ(squashpose::readableNumber(1e8), "1e+08");
  EXPECT_EQ(squashpose::readableNumber(0.1), "0.1");
}
