// SPDX-License-Identifier: BSD-3-Clause
// Test support for cp/model: load a mission file, post the model with its default branching and
// run DFS to the first plan; format a verifier report. Shared by the corpus tests so that each
// states only what it checks about the plan.
#pragma once

#include <doctest/doctest.h>
#include <gecode/search.hh>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cp/mission/mission_reader.hpp"
#include "cp/model/mission_model.hpp"
#include "cp/plan/verifier.hpp"
#include "test/violations.hpp"

namespace redplan::test {

/// Outcome of a first-plan search.
struct FirstPlan {
  std::shared_ptr<const cp::Mission> mission;  ///< the loaded mission
  std::optional<cp::Plan> plan;                ///< the first plan, if DFS found one
  bool stopped = false;                        ///< the time limit ended the search
};

/// Load `file` (REQUIREs success), post the model and its default branching, DFS for `ms`.
inline FirstPlan firstPlan(const std::filesystem::path& file, unsigned ms) {
  cp::LoadOptions lo;
  lo.catalog = orgmodel::Catalog::fromEnvironment();
  const auto loaded = cp::loadMission(file, lo);
  INFO(loaded.diagnostics.format());
  REQUIRE(loaded.mission);
  const auto built = cp::buildModelInstance(loaded.mission, cp::ModelOptions{});
  INFO(built.diagnostics.format());
  REQUIRE(built.instance);
  auto root = std::make_unique<cp::MissionModel>(built.instance);
  root->branchDefault();
  Gecode::Search::Options so;
  so.stop = Gecode::Search::Stop::time(ms);
  Gecode::DFS<cp::MissionModel> engine(root.get(), so);
  root.reset();  // the engine works on its own copy
  FirstPlan out;
  out.mission = loaded.mission;
  std::unique_ptr<cp::MissionModel> s(engine.next());
  out.stopped = engine.stopped();
  if (s) out.plan = cp::extractPlan(*s);
  return out;
}

}  // namespace redplan::test
