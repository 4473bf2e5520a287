// SPDX-License-Identifier: BSD-3-Clause
// The thin `redplan` executable: builds the CLI from the registered subcommands and maps their
// results to exit codes. All work happens in the libraries.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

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
  // One syntax for booleans everywhere: `--x true|false` means `--x=true|false`. CLI11 reads the
  // second form for flags only, and for options taking a value both are the same.
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    const std::string next = i + 1 < argc ? argv[i + 1] : "";
    if (a.rfind("--", 0) == 0 && a.size() > 2 && a.find('=') == std::string::npos && (next == "true" || next == "false")) {
      a += "=" + next;
      ++i;
    }
    args.push_back(std::move(a));
  }
  std::reverse(args.begin(), args.end());  // CLI11 reads a vector from the back
  try {
    cli.parse(args);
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
