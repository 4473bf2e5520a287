// SPDX-License-Identifier: BSD-3-Clause
// `redplan pareto MISSION [--axes safety,energy[,efficacy]] [--psi-mobile 0..2] [--time-limit S]
// -o DIR`: the safety/energy(/efficacy) front by the epsilon-constraint method (pareto_front.hpp,
// docs/pareto.md). Writes DIR/points/*.json (each a verified plan), DIR/front.{csv,json,md} and
// DIR/front.{svg,png} (energy against safety, one series per psi_m) drawn by gnuplot.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/bench_report.hpp"
#include "app/command_registry.hpp"
#include "app/mission_options.hpp"
#include "app/pareto_front.hpp"
#include "cp/mission/mission_reader.hpp"
#include "cp/plan/plan_json.hpp"
#include "search/solve.hpp"

namespace redplan::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ParetoArgs {
  MissionCliOptions mission;
  std::string axes = "safety,energy";
  std::string psi = "0";
  double timeLimit = 10;
  std::string strategy = "lns";
  long long seed = 1;
  int maxPoints = 20;
  bool allowPartial = false;
  bool noPlots = false;
  std::string config;
  std::string out;
};

/// "0..2", "0,1,2" or "1" -> values; errors in `diags`.
std::vector<int> parsePsi(const std::string& text, Diagnostics& diags) {
  std::vector<int> out;
  auto bad = [&] {
    diags.error({"--psi-mobile", 0, 0}, fmt::format("expected A..B or a comma list of integers in [0, 64], got '{}'", text));
    return std::vector<int>{};
  };
  try {
    if (auto dots = text.find(".."); dots != std::string::npos) {
      const int a = std::stoi(text.substr(0, dots)), b = std::stoi(text.substr(dots + 2));
      if (a < 0 || b < a || b > 64) return bad();
      for (int v = a; v <= b; ++v) out.push_back(v);
      return out;
    }
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
      std::size_t used = 0;
      const int v = std::stoi(item, &used);
      if (used != item.size() || v < 0 || v > 64) return bad();
      out.push_back(v);
    }
  } catch (const std::exception&) {
    return bad();
  }
  if (out.empty()) return bad();
  return out;
}

bool writeFile(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::trunc);
  out << s;
  return static_cast<bool>(out.flush());
}

std::string pointFile(const pareto::ParetoPoint& p, int n) { return fmt::format("points/psi{}-{:02d}.json", p.psiMobile, n); }

void report(const pareto::ParetoPoint& p, int index, void*) {
  std::cerr << fmt::format("[pareto] psi_m {} point {}: SAF >= {:.5f}{} -> E {:.3f} kWh, SAF {:.5f}, SAT {:.4f} ({}{}, {:.2f} s)\n",
                           p.psiMobile, index + 1, p.epsilon,
                           p.minEfficacy > 0 ? fmt::format(", SAT >= {:.4f}", p.minEfficacy) : std::string(),
                           p.energyKwh, p.saf, p.sat, p.status, p.verified ? ", verified" : ", NOT VERIFIED", p.seconds);
}

/// front.dat per psi_m (non-dominated points, by SAF) and the gnuplot script.
std::string plotScript(const pareto::ParetoFront& f, const std::vector<int>& psis, const fs::path& dir,
                       const std::string& title) {
  std::string plots;
  for (int psi : psis) {
    std::vector<const pareto::ParetoPoint*> pts;
    for (const auto& p : f.points)
      if (p.psiMobile == psi && !p.dominated) pts.push_back(&p);
    std::sort(pts.begin(), pts.end(), [](auto* a, auto* b) { return a->saf < b->saf; });
    std::string dat = "saf energy_kwh proved\n";
    for (const auto* p : pts) dat += fmt::format("{:.6f} {:.6f} {}\n", p->saf, p->energyKwh, p->proved ? 1 : 0);
    writeFile(dir / fmt::format("front_psi{}.dat", psi), dat);
    if (pts.empty()) continue;
    plots += fmt::format("{}'front_psi{}.dat' using 1:2 with linespoints lw 2 pt 7 title 'psi_m = {}'",
                         plots.empty() ? "" : ", ", psi, psi);
  }
  if (plots.empty()) plots = "1/0 title 'no point found'";
  const std::string body = fmt::format(
      "set xlabel 'safety SAF'\nset ylabel 'energy E [kWh]'\nset key left top\nset grid\n"
      "set title '{}'\nplot {}", title, plots);
  return fmt::format("# redplan pareto: gnuplot script (run in this directory: gnuplot front.gp)\n"
                     "set terminal svg size 800,500 dynamic\nset output 'front.svg'\n{0}\n"
                     "set terminal pngcairo size 800,500\nset output 'front.png'\nreplot\nunset output\n",
                     body);
}

ExitCode runPareto(const ParetoArgs& a) {
  Diagnostics diags;
  pareto::ParetoSettings s;
  if (!a.config.empty()) search::loadConfigFile(a.config, s.base, diags);
  s.psiMobile = parsePsi(a.psi, diags);
  if (a.axes == "safety,energy" || a.axes == "energy,safety") {
    s.efficacyAxis = false;
  } else if (a.axes == "safety,energy,efficacy" || a.axes == "energy,safety,efficacy") {
    s.efficacyAxis = true;
    if (!a.allowPartial) diags.error({"--axes", 0, 0}, "the efficacy axis needs --allow-partial");
  } else {
    diags.error({"--axes", 0, 0}, fmt::format("expected safety,energy or safety,energy,efficacy, got '{}'", a.axes));
  }
  search::applyOption(s.base, "search.time-limit", fmt::format("{}", a.timeLimit), {"--time-limit", 0, 0}, diags);
  search::applyOption(s.base, "search.strategy", a.strategy, {"--strategy", 0, 0}, diags);
  search::applyOption(s.base, "seed", std::to_string(a.seed), {"--seed", 0, 0}, diags);
  if (a.allowPartial) s.base.model.semantics.allowPartial = true;
  if (a.maxPoints < 1) diags.error({"--max-points", 0, 0}, "expected at least 1");
  s.maxPoints = a.maxPoints;
  s.base.output = {};
  s.base.output.progress = false;
  if (a.mission.minActivity > 0) s.base.model.semantics.minActivitySeconds = a.mission.minActivity;
  if (a.mission.metric != "auto")
    if (auto m = cp::parseDistanceMetric(a.mission.metric)) s.base.model.semantics.distance = *m;
  search::checkOptions(s.base, diags, a.config);
  const std::string gnuplot = a.noPlots ? std::string() : bench::findGnuplot();
  if (!a.noPlots && gnuplot.empty())
    diags.error({"--output", 0, 0}, "gnuplot not found on PATH (scripts/install-deps.sh installs gnuplot-nox); "
                                    "--no-plots writes only the tables");
  const fs::path dir = a.out;
  if (fs::exists(dir / "front.json"))
    diags.error({dir.string(), 0, 0}, "the directory already holds a front; choose another -o");
  if (fs::exists(dir) && !fs::is_directory(dir)) diags.error({dir.string(), 0, 0}, "output path is not a directory");
  std::cerr << diags.format();
  if (diags.hasErrors()) return ExitCode::BadInput;
  Diagnostics loadDiags;
  auto load = toLoadOptions(a.mission, loadDiags);
  if (!load) {
    std::cerr << loadDiags.format();
    return ExitCode::BadInput;
  }
  if (a.mission.metric == "auto") load->mission.metric = s.base.model.semantics.distance;
  auto loaded = cp::loadMission(a.mission.mission, *load);
  std::cerr << loaded.diagnostics.format();
  if (!loaded.mission) return ExitCode::BadInput;
  std::error_code ec;
  fs::create_directories(dir / "points", ec);
  if (ec) {
    std::cerr << fmt::format("{}: error: cannot create the output directory\n", dir.string());
    return ExitCode::BadInput;
  }

  const auto front = pareto::computeFront(loaded.mission, s, &report, nullptr);

  json j = {{"mission", a.mission.mission}, {"axes", a.axes}, {"strategy", a.strategy}, {"seed", a.seed},
            {"time_limit", a.timeLimit}, {"distance", std::string(cp::toString(s.base.model.semantics.distance))},
            {"allow_partial", s.base.model.semantics.allowPartial}, {"points", json::array()}, {"sweeps", json::array()}};
  std::string csv = "psi_mobile,epsilon,min_efficacy,energy_kwh,saf,sat,status,proved,verified,dominated,seconds,plan\n";
  std::string md = fmt::format("# Pareto front of `{}`\n\nAxes {}; strategy {}, seed {}, {} s per point, distance {}.\n\n"
                               "| psi_m | SAF >= | E [kWh] | SAF | SAT | proved | verified | on the front | plan |\n"
                               "|---|---|---|---|---|---|---|---|---|\n",
                               a.mission.mission, a.axes, a.strategy, a.seed, a.timeLimit,
                               cp::toString(s.base.model.semantics.distance));
  std::map<int, int> perPsi;
  bool allVerified = true;
  for (const auto& p : front.points) {
    const std::string file = pointFile(p, ++perPsi[p.psiMobile]);
    Diagnostics d;
    if (!cp::writePlanFile(dir / file, p.plan, d)) std::cerr << d.format();
    allVerified = allVerified && p.verified;
    j["points"].push_back({{"psi_mobile", p.psiMobile}, {"epsilon", p.epsilon}, {"min_efficacy", p.minEfficacy},
                           {"energy_kwh", p.energyKwh}, {"saf", p.saf}, {"sat", p.sat}, {"status", p.status},
                           {"proved", p.proved}, {"verified", p.verified}, {"dominated", p.dominated},
                           {"seconds", p.seconds}, {"plan", file}});
    csv += fmt::format("{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{},{},{},{},{:.3f},{}\n", p.psiMobile, p.epsilon,
                       p.minEfficacy, p.energyKwh, p.saf, p.sat, p.status, p.proved, p.verified, p.dominated,
                       p.seconds, file);
    md += fmt::format("| {} | {:.5f} | {:.3f} | {:.5f} | {:.4f} | {} | {} | {} | `{}` |\n", p.psiMobile, p.epsilon,
                      p.energyKwh, p.saf, p.sat, p.proved ? "yes" : "no", p.verified ? "yes" : "NO",
                      p.dominated ? "no (dominated)" : "yes", file);
  }
  md += "\nHow each sweep ended (complete: the next sub-problem was proved infeasible; saf-1: SAF reached 1; "
        "limit: a sub-problem found no plan within its limit; max-points: --max-points reached):\n\n";
  for (const auto& e : front.ends) {
    j["sweeps"].push_back({{"psi_mobile", e.psiMobile}, {"end", e.reason}});
    md += fmt::format("- psi_m {}: {}\n", e.psiMobile, e.reason);
  }
  if (!a.noPlots) md += "\n![front](front.svg)\n";
  const std::string script =
      plotScript(front, s.psiMobile, dir, fmt::format("{} ({})", fs::path(a.mission.mission).stem().string(),
                                                      cp::toString(s.base.model.semantics.distance)));
  if (!writeFile(dir / "front.csv", csv) || !writeFile(dir / "front.md", md) || !writeFile(dir / "front.gp", script) ||
      !writeFile(dir / "front.json", j.dump(2) + "\n")) {
    std::cerr << fmt::format("{}: error: cannot write the front\n", dir.string());
    return ExitCode::BadInput;
  }
  if (!a.noPlots && !bench::runGnuplot(gnuplot, dir, "front.gp", std::cerr)) return ExitCode::InternalError;
  std::cerr << fmt::format("redplan pareto: {} point(s), {} on the front -> {}\n", front.points.size(),
                           std::count_if(front.points.begin(), front.points.end(), [](auto& p) { return !p.dominated; }),
                           (dir / "front.md").string());
  if (!allVerified) return ExitCode::InternalError;  // a plan the verifier rejects is a bug
  return front.points.empty() ? ExitCode::LimitNoPlan : ExitCode::Ok;
}

const CommandRegistration kRegistration(35, [](CLI::App& root, ExitCode& code) {
  auto a = std::make_shared<ParetoArgs>();
  auto* cmd = root.add_subcommand("pareto", "safety/energy(/efficacy) Pareto front by the epsilon-constraint method: "
                                            "verified plan files, a table and a plot (docs/pareto.md)");
  addMissionOptions(*cmd, a->mission);
  cmd->add_option("--axes", a->axes, "safety,energy or safety,energy,efficacy (needs --allow-partial)")->capture_default_str();
  cmd->add_option("--psi-mobile", a->psi, "psi_m values: A..B or a comma list; one series each")->capture_default_str();
  cmd->add_option("--time-limit", a->timeLimit, "seconds per point (sub-problem)")->capture_default_str();
  cmd->add_option("--strategy", a->strategy, "search strategy of every sub-problem")->capture_default_str();
  cmd->add_option("--seed", a->seed, "seed of every sub-problem")->capture_default_str();
  cmd->add_option("--max-points", a->maxPoints, "sub-problems per psi_m at most")->capture_default_str();
  cmd->add_flag("--allow-partial", a->allowPartial, "requirements may be left unsatisfied (efficacy axis)");
  cmd->add_option("--config", a->config, "options file (TOML or TemPl XML) for every other option; weights are "
                                         "replaced by the sweep's");
  cmd->add_flag("--no-plots", a->noPlots, "write only the tables (no gnuplot needed)");
  cmd->add_option("-o,--output", a->out, "output directory")->required();
  cmd->callback([a, &code] { code = runPareto(*a); });
});

}  // namespace
}  // namespace redplan::app
