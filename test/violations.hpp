// SPDX-License-Identifier: BSD-3-Clause
// The one way a test prints what the verifier found: INFO(test::violationText(report)) before
// CHECK(report.valid()), so that a failing check shows every violation, one "kind: message" line each.
#pragma once

#include <string>

#include "cp/plan/verifier.hpp"

namespace redplan::test {

/// One line per violation, "kind: message"; empty for a valid plan.
inline std::string violationText(const cp::VerificationReport& report) {
  std::string all;
  for (const auto& v : report.violations) all += std::string(cp::toString(v.kind)) + ": " + v.message + "\n";
  return all;
}

}  // namespace redplan::test
