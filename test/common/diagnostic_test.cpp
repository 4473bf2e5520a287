// SPDX-License-Identifier: BSD-3-Clause
#include <doctest/doctest.h>

#include "common/diagnostic.hpp"

TEST_SUITE("common") {
TEST_CASE("diagnostic: formats file:line:col: error: message") {
  redplan::Diagnostic d{redplan::Severity::Error, {"m.xml", 3, 7}, "unknown agent type 'X'"};
  CHECK(d.format() == "m.xml:3:7: error: unknown agent type 'X'");
  redplan::Diagnostic w{redplan::Severity::Warning, {"m.xml", 0, 0}, "unused location 'b9'"};
  CHECK(w.format() == "m.xml: warning: unused location 'b9'");
}

TEST_CASE("diagnostic: errors beyond the cap are counted, not kept") {
  redplan::Diagnostics ds(2);
  for (int i = 0; i < 5; ++i) ds.error({"f", i + 1, 1}, "bad");
  ds.warning({"f", 9, 1}, "odd");
  CHECK(ds.errorCount() == 5);
  CHECK(ds.items().size() == 3);
  CHECK(ds.capReached());
  CHECK(ds.format().find("3 further errors") != std::string::npos);
}

TEST_CASE("diagnostic: byte offsets become line and column") {
  const std::string text = "ab\ncd\nef";
  auto p = redplan::positionOf("x", text, 4);  // 'd'
  CHECK(p.line == 2);
  CHECK(p.column == 2);
}
}
