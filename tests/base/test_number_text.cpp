// Number text: the shortest form that reads back to the same value, checked by
// reading it back with strtod/strtof (an independent parser), at rounding
// level and at the ends of the ranges.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>

#include "base/number_text.h"
#include "base/text_quote.h"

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

TEST(NumberText, ReadableNegativeZeroIsZero) {
  EXPECT_EQ(squashpose::readableNumber(-0.0), "0");
  EXPECT_EQ(squashpose::readableNumber(-1e-300), "-1e-300");
}

// The reading side: the grammar of number_text.h, checked against strtod /
// strtof (the C library's parser, an independent implementation) wherever the
// grammar takes a value, and refusals where the grammar says so.
using squashpose::parseDouble;
using squashpose::parseFloat;
using squashpose::parseInteger;

TEST(NumberRead, DecimalFormsReadAsStrtodReadsThem) {
  for (const char* text :
       {"0", "1", "+1", "-1", "1.", ".5", "-.5", "+.5e1", "1e5", "1E+5", "1e-5", "007", "2.2250738585072014e-308",
        "4.9406564584124654e-324", "2.4703282292062328e-324", "1.7976931348623157e308",
        "0.1000000000000000055511151231257827", "123456789012345678901234"}) {
    const auto value = parseDouble(text);
    ASSERT_TRUE(value) << text;
    EXPECT_EQ(*value, std::strtod(text, nullptr)) << text;
    const auto single = parseFloat(text);
    const float expected = std::strtof(text, nullptr);
    if (std::isfinite(expected) && (expected != 0 || std::strtod(text, nullptr) == 0)) {
      ASSERT_TRUE(single) << text;
      EXPECT_EQ(*single, expected) << text;
    } else {
      EXPECT_FALSE(single) << text << " is out of a float's range";
    }
  }
}

TEST(NumberRead, SeventeenDigitsReadBackEveryDouble) {
  std::mt19937_64 random(11);
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t bits = random();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v);  // printf's digits, not ours
    const auto back = parseDouble(text);
    ASSERT_TRUE(back) << text;
    EXPECT_EQ(std::memcmp(&*back, &v, sizeof v), 0) << text;
    std::snprintf(text, sizeof text, "%.9g", static_cast<double>(static_cast<float>(v)));
    const auto single = parseFloat(text);
    if (std::isfinite(static_cast<float>(v)) && static_cast<float>(v) != 0) {
      ASSERT_TRUE(single) << text;
      EXPECT_EQ(*single, static_cast<float>(v)) << text;
    }
  }
}

TEST(NumberRead, SubnormalsAreValuesAndUnderflowAndOverflowAreRefused) {
  EXPECT_EQ(parseDouble("4.9e-324"), DBL_TRUE_MIN);
  EXPECT_EQ(parseDouble("1e-310"), std::strtod("1e-310", nullptr));
  EXPECT_EQ(parseFloat("1.4e-45"), FLT_TRUE_MIN);
  EXPECT_EQ(parseFloat("1e-40"), std::strtof("1e-40", nullptr));
  for (const char* text : {"1e309", "-1e309", "1e-400", "2e-324", "1e99999999999"})
    EXPECT_FALSE(parseDouble(text)) << text;
  for (const char* text : {"3.5e38", "1e-46", "1e39"}) EXPECT_FALSE(parseFloat(text)) << text;
  EXPECT_EQ(squashpose::expectedNumber("a number", "1e309"), "expected a number, got '1e309' (out of range)");
  EXPECT_EQ(squashpose::expectedNumber("a number", "1x"), "expected a number, got '1x'");
}

TEST(NumberRead, SignsZeroAndNonFinite) {
  const auto negativeZero = parseDouble("-0");
  ASSERT_TRUE(negativeZero);
  EXPECT_EQ(*negativeZero, 0.0);
  EXPECT_TRUE(std::signbit(*negativeZero));
  EXPECT_EQ(parseDouble("+1"), 1.0);
  EXPECT_EQ(parseFloat("+0.5"), 0.5f);
  EXPECT_TRUE(std::isnan(*parseDouble("nan")));
  EXPECT_TRUE(std::isnan(*parseFloat("NaN")));
  EXPECT_EQ(parseDouble("inf"), HUGE_VAL);
  EXPECT_EQ(parseDouble("-inf"), -HUGE_VAL);
  EXPECT_EQ(parseDouble("+Infinity"), HUGE_VAL);
  EXPECT_EQ(parseFloat("-INF"), -HUGE_VALF);
}

TEST(NumberRead, WhatTheGrammarRefuses) {
  for (const char* text : {"",        "+",   "-",     ".",  "e5",   "1e",   "1e+",   "1.5.",   "--1",    "+-1",
                           "-+1",     "++1", " 1",    "1 ", "1,5",  "0x10", "0x1p3", "0X1P-2", "nan(1)", "nanx",
                           "infinit", "in",  "1_000", "١",  "1e5x", "1\n",  "\t1",   "1d",     "1f"}) {
    EXPECT_FALSE(parseDouble(text)) << "'" << text << "'";
    EXPECT_FALSE(parseFloat(text)) << "'" << text << "'";
    EXPECT_FALSE(parseInteger(text)) << "'" << text << "'";
  }
}

TEST(NumberRead, Integers) {
  EXPECT_EQ(parseInteger("0"), 0);
  EXPECT_EQ(parseInteger("-0"), 0);
  EXPECT_EQ(parseInteger("+17"), 17);
  EXPECT_EQ(parseInteger("-17"), -17);
  EXPECT_EQ(parseInteger("0017"), 17);
  EXPECT_EQ(parseInteger("9223372036854775807"), std::numeric_limits<long long>::max());
  EXPECT_EQ(parseInteger("-9223372036854775808"), std::numeric_limits<long long>::min());
  for (const char* text : {"9223372036854775808", "-9223372036854775809", "1.0", "1e3", "1.", "nan", "inf", "0x1"})
    EXPECT_FALSE(parseInteger(text)) << text;
  EXPECT_EQ(parseInteger("64", 1, 64), 64);
  EXPECT_FALSE(parseInteger("65", 1, 64));
  EXPECT_FALSE(parseInteger("0", 1, 64));
  EXPECT_EQ(squashpose::expectedNumber("an integer 1..64", "65"), "expected an integer 1..64, got '65'");
}

// The one way messages quote what they read (base/text_quote.h).
TEST(QuotedToken, ShortPrintableOneLine) {
  using squashpose::quotedToken;
  EXPECT_EQ(quotedToken("abc"), "'abc'");
  EXPECT_EQ(quotedToken(""), "''");
  EXPECT_EQ(quotedToken("a\nb\tc\r\\"), "'a\\nb\\tc\\r\\\\'");
  EXPECT_EQ(quotedToken(std::string("\0\x1b\x7f\xff", 4)), "'\\x00\\x1b\\x7f\\xff'");
  EXPECT_EQ(quotedToken("\xc3\xa9"), "'\\xc3\\xa9'");  // UTF-8 bytes too: a message stays ASCII
  const std::string forty(40, 'x');
  EXPECT_EQ(quotedToken(forty), "'" + forty + "'");
  EXPECT_EQ(quotedToken(forty + "y"), "'" + forty + "...' (41 bytes)");
  EXPECT_EQ(quotedToken(std::string(10 << 20, 'k')), "'" + std::string(40, 'k') + "...' (10485760 bytes)");
}

TEST(QuotedToken, TextKeywordsAndUtf8) {
  EXPECT_TRUE(squashpose::looksLikeText("v 0 0 0\r\nf 1 2 3\n\f"));
  EXPECT_FALSE(squashpose::looksLikeText(std::string("v 0\0 0", 6)));
  EXPECT_FALSE(squashpose::looksLikeText("\x01\x02\x03\x04\x05\x06"));
  EXPECT_TRUE(squashpose::looksLikeKeyword("usemtl"));
  EXPECT_TRUE(squashpose::looksLikeKeyword("ply"));
  EXPECT_FALSE(squashpose::looksLikeKeyword("root:$y$j9T$abc"));
  EXPECT_FALSE(squashpose::looksLikeKeyword(""));
  EXPECT_FALSE(squashpose::looksLikeKeyword(std::string(33, 'a')));
  for (const char* good : {"", "uni.obj", "caf\xc3\xa9", "\xe2\x82\xac", "\xf0\x9f\x98\x80", "\xf4\x8f\xbf\xbf"})
    EXPECT_TRUE(squashpose::isValidUtf8(good)) << good;
  for (const char* bad : {"uni\xff.obj", "\xc0\xaf", "\xe0\x80\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82",
                          "\x80", "\xf8\x88\x80\x80\x80"})
    EXPECT_FALSE(squashpose::isValidUtf8(bad)) << bad;
}
