// SPDX-License-Identifier: BSD-3-Clause
// agentClasses: see agent_classes.hpp.
#include "cp/model/agent_classes.hpp"

#include <map>
#include <tuple>

#include "cp/model/model_instance.hpp"

namespace redplan::cp {

std::vector<AgentClass> agentClasses(const ModelInstance& in) {
  std::vector<AgentClass> out;
  std::map<std::tuple<int, int, int>, std::size_t> index;  // (type, start, startGroup) -> class
  for (int a = 0; a < in.agentCount(); ++a) {
    const auto& ag = in.agent(a);
    const auto key = std::make_tuple(ag.type, ag.start, ag.startGroup);
    auto [it, fresh] = index.emplace(key, out.size());
    if (fresh) out.push_back({ag.type, ag.start, ag.startGroup, {}});
    out[it->second].agents.push_back(a);
  }
  return out;
}

}  // namespace redplan::cp
