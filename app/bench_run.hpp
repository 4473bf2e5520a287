// SPDX-License-Identifier: BSD-3-Clause
// Executing a campaign (`redplan bench CAMPAIGN -o DIR`): every run is `redplan solve` in its own
// limited process (bench_process.hpp), its plan re-checked by `redplan verify` in another, and
// one line per run appended to DIR/results.jsonl (bench_results.hpp). Also `bench merge`.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "app/bench_campaign.hpp"
#include "common/exit_codes.hpp"

namespace redplan::app::bench {

/// How to execute a campaign.
struct RunSettings {
  std::filesystem::path dir;   ///< output directory
  int jobs = 1;                ///< runs at once (-j)
  std::optional<Shard> shard;  ///< --shard K/M
  bool resume = false;         ///< skip runs already in DIR/results.jsonl
  std::string selfExe;         ///< this redplan executable (verifies every plan)
};

/// Run the campaign's runs (of the shard, minus those recorded when resuming); progress on `err`.
/// Returns Ok when every run was recorded (whatever its status), BadInput on an unusable output
/// directory, InternalError when interrupted.
ExitCode runCampaign(const Campaign& campaign, const RunSettings& settings, std::ostream& err);

/// Join the results (and plan files) of several campaign directories into `out`: one record per
/// key (the first seen), in campaign order. Errors (exit 2) when `out` already holds results.
ExitCode mergeCampaigns(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out,
                        std::ostream& err);

/// The path of the running executable (/proc/self/exe).
std::string selfExecutable();

}  // namespace redplan::app::bench
