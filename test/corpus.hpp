// SPDX-License-Identifier: BSD-3-Clause
// The one way a test that needs the upstream corpus (../shared/corpus) skips when it is absent:
// REDPLAN_SKIP_WITHOUT_CORPUS() at the top of the test case. Under ctest (which sets
// REDPLAN_CTEST_SKIP_CODE, test/CMakeLists.txt) the test process exits with that code, so ctest
// reports the case as skipped, not passed; run by hand, the case prints SKIPPED and returns.
#pragma once

#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>

#include "test_paths.hpp"

namespace redplan::test {

/// True if the corpus is there; otherwise says so loudly and, under ctest, ends the process with
/// the skip code.
inline bool haveCorpusOrSkip() {
  if (corpusAvailable()) return true;
  if (const char* code = std::getenv("REDPLAN_CTEST_SKIP_CODE")) {
    std::fprintf(stderr, "SKIPPED: corpus not found at %s\n", kCorpusDir.string().c_str());
    std::fflush(stderr);
    std::_Exit(std::atoi(code));
  }
  MESSAGE("SKIPPED: corpus not found at " << kCorpusDir.string());
  return false;
}

}  // namespace redplan::test

/// Skip the enclosing test case (see the file comment) when the corpus is absent.
#define REDPLAN_SKIP_WITHOUT_CORPUS()                  \
  do {                                                 \
    if (!::redplan::test::haveCorpusOrSkip()) return; \
  } while (0)
