// SPDX-License-Identifier: BSD-3-Clause
// MissionModel: a Space around one MissionVars (the model itself is in mission_vars.cpp).
#include "cp/model/mission_model.hpp"

namespace redplan::cp {

MissionModel::MissionModel(std::shared_ptr<const ModelInstance> instance)
    : vars(MissionVars::post(*this, std::move(instance))) {}

MissionModel::MissionModel(MissionModel& other) : IntMinimizeSpace(other) { vars.update(*this, other.vars); }

Gecode::Space* MissionModel::copy() { return new MissionModel(*this); }

VarsLocator MissionModel::locator() { return memberVars(&MissionModel::vars); }

void MissionModel::branchDefault() { vars.branchDefault(*this, locator()); }

}  // namespace redplan::cp
