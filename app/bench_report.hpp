// SPDX-License-Identifier: BSD-3-Clause
// `redplan bench report DIR -o REPORT`: the per-strategy table (markdown and CSV) and three plots
// (anytime primal-gap curves, cactus plot, performance profile) of a campaign's results.jsonl.
// The figures are computed here; gnuplot only draws them, from data files and a script it leaves
// beside the SVG/PNG so a user can restyle a plot without re-running anything.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/exit_codes.hpp"

namespace redplan::app::bench {

/// One row of the strategy table (definitions in docs/benchmarking.md).
struct StrategyRow {
  std::string strategy;      ///< search.strategy
  int runs = 0;              ///< recorded runs
  int solved = 0;            ///< a verified plan, or infeasibility proved
  int proved = 0;            ///< status exactly optimal or infeasible
  int infeasibleProved = 0;  ///< status infeasible
  int failed = 0;            ///< timeout, memout, crash or error (the runner's statuses)
  double meanProofSeconds = -1;  ///< mean wall time of the proved runs (-1: none)
  double par2Seconds = 0;    ///< mean of wall time if proved, else 2 x time limit
  double meanGap = -1;       ///< mean solver gap of runs with a plan that were not proved (-1: none)
  int gapRuns = 0;           ///< runs that mean is over
  int wins = 0;              ///< instances (mission, psi_m, seed) where this strategy did best
};

/// The table of `records`, one row per strategy in order of first appearance.
[[nodiscard]] std::vector<StrategyRow> strategyTable(const std::vector<nlohmann::json>& records);

/// Write report.md, strategies.csv, runs.csv, the plot data and script into `out`, and, unless
/// `plots` is false, run gnuplot for the SVG and PNG files. Missing gnuplot is an error (exit 2)
/// found before anything is written.
ExitCode writeReport(const std::filesystem::path& dir, const std::filesystem::path& out, bool plots,
                     std::ostream& err);

/// The gnuplot executable on PATH, or empty.
[[nodiscard]] std::string findGnuplot();
/// Run `gnuplot SCRIPT` in `dir` (the script names its outputs relative to it); false and a
/// message on `err` when it fails (its stderr stays in dir/gnuplot.err).
bool runGnuplot(const std::string& gnuplot, const std::filesystem::path& dir, const std::string& script,
                std::ostream& err);

}  // namespace redplan::app::bench
