// SPDX-License-Identifier: BSD-3-Clause
// A host program that embeds redplan's mission model in a Gecode space of its own (derived from
// Gecode::IntMinimizeSpace only: redplan::post fills its handles, its copy constructor updates
// them), adds a side constraint redplan knows nothing about (an agent kept away from a location
// for the whole mission) and a variable of its own (how many agents take part), solves with
// Gecode's BAB and prints the plan after redplan's verifier re-checked it.
//
//   embed_example [MISSION] [AGENT] [LOCATION] [PLAN.json]
// defaults: the installed tiny mission two-rovers-image, CoyoteIII#0 kept away from siteA (where
// redplan's own optimum sends it, so the constraint changes the plan).
// Exit 0: a verified plan that respects the side constraint; 1: none; 2: bad input.
#include <gecode/search.hh>

#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include <redplan/redplan.hpp>

namespace {

/// The host's space: redplan's mission model plus "agent never at location", and the number of
/// agents that take part as a variable of the host's.
class Host : public Gecode::IntMinimizeSpace {
 public:
  Host(std::shared_ptr<const redplan::ModelInstance> instance, int agent, int location)
      : vars(redplan::post(*this, std::move(instance))),
        agentsUsed(*this, 0, vars.instance().agentCount()) {
    const int layers = static_cast<int>(vars.instance().layerOrder.size());
    for (int k = 0; k < layers; ++k) Gecode::rel(*this, vars.position(agent, k), Gecode::IRT_NQ, location);
    Gecode::linear(*this, vars.used(), Gecode::IRT_EQ, agentsUsed);
  }
  // Clone: redplan's handles and the host's own variable, each updated as Gecode asks.
  Host(Host& other) : Gecode::IntMinimizeSpace(other) {
    vars.update(*this, other.vars);
    agentsUsed.update(*this, other.agentsUsed);
  }
  Gecode::Space* copy() override { return new Host(*this); }
  // What BAB minimises: redplan's cost (a host may minimise anything of its own instead).
  Gecode::IntVar cost() const override { return vars.cost(); }

  redplan::MissionVars vars;  // handles of the mission model's variables in this space
  Gecode::IntVar agentsUsed;  // the host's own variable
};

}  // namespace

int main(int argc, char** argv) {
  const std::string mission = argc > 1 ? argv[1] : std::string(REDPLAN_DATA_DIR) + "/missions/tiny/two-rovers-image.xml";
  const std::string agentName = argc > 2 ? argv[2] : "CoyoteIII#0";
  const std::string locationName = argc > 3 ? argv[3] : "siteA";
  const std::string planFile = argc > 4 ? argv[4] : "";

  redplan::LoadRequest request;
  request.mission = mission;
  request.omPath.push_back(REDPLAN_ORGMODEL_DIR);
  const redplan::Loaded loaded = redplan::loadMission(request);
  std::cerr << loaded.diagnostics.format();
  if (!loaded.ok()) return 2;
  const int agent = redplan::agentIndex(*loaded.instance, agentName);
  const int location = redplan::locationIndex(*loaded.instance, locationName);
  if (agent < 0 || location < 0) {
    std::cerr << mission << ": error: no agent '" << agentName << "' or no location '" << locationName << "'\n";
    return 2;
  }

  auto root = std::make_unique<Host>(loaded.instance, agent, location);
  // redplan's branchings on the host's handles (&Host::vars: where a clone keeps them), then the
  // host's variable (fixed by then; a leaf must assign every variable).
  redplan::postBranching(*root, &Host::vars, request.options.search, request.options.seed);
  Gecode::branch(*root, root->agentsUsed, Gecode::INT_VAL_MIN());
  Gecode::BAB<Host> engine(root.get());
  std::unique_ptr<Host> best;
  while (Host* s = engine.next()) best.reset(s);  // each solution is better than the last
  if (!best) {
    std::cout << "no plan with " << agentName << " kept away from " << locationName << "\n";
    return 1;
  }

  redplan::Plan plan = redplan::extractPlan(best->vars);
  plan.status = engine.stopped() ? redplan::cp::PlanStatus::Feasible : redplan::cp::PlanStatus::Optimal;
  const redplan::VerificationReport report = redplan::verify(*loaded.mission, plan);
  bool respected = true;
  for (const auto& route : plan.agents)
    if (route.agent == agentName)
      for (const auto& stay : route.stays) respected = respected && stay.location != locationName;

  std::cout << std::setprecision(9) << "cost " << plan.cost.cost << " (" << (engine.stopped() ? "feasible" : "optimal") << ")\n";
  std::cout << "agents taking part: " << best->agentsUsed.val() << "\n";
  for (const auto& r : plan.requirements) {
    std::cout << "requirement " << r.id << " at " << r.location << " [" << r.from << ", " << r.to << "]:";
    for (const auto& a : r.agents) std::cout << " " << a;
    std::cout << "\n";
  }
  for (const auto& route : plan.agents) {
    std::cout << route.agent << ":";
    for (const auto& stay : route.stays) std::cout << " " << stay.location << "@" << stay.arrival;
    std::cout << "\n";
  }
  std::cout << "verifier: " << (report.valid() ? "valid" : "INVALID") << " (" << report.violations.size()
            << " violations)\n";
  for (const auto& v : report.violations) std::cout << "  " << v.message << "\n";
  std::cout << "side constraint (" << agentName << " never at " << locationName << "): "
            << (respected ? "respected" : "VIOLATED") << "\n";
  if (!planFile.empty()) {
    redplan::Diagnostics diags;
    if (!redplan::cp::writePlanFile(planFile, plan, diags)) {
      std::cerr << diags.format();
      return 2;
    }
  }
  return report.valid() && respected ? 0 : 1;
}
