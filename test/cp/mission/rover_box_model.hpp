// SPDX-License-Identifier: BSD-3-Clause
// A two-type organisation model built in code for the mission tests: Rover (mobile, 2 m/s) and Box
// (immobile), plus the functionalities Camera and Drill with no provider; and spec requirement items.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cp/mission/mission_spec.hpp"
#include "orgmodel/organization_model.hpp"
#include "orgmodel/vocabulary.hpp"

namespace redplan::test {

inline const std::string kRover = "urn:t#Rover", kBox = "urn:t#Box", kCam = "urn:t#Camera", kDrill = "urn:t#Drill";

/// The model; a Rover carries `roverCapacity` units (a Box needs one).
inline std::shared_ptr<const orgmodel::OrganizationModel> roverBoxModel(double roverCapacity = 0.0) {
  auto m = std::make_shared<orgmodel::OrganizationModel>();
  m->iri = "urn:t";
  for (const auto& t : {kRover, kBox}) {
    orgmodel::AgentType a;
    a.iri = t;
    a.properties[orgmodel::vocab::kNominalVelocity] = t == kRover ? 2.0 : 0.0;
    if (t == kRover && roverCapacity > 0) a.properties[orgmodel::vocab::kTransportCapacity] = roverCapacity;
    m->agentTypes[t] = a;
    m->classes[t] = orgmodel::ClassInfo{t, {}, {}, t.substr(6)};
  }
  for (const auto& f : {kCam, kDrill}) {
    m->functionalities[f] = orgmodel::Functionality{f, {}};
    m->classes[f] = orgmodel::ClassInfo{f, {}, {}, f.substr(6)};
  }
  return m;
}

/// A requirement item of a spec: id at loc over [from, to], asking for `resources`.
inline cp::MissionSpec::RequirementItem requirementItem(int id, const char* loc, const char* from, const char* to,
                                                        std::vector<cp::MissionSpec::ResourceItem> resources) {
  cp::MissionSpec::RequirementItem item;
  item.id = id;
  item.location = loc;
  item.from = from;
  item.to = to;
  item.resources = std::move(resources);
  return item;
}

}  // namespace redplan::test
