// SPDX-License-Identifier: BSD-3-Clause
// The results file of a campaign, DIR/results.jsonl: one JSON object per run (keys in
// docs/benchmarking.md). Lines are appended and flushed one at a time, so a killed campaign
// leaves at worst one torn last line, which readers skip and --resume drops.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace redplan::app::bench {

/// File names inside a campaign directory.
inline constexpr const char* kResultsFile = "results.jsonl";
inline constexpr const char* kCampaignCopy = "campaign.toml";

/// The records of `file` in file order; `malformed` (if given) counts lines that are not a JSON
/// object with a "key" (a torn last line). A missing file gives no records.
[[nodiscard]] std::vector<nlohmann::json> readResults(const std::filesystem::path& file, int* malformed = nullptr);

/// Rewrite `file` with exactly `records` (atomically: temporary file, then rename).
bool writeResults(const std::filesystem::path& file, const std::vector<nlohmann::json>& records);

/// Whether a run's status is a proof: exactly "optimal" or "infeasible". Any other status
/// string (feasible, unknown, timeout, memout, crash, error, or labels other solvers add) is not.
[[nodiscard]] bool isProved(const std::string& status);

/// The string member `key` of a record, or `fallback`.
[[nodiscard]] std::string text(const nlohmann::json& record, const char* key, const std::string& fallback = "");
/// The numeric member `key` of a record, or `fallback` when absent or null.
[[nodiscard]] double number(const nlohmann::json& record, const char* key, double fallback);

}  // namespace redplan::app::bench
