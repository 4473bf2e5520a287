// SPDX-License-Identifier: BSD-3-Clause
// Campaign reports (bench_report.hpp). Conventions follow the SAT/CP competitions:
// PAR-2 (unproved runs count twice the time limit), cactus plots of sorted times to proof,
// Dolan-More performance profiles over time-to-proof ratios (Dolan & More 2002), and anytime
// curves of the primal gap of Berthold (2013): 0 at the best known cost, 1 without a plan.
#include "app/bench_report.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <set>

#include "app/bench_process.hpp"
#include "app/bench_results.hpp"

namespace redplan::app::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Runs of one problem (mission, psi_m) share its best known cost; the seed makes an instance.
std::string problemOf(const json& r) { return fmt::format("{}|{}", text(r, "mission"), number(r, "psi_mobile", 0)); }
std::string instanceOf(const json& r) { return fmt::format("{}|{}", problemOf(r), number(r, "seed", 0)); }

bool hasVerifiedPlan(const json& r) {
  auto it = r.find("verified");
  return it != r.end() && it->is_boolean() && it->get<bool>() && r.value("cost", json(nullptr)).is_number();
}

/// Time to proof (wall), infinite when the run did not prove.
double proofTime(const json& r) {
  return isProved(text(r, "status")) ? std::max(1e-3, number(r, "wall_s", 0)) : kInf;
}

/// Berthold's primal gap of cost `c` against the best known `best`.
double primalGap(double c, double best) {
  if (std::abs(c - best) < 1e-9) return 0;
  if (c * best < 0) return 1;
  return std::min(1.0, std::abs(c - best) / std::max(std::abs(c), std::abs(best)));
}

std::vector<std::string> strategiesOf(const std::vector<json>& records) {
  std::vector<std::string> out;
  for (const auto& r : records)
    if (std::find(out.begin(), out.end(), text(r, "strategy")) == out.end()) out.push_back(text(r, "strategy"));
  return out;
}

/// Best known cost per problem over every run with a verified plan.
std::map<std::string, double> bestCosts(const std::vector<json>& records) {
  std::map<std::string, double> best;
  for (const auto& r : records) {
    if (!hasVerifiedPlan(r)) continue;
    const double c = r["cost"].get<double>();
    auto [it, fresh] = best.emplace(problemOf(r), c);
    if (!fresh) it->second = std::min(it->second, c);
  }
  return best;
}

std::string cell(double v, const char* f = "{:.3f}") { return v < 0 ? std::string("-") : fmt::format(fmt::runtime(f), v); }

bool writeFile(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::trunc);
  out << s;
  return static_cast<bool>(out.flush());
}

/// Data files and the gnuplot script; returns the script text.
std::string plotData(const std::vector<json>& records, const fs::path& out) {
  const auto strategies = strategiesOf(records);
  const auto best = bestCosts(records);
  double horizon = 0;
  for (const auto& r : records) horizon = std::max(horizon, number(r, "time_limit", 0));
  horizon = std::max(horizon, 0.01);
  // Anytime: mean primal gap on a logarithmic time grid, over the runs of solvable problems.
  std::string any = "time";
  for (const auto& s : strategies) any += " " + s;
  any += "\n";
  const int kSteps = 80;
  for (int k = 0; k <= kSteps; ++k) {
    const double t = 1e-3 * std::pow(horizon / 1e-3, static_cast<double>(k) / kSteps);
    any += fmt::format("{:.6g}", t);
    for (const auto& s : strategies) {
      double sum = 0;
      int n = 0;
      for (const auto& r : records) {
        if (text(r, "strategy") != s || !best.count(problemOf(r))) continue;
        double g = 1;
        for (const auto& p : r.value("trace", json::array()))
          if (p.is_array() && p.size() >= 2 && p[0].get<double>() <= t)
            g = primalGap(p[1].get<double>(), best.at(problemOf(r)));
        sum += g;
        ++n;
      }
      any += n > 0 ? fmt::format(" {:.6g}", sum / n) : std::string(" NaN");
    }
    any += "\n";
  }
  writeFile(out / "anytime.dat", any);
  // Cactus: per strategy, its proof times sorted; profile: ratio to the instance's fastest proof.
  std::map<std::string, double> fastest;
  for (const auto& r : records) {
    const double t = proofTime(r);
    if (t < kInf) {
      auto [it, fresh] = fastest.emplace(instanceOf(r), t);
      if (!fresh) it->second = std::min(it->second, t);
    }
  }
  std::string script =
      "# redplan bench report: gnuplot script (run in this directory: gnuplot report.gp)\n"
      "set datafile missing 'NaN'\nset key left top\nset grid\n";
  auto both = [](const std::string& name, const std::string& body) {
    return fmt::format("set terminal svg size 800,500 dynamic\nset output '{0}.svg'\n{1}\n"
                       "set terminal pngcairo size 800,500\nset output '{0}.png'\nreplot\nunset output\n",
                       name, body);
  };
  script += both("anytime", fmt::format("set logscale x\nset xlabel 'time [s]'\nset ylabel 'mean primal gap'\n"
                                        "set yrange [0:1.05]\nset title 'anytime behaviour'\n"
                                        "plot for [i=2:{}] 'anytime.dat' using 1:i with lines lw 2 title columnheader(i)",
                                        strategies.size() + 1));
  std::string cactus, profile;
  const double nInstances = std::max<std::size_t>(1, fastest.size());
  double maxRatio = 2;
  for (std::size_t i = 0; i < strategies.size(); ++i) {
    std::vector<double> times, ratios;
    for (const auto& r : records) {
      if (text(r, "strategy") != strategies[i]) continue;
      const double t = proofTime(r);
      if (t == kInf) continue;
      times.push_back(t);
      ratios.push_back(t / fastest.at(instanceOf(r)));
    }
    std::sort(times.begin(), times.end());
    std::sort(ratios.begin(), ratios.end());
    std::string c = "solved time\n", p = "ratio fraction\n1 0\n";
    for (std::size_t k = 0; k < times.size(); ++k) c += fmt::format("{} {:.6g}\n", k + 1, times[k]);
    for (std::size_t k = 0; k < ratios.size(); ++k) {
      p += fmt::format("{:.6g} {:.6g}\n", ratios[k], static_cast<double>(k + 1) / nInstances);
      maxRatio = std::max(maxRatio, ratios[k] * 1.1);
    }
    writeFile(out / fmt::format("cactus_{}.dat", i + 1), c);
    writeFile(out / fmt::format("profile_{}.dat", i + 1), p);
    if (!times.empty()) {
      cactus += fmt::format("{}'cactus_{}.dat' using 1:2 with linespoints lw 2 title '{}'", cactus.empty() ? "" : ", ",
                            i + 1, strategies[i]);
      profile += fmt::format("{}'profile_{}.dat' using 1:2 with steps lw 2 title '{}'", profile.empty() ? "" : ", ",
                             i + 1, strategies[i]);
    }
  }
  // A strategy that proved nothing has no line; a campaign without any proof still gets a plot.
  if (cactus.empty()) cactus = "1/0 title 'no run was proved'";
  if (profile.empty()) profile = "1/0 title 'no run was proved'";
  script += "unset logscale\nset yrange [*:*]\n";
  script += both("cactus", "set logscale y\nset xlabel 'runs proved'\nset ylabel 'time to proof [s]'\n"
                           "set xrange [0:*]\nset title 'cactus plot'\nplot " + cactus);
  script += "unset logscale\nset xrange [*:*]\n";
  script += both("profile", fmt::format("set logscale x 2\nset xlabel 'time to proof / fastest proof'\n"
                                        "set ylabel 'fraction of instances'\nset xrange [1:{:.6g}]\n"
                                        "set yrange [0:1.05]\nset title 'performance profile (time to proof)'\n"
                                        "plot {}", maxRatio, profile));
  return script;
}

}  // namespace

std::string findGnuplot() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path cand = fs::path(dirs.substr(start, end - start)) / "gnuplot";
    if (access(cand.c_str(), X_OK) == 0) return cand.string();
    start = end + 1;
  }
  return {};
}

bool runGnuplot(const std::string& gnuplot, const fs::path& dir, const std::string& script, std::ostream& err) {
  ProcessPool pool;
  pool.start(0, {gnuplot, "-e", fmt::format("cd '{}'", fs::absolute(dir).string()), script},
             (dir / "gnuplot.log").string(), (dir / "gnuplot.err").string(), {120, 0});
  std::vector<ProcessPool::Finished> done;
  while (done.empty()) done = pool.poll(1.0);
  const auto& o = done.front().outcome;
  fs::remove(dir / "gnuplot.log");
  if (!o.exited || o.exitCode != 0) {
    err << fmt::format("{}: error: gnuplot failed (see {})\n", (dir / script).string(), (dir / "gnuplot.err").string());
    return false;
  }
  fs::remove(dir / "gnuplot.err");
  return true;
}

std::vector<StrategyRow> strategyTable(const std::vector<json>& records) {
  std::vector<StrategyRow> rows;
  for (const auto& s : strategiesOf(records)) rows.push_back(StrategyRow{s});
  auto rowOf = [&](const std::string& s) -> StrategyRow& {
    return *std::find_if(rows.begin(), rows.end(), [&](const StrategyRow& r) { return r.strategy == s; });
  };
  for (const auto& r : records) {
    StrategyRow& row = rowOf(text(r, "strategy"));
    const std::string status = text(r, "status");
    ++row.runs;
    const bool proved = isProved(status);
    if (proved) ++row.proved;
    if (status == "infeasible") ++row.infeasibleProved;
    if (hasVerifiedPlan(r) || status == "infeasible") ++row.solved;
    if (status == "timeout" || status == "memout" || status == "crash" || status == "error") ++row.failed;
    const double wall = number(r, "wall_s", 0);
    row.par2Seconds += proved ? wall : 2 * number(r, "time_limit", wall);
    if (proved) row.meanProofSeconds = (row.meanProofSeconds < 0 ? 0 : row.meanProofSeconds) + wall;
    if (!proved && r.value("cost", json(nullptr)).is_number() && r.value("gap", json(nullptr)).is_number()) {
      row.meanGap = (row.meanGap < 0 ? 0 : row.meanGap) + r["gap"].get<double>();
      ++row.gapRuns;
    }
  }
  // Wins: per instance, the best run by (proved first, lower cost, then shorter wall time);
  // runs equal in all three share the win. An instance nobody answered gives no win.
  std::map<std::string, std::vector<const json*>> byInstance;
  for (const auto& r : records) byInstance[instanceOf(r)].push_back(&r);
  for (const auto& [inst, runs] : byInstance) {
    auto score = [](const json& r) {
      const double cost = text(r, "status") == "infeasible" ? -kInf : hasVerifiedPlan(r) ? r["cost"].get<double>() : kInf;
      return std::make_tuple(isProved(text(r, "status")) ? 0 : 1, std::round(cost * 1e6) / 1e6,
                             std::round(number(r, "wall_s", kInf) * 100) / 100);
    };
    auto best = score(*runs.front());
    for (const auto* r : runs) best = std::min(best, score(*r));
    if (std::get<0>(best) == 1 && std::get<1>(best) == kInf) continue;
    for (const auto* r : runs)
      if (score(*r) == best) ++rowOf(text(*r, "strategy")).wins;
  }
  for (auto& row : rows) {
    if (row.runs > 0) row.par2Seconds /= row.runs;
    if (row.proved > 0) row.meanProofSeconds /= row.proved;
    if (row.gapRuns > 0) row.meanGap /= row.gapRuns;
  }
  return rows;
}

ExitCode writeReport(const fs::path& dir, const fs::path& out, bool plots, std::ostream& err) {
  const fs::path results = dir / kResultsFile;
  if (!fs::is_regular_file(results)) {
    err << fmt::format("{}: error: no results file (run `redplan bench CAMPAIGN -o DIR` first)\n", results.string());
    return ExitCode::BadInput;
  }
  const std::string gnuplot = plots ? findGnuplot() : std::string();
  if (plots && gnuplot.empty()) {
    err << "redplan bench report: error: gnuplot not found on PATH (scripts/install-deps.sh installs gnuplot-nox); "
           "--no-plots writes only the tables\n";
    return ExitCode::BadInput;
  }
  int torn = 0;
  const auto records = readResults(results, &torn);
  if (torn > 0) err << fmt::format("{}: warning: {} incomplete line(s) skipped\n", results.string(), torn);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    err << fmt::format("{}: error: cannot create the report directory\n", out.string());
    return ExitCode::BadInput;
  }
  const auto rows = strategyTable(records);
  std::string csv = "strategy,runs,solved,proved,infeasible_proved,failed,mean_proof_s,par2_s,mean_gap,gap_runs,wins\n";
  std::string md = fmt::format(
      "# Benchmark report\n\nCampaign `{}`: {} run(s), {} solvable problem(s) (mission, psi_m).\n\n"
      "| strategy | runs | solved | proved | infeasible proved | failed | mean time to proof [s] | PAR-2 [s] | "
      "mean gap at the limit | wins |\n|---|---|---|---|---|---|---|---|---|---|\n",
      dir.string(), records.size(), bestCosts(records).size());
  for (const auto& r : rows) {
    csv += fmt::format("{},{},{},{},{},{},{},{:.4f},{},{},{}\n", r.strategy, r.runs, r.solved, r.proved,
                       r.infeasibleProved, r.failed, cell(r.meanProofSeconds, "{:.4f}"), r.par2Seconds,
                       cell(r.meanGap, "{:.6f}"), r.gapRuns, r.wins);
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {:.3f} | {} | {} |\n", r.strategy, r.runs, r.solved,
                      r.proved, r.infeasibleProved, r.failed, cell(r.meanProofSeconds), r.par2Seconds,
                      r.meanGap < 0 ? "-" : fmt::format("{:.4f}% ({} runs)", 100 * r.meanGap, r.gapRuns), r.wins);
  }
  md += "\nsolved: a verified plan or proved infeasibility; proved: status exactly `optimal` or `infeasible`; "
        "failed: timeout, memout, crash or error; PAR-2: wall time of a proved run, twice the time limit "
        "otherwise; gap: the solver's (cost - bound) / |cost| of runs with a plan but no proof; wins: instances "
        "(mission, psi_m, seed) where the strategy was best (proved first, then cost, then time; ties share).\n\n";
  std::string runs = "mission,strategy,seed,psi_mobile,status,cost,bound,gap,verified,wall_s,peak_mb,cause\n";
  for (const auto& r : records) {
    auto val = [&](const char* k) {
      auto it = r.find(k);
      if (it == r.end() || it->is_null()) return std::string();
      if (it->is_string()) return it->get<std::string>();
      return it->dump();
    };
    std::string cause = val("cause");
    std::replace(cause.begin(), cause.end(), '"', '\'');
    runs += fmt::format("{},{},{},{},{},{},{},{},{},{},{},\"{}\"\n", val("mission"), val("strategy"), val("seed"),
                        val("psi_mobile"), val("status"), val("cost"), val("bound"), val("gap"), val("verified"),
                        val("wall_s"), val("peak_mb"), cause);
  }
  if (plots) md += "![anytime](anytime.svg)\n\n![cactus](cactus.svg)\n\n![performance profile](profile.svg)\n";
  const std::string script = plotData(records, out);
  if (!writeFile(out / "strategies.csv", csv) || !writeFile(out / "runs.csv", runs) ||
      !writeFile(out / "report.md", md) || !writeFile(out / "report.gp", script)) {
    err << fmt::format("{}: error: cannot write the report\n", out.string());
    return ExitCode::BadInput;
  }
  if (plots && !runGnuplot(gnuplot, out, "report.gp", err)) return ExitCode::InternalError;
  err << fmt::format("redplan bench report: {} run(s), {} strateg{} -> {}\n", records.size(), rows.size(),
                     rows.size() == 1 ? "y" : "ies", (out / "report.md").string());
  return ExitCode::Ok;
}

}  // namespace redplan::app::bench
