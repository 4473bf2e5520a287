// SPDX-License-Identifier: BSD-3-Clause
// The infeasibility explanation (see explain.hpp).
#include "search/explain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <set>

#include "search/solve.hpp"

namespace redplan::search {
namespace {

using Clock = std::chrono::steady_clock;
using cp::MissionElement;

enum class Answer { Infeasible, Feasible, Unknown, Structural };

std::set<int> startIds(const cp::Mission& m) {
  std::set<int> ids;
  for (const auto& r : m.requirements())
    if (r.start) ids.insert(r.fileIds.begin(), r.fileIds.end());
  return ids;
}

SourcePos positionOf(const cp::MissionSpec& spec, const MissionElement& e) {
  switch (e.kind) {
    case MissionElement::Kind::Requirement: return spec.requirements.at(e.index).pos;
    case MissionElement::Kind::ModelConstraint: return spec.modelConstraints.at(e.index).pos;
    case MissionElement::Kind::Relation: return spec.relations.at(e.index).pos;
    case MissionElement::Kind::Duration: return spec.durations.at(e.index).pos;
  }
  return {};
}

class DeletionFilter {
 public:
  DeletionFilter(const cp::Mission& mission, const PlannerOptions& options, const ExplainOptions& limits,
                 const std::function<void(const std::string&)>& progress)
      : mission_(mission), options_(options), limits_(limits), progress_(progress), starts_(startIds(mission)) {
    options_.search.strategy = Strategy::Dfs;  // any plan answers the question
    options_.search.threads = 1;
    options_.output = {};
    options_.output.progress = false;
  }

  Explanation run() {
    const auto& spec = mission_.spec();
    std::vector<MissionElement> candidates;
    for (std::size_t i = 0; i < spec.requirements.size(); ++i)
      if (spec.requirements[i].active && !starts_.count(spec.requirements[i].id))
        candidates.push_back({MissionElement::Kind::Requirement, i});
    for (std::size_t i = 0; i < spec.modelConstraints.size(); ++i)
      candidates.push_back({MissionElement::Kind::ModelConstraint, i});
    for (std::size_t i = 0; i < spec.durations.size(); ++i) candidates.push_back({MissionElement::Kind::Duration, i});
    for (std::size_t i = 0; i < spec.relations.size(); ++i) candidates.push_back({MissionElement::Kind::Relation, i});

    Explanation out;
    out.minimal = true;
    int structural = 0;
    std::vector<MissionElement> dropped;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      auto trial = dropped;
      trial.push_back(candidates[k]);
      const Answer a = ask(trial, fmt::format("{}/{}", k + 1, candidates.size()), cp::describe(spec, candidates[k]));
      if (a == Answer::Infeasible) dropped = std::move(trial);
      else if (a == Answer::Unknown) out.minimal = false;
      else if (a == Answer::Structural) ++structural;
    }
    for (const auto& c : candidates) {
      if (std::find(dropped.begin(), dropped.end(), c) != dropped.end()) continue;
      out.items.push_back({cp::toString(c.kind), cp::describe(spec, c), positionOf(spec, c), c});
    }
    out.solverCalls = calls_;
    out.seconds = std::chrono::duration<double>(Clock::now() - t0_).count();
    if (out.items.empty()) {
      // Nothing but the start requirements is left, and they alone have no plan.
      for (std::size_t i = 0; i < spec.requirements.size(); ++i)
        if (spec.requirements[i].active && starts_.count(spec.requirements[i].id)) {
          MissionElement e{MissionElement::Kind::Requirement, i};
          out.items.push_back({"start-requirement", cp::describe(spec, e), positionOf(spec, e), e});
        }
      out.minimal = false;
      out.summary = "the start requirements alone have no plan (where the agents start cannot be satisfied)";
    } else {
      out.summary = fmt::format("these {} mission elements cannot hold together{}{} ({} solver calls, {:.1f} s)",
                                out.items.size(),
                                !out.minimal ? "; some calls reached their time limit, so the set may not be minimal"
                                : structural == 0 ? "; without any one of them the rest has a plan"
                                                  : "; without any one of them the rest has a plan, except",
                                structural == 0 ? std::string()
                                                : fmt::format(" {} without which other requirements would become start "
                                                              "requirements", structural),
                                out.solverCalls, out.seconds);
    }
    return out;
  }

 private:
  Answer ask(const std::vector<MissionElement>& drop, const std::string& step, const std::string& what) {
    const double left = limits_.totalSeconds - std::chrono::duration<double>(Clock::now() - t0_).count();
    if (left <= 0) return Answer::Unknown;
    auto created = cp::Mission::create(cp::withoutElements(mission_.spec(), drop), mission_.model(),
                                       mission_.options());
    // A drop that makes the mission invalid, or moves where agents start, is not a relaxation.
    if (!created.mission) return Answer::Unknown;
    if (startIds(*created.mission) != starts_) {
      if (progress_) progress_(fmt::format("explain {}: without {}: kept (other requirements would become start "
                                           "requirements)", step, what));
      return Answer::Structural;
    }
    if (created.mission->requirements().empty()) return Answer::Feasible;
    PlannerOptions o = options_;
    o.search.timeLimitSeconds = std::min(limits_.callSeconds, left);
    ++calls_;
    const auto result = solve(created.mission, o);
    Answer a = Answer::Unknown;
    // Under a restriction of the model the conflict is one within that restriction (the summary of
    // solve names it); that is still what the user needs to see first.
    if (result.status == SolveStatus::Infeasible || result.status == SolveStatus::InfeasibleUnderRestriction)
      a = Answer::Infeasible;
    else if (result.best) a = Answer::Feasible;
    if (progress_)
      progress_(fmt::format("explain {}: without {}: {}", step, what,
                            a == Answer::Infeasible ? "still infeasible (dropped)"
                            : a == Answer::Feasible ? "feasible (kept: necessary)"
                                                    : "no answer within the limit (kept)"));
    return a;
  }

  const cp::Mission& mission_;
  PlannerOptions options_;
  ExplainOptions limits_;
  const std::function<void(const std::string&)>& progress_;
  std::set<int> starts_;
  Clock::time_point t0_ = Clock::now();
  int calls_ = 0;
};

}  // namespace

Explanation explainInfeasible(const cp::Mission& mission, const PlannerOptions& options, const ExplainOptions& limits,
                              const std::function<void(const std::string&)>& progress) {
  if (!options.model.semantics.allowPartial) {
    if (auto reasons = cp::reasonsBeforeSearch(mission); !reasons.empty()) {
      Explanation out;
      out.items = std::move(reasons);
      out.beforeSearch = true;
      out.minimal = true;
      out.summary = out.items.size() == 1 ? "known before search: this requirement cannot be met"
                                          : "known before search: each of these requirements alone cannot be met";
      return out;
    }
  }
  return DeletionFilter(mission, options, limits, progress).run();
}

}  // namespace redplan::search
