// SPDX-License-Identifier: BSD-3-Clause
// MissionBuilder: the validating builder behind Mission::create (internal to cp/mission). It turns
// a MissionSpec into the immutable Mission, validating every element and collecting all errors
// (up to the cap) instead of stopping at the first. The steps run in the order of dependence:
// model (overrides) -> pool -> locations -> timepoints -> requirements (merged) -> constraints ->
// agent placement -> distances. Mission befriends this class because it is the only code that
// fills a Mission's fields, once. The steps are split over mission_builder*.cpp by topic.
#pragma once

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "cp/mission/mission.hpp"
#include "cp/mission/mission_spec.hpp"
#include "orgmodel/organization_model.hpp"

namespace redplan::cp {

/// Builds one Mission from a spec; used once per Mission::create call. Each build step adds its
/// diagnostics and leaves the Mission consistent for the steps after it.
class MissionBuilder {
 public:
  MissionBuilder(const MissionSpec& spec, std::shared_ptr<const orgmodel::OrganizationModel> model,
                 const MissionOptions& options)
      : m_(new Mission()), base_(std::move(model)) {
    m_->spec_ = spec;
    m_->options_ = options;
    m_->name_ = spec.name;
    m_->baseModel_ = base_;
  }

  MissionResult build();

 private:
  const orgmodel::OrganizationModel& om() const { return *m_->model_; }
  SourcePos pos(const SourcePos& p) const { return p; }

  bool isAgentType(const std::string& iri) const { return om().agentTypes.count(iri) > 0; }
  bool isFunctionality(const std::string& iri) const { return om().functionalities.count(iri) > 0; }
  std::string shortName(const std::string& iri) const { return om().shortName(iri); }
  std::string hint(const std::string& name) const;
  std::string locationHint(const std::string& name) const;  ///< " (did you mean 'x'?)" over declared locations
  // Old functionality names (TransportService, LogisticHub) -> current ones, when the model
  // only knows the current name.
  void normaliseLegacyNames();
  void applyOverrides();
  void buildPool();
  void buildLocations();
  TimepointIndex timepoint(const std::string& name, const SourcePos& p);
  // The resources of one file requirement applied to a (possibly shared) merged requirement.
  void addResources(const MissionSpec::RequirementItem& r, Requirement& req, bool fresh);
  std::string shortNameOr(const std::string& iri) const;
  void buildRequirements();
  template <class T>
  static void sortUnique(std::vector<T>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }

  void buildRelations();
  void buildModelConstraints();
  void placeAgents();
  void computeDistances();
  void warnUnused();
  void warnTimepoints();
  void checkVelocity(const PoolEntry& e, double v);

  std::unique_ptr<Mission> m_;
  std::shared_ptr<const orgmodel::OrganizationModel> base_;
  Diagnostics diags_;
  std::map<std::string, TimepointIndex> timepointIndex_;
  std::map<int, RequirementId> fileIdToReq_;
};

}  // namespace redplan::cp
