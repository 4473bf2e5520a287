// SPDX-License-Identifier: BSD-3-Clause
// Reading and writing plan files (JSON, docs/plan-format.md, schema docs/plan.schema.json).
//
// Writing is atomic (temporary file in the same directory, then rename), so a crashed or killed
// run never leaves a half-written plan behind. Reading never throws on user input: it fills
// Diagnostics with `file:line:col` for syntax errors and the JSON pointer of the offending value
// for structural ones.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "common/diagnostic.hpp"
#include "cp/plan/plan.hpp"

namespace redplan::cp {

/// The JSON text of a plan (pretty-printed, 2-space indent, trailing newline).
std::string planToJson(const Plan& plan);
/// Parse a plan from JSON text; `sourceName` is used in diagnostics. nullopt on error.
std::optional<Plan> planFromJson(const std::string& text, const std::string& sourceName,
                                 Diagnostics& diags);
/// Read a plan file; nullopt (and diagnostics) if it cannot be read or is malformed.
std::optional<Plan> readPlanFile(const std::filesystem::path& file, Diagnostics& diags);
/// Write a plan file atomically; false (and a diagnostic) on I/O failure, leaving no file behind.
bool writePlanFile(const std::filesystem::path& file, const Plan& plan, Diagnostics& diags);
/// Write any text file atomically (used for every output file of the plan commands).
bool writeFileAtomically(const std::filesystem::path& file, const std::string& text,
                         Diagnostics& diags);

}  // namespace redplan::cp
