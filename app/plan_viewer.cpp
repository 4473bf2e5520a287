// SPDX-License-Identifier: BSD-3-Clause
#include "app/plan_viewer.hpp"

#include "app/output_file.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <string_view>
#include <system_error>

#include "cp/plan/plan_json.hpp"
#include "cp/plan/plan_view.hpp"
#include "cp/plan/verifier.hpp"

namespace redplan::app {
namespace viewer_assets {
// Defined in the build's generated/viewer_assets.cpp (cmake/embed_files.cmake, app/CMakeLists.txt).
extern const std::string_view khtml;
extern const std::string_view kcss;
extern const std::string_view kjs;
}  // namespace viewer_assets

namespace {

/// `page` with its one `slot` replaced by `content`. A missing slot is a build bug, not bad input.
std::string fill(std::string page, std::string_view slot, std::string_view content) {
  const auto at = page.find(slot);
  if (at == std::string::npos) throw std::logic_error(fmt::format("viewer.html lacks the slot {}", slot));
  page.replace(at, slot.size(), content);
  return page;
}

}  // namespace

std::string planViewerHtml(const cp::Mission& mission, const cp::Plan& plan, const cp::SemanticOptions& options,
                           const std::string& planFile) {
  const auto report = cp::verifyPlan(mission, plan, options);
  const std::string data = cp::planViewJson(mission, plan, report, planFile);
  // Data last: it is the only part not written by us, so no slot marker inside it is ever replaced.
  std::string page(viewer_assets::khtml);
  page = fill(std::move(page), "/*REDPLAN:CSS*/", viewer_assets::kcss);
  page = fill(std::move(page), "/*REDPLAN:JS*/", viewer_assets::kjs);
  return fill(std::move(page), "/*REDPLAN:DATA*/", data);
}

bool writePlanViewer(const std::filesystem::path& file, const cp::Mission& mission, const cp::Plan& plan,
                     const cp::SemanticOptions& options, const std::string& planFile, Diagnostics& diags) {
  return cp::writeFileAtomically(file, planViewerHtml(mission, plan, options, planFile), diags);
}

bool checkOutputPath(const std::filesystem::path& file, const std::string& option, Diagnostics& diags) {
  if (file.empty()) {
    diags.error({option, 0, 0}, "cannot write an output file without a name");
    return false;
  }
  return checkOutputFile(file, diags);  // one check for every output file (app/output_file.hpp)
}

}  // namespace redplan::app
