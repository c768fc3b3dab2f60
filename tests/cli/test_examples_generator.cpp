// scripts/make_examples.py is the source of the bundled examples: --check
// regenerates them in memory and reports any committed file that differs,
// then checks them with the built `squashpose` (inspect accepts each scene; a
// bake's CSV gives every instance of an exact layer α = 1 on its own frame).
#include <gtest/gtest.h>

#include <string>

#include "support/process.h"

namespace {

using squashpose::test::ProcessResult;

TEST(ExamplesGenerator, CommittedAssetsAreWhatTheScriptWritesAndSquashposeChecksThem) {
  if (squashpose::test::runShell("python3 --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  const ProcessResult r = squashpose::test::runProgram(
      "python3",
      {std::string(SQUASHPOSE_SOURCE_DIR) + "/scripts/make_examples.py", "--check", "--squashpose", SQUASHPOSE_CLI});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("make_examples: assets are up to date"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("squashpose inspect accepts the examples"), std::string::npos) << r.out;
}

}  // namespace
