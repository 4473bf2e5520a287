// SPDX-License-Identifier: BSD-3-Clause
// The thin `redplan` executable: builds the CLI from the registered subcommands and maps their
// results to exit codes. All work happens in the libraries.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>

#include "app/command_registry.hpp"
#include "common/version.hpp"

namespace redplan::app {
std::vector<std::pair<int, CommandFactory>>& commandRegistry() {
  static std::vector<std::pair<int, CommandFactory>> registry;
  return registry;
}
}  // namespace redplan::app

int main(int argc, char** argv) {
  using namespace redplan;
  CLI::App cli{"redplan: plans reconfigurable multi-robot missions (TemPl missions, MoreOrg models)",
               "redplan"};
  cli.set_version_flag("--version", std::string("redplan ") + versionString());
  cli.require_subcommand(1);
  ExitCode code = ExitCode::Ok;
  auto& registry = app::commandRegistry();
  std::stable_sort(registry.begin(), registry.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [order, factory] : registry) factory(cli, code);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = cli.exit(e);
    // usage errors are bad input; --help/--version exit 0
    return rc == 0 ? 0 : static_cast<int>(ExitCode::BadInput);
  } catch (const std::exception& e) {
    std::cerr << "redplan: internal error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::InternalError);
  }
  return static_cast<int>(code);
}
