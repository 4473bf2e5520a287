// SPDX-License-Identifier: BSD-3-Clause
// The carry-free relaxation: a lower bound that holds for every plan of the mission, whatever its
// legs (docs/design/model.md, "Proof by relaxation").
//
// Where the layered model still works under a leg restriction (several carriers with cargo),
// its answer is exact if no plan at all can beat it. The relaxation is a mission in which every
// immobile agent moves on its own, at the speed of the fastest carrier, with no capacity, no
// docking and no rho, but not before the earliest moment a carrier could have fetched it
// (release time: the nearest carrier's approach plus the rho of docking two coalitions). Every
// valid plan of the mission, with any number of legs in any gap, is a plan of the relaxation
// with the same times, assignments and SAF and no more energy; and the relaxation has no cargo,
// so the lemma "no cargo" makes its layered model exact. Hence: the relaxation has no plan
// cheaper than C (proved by an exhausted search) => no plan of the mission is cheaper than C;
// and no plan at all => the mission has none.
#pragma once

#include <memory>
#include <string>

#include "cp/model/model_instance.hpp"

namespace redplan::cp {

/// The carry-free relaxation of `in` (same layer order, no waypoint layers, legs across layers),
/// or null with `why` set when it would not be exact for itself (the lemma "no cargo" does not
/// hold for it: alpha < 0, min-access, allow-partial, no triangle inequality, an immobile type no
/// carrier can carry that could serve away from its start) or `in` has waypoint layers.
[[nodiscard]] std::shared_ptr<const ModelInstance> carryFreeRelaxation(const ModelInstance& in, std::string* why = nullptr);

}  // namespace redplan::cp
