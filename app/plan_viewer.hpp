// SPDX-License-Identifier: BSD-3-Clause
// The HTML plan viewer file (docs/viewer.md): the page of app/viewer/ (embedded into the
// executable at build time) with the plan's view data (cp/plan/plan_view.hpp) inlined, so the
// written file is self-contained. Shared by `redplan view` and `redplan solve --view`.
#pragma once

#include <filesystem>
#include <string>

#include "common/diagnostic.hpp"
#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"
#include "cp/plan/semantic_options.hpp"

namespace redplan::app {

/// The page for `plan` of `mission`, verified under `options`; `planFile` is shown in its header.
[[nodiscard]] std::string planViewerHtml(const cp::Mission& mission, const cp::Plan& plan,
                                         const cp::SemanticOptions& options, const std::string& planFile);

/// Write the page atomically to `file`; false (and a diagnostic) on I/O failure.
bool writePlanViewer(const std::filesystem::path& file, const cp::Mission& mission, const cp::Plan& plan,
                     const cp::SemanticOptions& options, const std::string& planFile, Diagnostics& diags);

/// Whether `file` can be written (its directory exists and is not `file` itself): checked before
/// long work so a bad path fails at once. False and a diagnostic naming `option` otherwise.
bool checkOutputPath(const std::filesystem::path& file, const std::string& option, Diagnostics& diags);

}  // namespace redplan::app
