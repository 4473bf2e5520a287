// SPDX-License-Identifier: BSD-3-Clause
// redplan public API: a mission's model as a self-contained MiniZinc model (docs/embedding.md,
// "redplan export-mzn"): the data of the model instance inline, the constraints of redplan's
// layered model written with the redplan globals of share/minizinc/redplan/redplan.mzn, and the
// cost minimised in the same integer units as redplan's own model.
#pragma once

#include <string>

#include "common/diagnostic.hpp"
#include "redplan/instance.hpp"

namespace redplan {

/// The MiniZinc text, or "" with the reason in `diags` (options the export does not cover:
/// allow-partial).
[[nodiscard]] std::string exportMiniZinc(const ModelInstance& instance, Diagnostics& diags);

}  // namespace redplan
