// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the mission reader, validator and temporal network on arbitrary bytes. Anything may be
// rejected with diagnostics; nothing may crash, hang or leak. The organisation model is a small
// one built in code so that iterations stay fast and every validation branch is reachable.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "cp/mission/mission_reader.hpp"
#include "cp/mission/mission_writer.hpp"
#include "cp/temporal/instance.hpp"
#include "orgmodel/vocabulary.hpp"

namespace {
std::shared_ptr<const redplan::orgmodel::OrganizationModel> model() {
  using namespace redplan::orgmodel;
  static const auto m = [] {
    auto om = std::make_shared<OrganizationModel>();
    om->iri = "http://www.rock-robotics.org/2015/12/projects/TransTerrA";
    for (const char* name : {"SherpaTT", "Payload", "CoyoteIII"}) {
      AgentType t;
      t.iri = vocab::schema(name);
      t.properties[vocab::kNominalVelocity] = std::string_view(name) == "Payload" ? 0.0 : 0.5;
      om->agentTypes[t.iri] = t;
      om->classes[t.iri] = ClassInfo{t.iri, {}, {}, name};
    }
    for (const char* name : {"TransportProvider", "LocationImageProvider"}) {
      Functionality f;
      f.iri = vocab::schema(name);
      om->functionalities[f.iri] = f;
      om->classes[f.iri] = ClassInfo{f.iri, {}, {}, name};
    }
    return om;
  }();
  return m;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  redplan::cp::LoadOptions options;
  options.model = model();
  const auto result = redplan::cp::loadMissionText(text, "fuzz.xml", options);
  if (result.mission) {
    // what loads must also write and read back
    const auto xml = redplan::cp::writeMissionXml(*result.mission);
    const auto again = redplan::cp::loadMissionText(xml, "fuzz-written.xml", options);
    if (!again.mission || !again.mission->sameContent(*result.mission)) __builtin_trap();
    // temporal validation, point algebra, STN and overlap cliques (capped) must not crash either
    const auto instance = redplan::cp::Instance::create(result.mission);
    if (instance.instance == nullptr && !instance.diagnostics.hasErrors()) __builtin_trap();
  }
  return 0;
}
