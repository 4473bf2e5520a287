// SPDX-License-Identifier: BSD-3-Clause
// A benchmark campaign (`redplan bench CAMPAIGN.toml`, docs/benchmarking.md): the TOML file read
// into a value, and its expansion into the ordered list of runs (mission x psi_m x strategy x
// seed). The order is fixed by the file alone, so a shard K/M picks the same runs on every
// machine and merged shards line up with a single full run.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"

namespace redplan::app::bench {

/// One run of a campaign: the key (mission, strategy, seed, psi_m) plus its position.
struct BenchRun {
  int index = 0;            ///< position in the campaign's expanded order (shards select by it)
  std::string mission;      ///< mission as named in results (path relative to the campaign file)
  std::string missionPath;  ///< path the run opens (absolute or relative to the working directory)
  std::string strategy;     ///< search.strategy
  long long seed = 1;       ///< seed
  int psiMobile = 0;        ///< model.psi-mobile
  /// "mission|strategy|psi|seed": identifies a run across shards, resumes and merges.
  [[nodiscard]] std::string key() const;
  /// A file-name-safe id, unique within a campaign (index plus a readable stem).
  [[nodiscard]] std::string id() const;
};

/// A `[[generate]]` family: missions made by `redplan generate`, one per seed (docs/benchmarking.md).
struct GeneratedFamily {
  std::string name;               ///< `name`: the missions are generated/<name>-seed<S>.xml
  std::vector<std::string> args;  ///< generate's size flags (--mobile N ...), from the table's keys
  std::vector<long long> seeds;   ///< `seeds` of the family (generator seeds)
};

/// The parsed campaign file.
struct Campaign {
  std::filesystem::path file;               ///< the campaign file
  std::string text;                         ///< its content (copied into the output directory)
  std::vector<std::string> missionPatterns; ///< `missions` as written
  std::vector<std::string> missions;        ///< expanded, sorted, duplicates removed (relative names)
  std::vector<std::string> missionPaths;    ///< same order, paths to open
  std::vector<std::string> strategies;      ///< `strategies`
  std::vector<long long> seeds{1};          ///< `seeds`
  std::vector<int> psiMobile{0};            ///< `psi_mobile`
  double timeLimit = 60;                    ///< `time_limit` [s], passed to solve
  long long memoryLimitMb = 4096;           ///< `memory_limit_mb` (RLIMIT_AS of each run; 0 = none)
  double killGrace = 10;                    ///< `kill_grace` [s]: wall-clock kill at time_limit + this
  std::string executable;                   ///< `executable`: another redplan build to benchmark (empty: this one)
  std::vector<std::string> omPath;          ///< `om_path`: ontology directories passed to solve and verify
  std::string optionsToml;                  ///< the `[options]` table as a solve --config file (may be empty)
  std::vector<std::pair<std::string, std::string>> options;  ///< flattened `[options]`: name, value text
  std::vector<GeneratedFamily> generated;   ///< `[[generate]]` families (missions added by addGenerated)

  /// Append the generated missions (names generated/<family>-seed<S>.xml, files under `dir`),
  /// after the listed ones; the files are made by bench_run before the runs start.
  void addGenerated(const std::filesystem::path& dir);

  /// Every run in campaign order: mission, then psi_m, then strategy, then seed.
  [[nodiscard]] std::vector<BenchRun> runs() const;
};

/// Read and check a campaign; every problem is a positioned error in `diags` (nullopt then).
/// Option names and values are checked against the option table, missions must exist.
[[nodiscard]] std::optional<Campaign> readCampaign(const std::filesystem::path& file, Diagnostics& diags);

/// A shard "K/M" (1 <= K <= M); nullopt and an error in `diags` on anything else.
struct Shard {
  int k = 1;  ///< this shard, 1-based
  int m = 1;  ///< number of shards
  /// Whether the run at `index` belongs to this shard (every M-th run, starting at K - 1).
  [[nodiscard]] bool contains(int index) const { return index % m == k - 1; }
};
[[nodiscard]] std::optional<Shard> parseShard(const std::string& text, Diagnostics& diags);

}  // namespace redplan::app::bench
