// SPDX-License-Identifier: BSD-3-Clause
// `redplan bench CAMPAIGN.toml -o DIR [-j N] [--shard K/M] [--resume]`, `redplan bench merge
// DIR... -o OUT` and `redplan bench report DIR -o REPORT` (docs/benchmarking.md). The work is in
// bench_campaign, bench_run and bench_report; this file only wires the command line.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "app/bench_campaign.hpp"
#include "app/bench_report.hpp"
#include "app/bench_run.hpp"
#include "app/command_registry.hpp"

namespace redplan::app {
namespace {

struct BenchArgs {
  std::string campaign;
  std::string dir;
  int jobs = 1;
  std::string shard;
  bool resume = false;
  std::vector<std::string> mergeDirs;
  std::string mergeOut;
  std::string reportDir;
  std::string reportOut;
  bool noPlots = false;
};

ExitCode runBench(const BenchArgs& a) {
  if (a.campaign.empty() || a.dir.empty()) {
    std::cerr << "redplan bench: error: expected CAMPAIGN.toml -o DIR (or the subcommands merge, report)\n";
    return ExitCode::BadInput;
  }
  Diagnostics diags;
  bench::RunSettings s;
  s.dir = a.dir;
  s.jobs = a.jobs;
  s.resume = a.resume;
  s.selfExe = bench::selfExecutable();
  if (!a.shard.empty()) s.shard = bench::parseShard(a.shard, diags);
  if (a.jobs < 1) diags.error({"-j", 0, 0}, fmt::format("expected at least 1 job, got {}", a.jobs));
  auto campaign = bench::readCampaign(a.campaign, diags);
  std::cerr << diags.format();
  if (diags.hasErrors() || !campaign) return ExitCode::BadInput;
  return bench::runCampaign(*campaign, s, std::cerr);
}

const CommandRegistration kRegistration(60, [](CLI::App& root, ExitCode& code) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = root.add_subcommand("bench", "run a benchmark campaign (TOML): isolated, limited solve runs, one JSON "
                                           "line each in DIR/results.jsonl; subcommands merge and report");
  cmd->require_subcommand(0, 1);
  cmd->add_option("CAMPAIGN", args->campaign, "campaign file (docs/benchmarking.md)");
  cmd->add_option("-o,--output", args->dir, "output directory (results.jsonl, plans/, logs/)");
  cmd->add_option("-j,--jobs", args->jobs, "runs at once")->capture_default_str();
  cmd->add_option("--shard", args->shard, "run only shard K of M (every M-th run, from the K-th)");
  cmd->add_flag("--resume", args->resume, "skip the runs DIR/results.jsonl already holds");
  auto* merge = cmd->add_subcommand("merge", "join the results of several campaign directories (shards)");
  merge->add_option("DIR", args->mergeDirs, "campaign directories")->required();
  merge->add_option("-o,--output", args->mergeOut, "merged directory")->required();
  auto* report = cmd->add_subcommand("report", "tables (markdown, CSV) and plots (SVG, PNG) of a campaign");
  report->add_option("DIR", args->reportDir, "campaign directory")->required();
  report->add_option("-o,--output", args->reportOut, "report directory")->required();
  report->add_flag("--no-plots", args->noPlots, "write only the tables (no gnuplot needed)");
  merge->callback([args, &code] { code = bench::mergeCampaigns({args->mergeDirs.begin(), args->mergeDirs.end()},
                                                               args->mergeOut, std::cerr); });
  report->callback([args, &code] {
    code = bench::writeReport(args->reportDir, args->reportOut, !args->noPlots, std::cerr);
  });
  cmd->callback([cmd, args, &code] {
    if (cmd->get_subcommands().empty()) code = runBench(*args);
  });
});

}  // namespace
}  // namespace redplan::app
