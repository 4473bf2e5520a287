// SPDX-License-Identifier: BSD-3-Clause
// Subcommands register themselves: each app/<name>_command.cpp defines one static
// CommandRegistration, so adding a subcommand touches no other file.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <vector>

#include "common/exit_codes.hpp"

namespace redplan::app {

/// Adds a subcommand to `root`; its callback stores the command's exit code in `exitCode`.
using CommandFactory = std::function<void(CLI::App& root, ExitCode& exitCode)>;

/// All registered factories, in registration order (sorted by name when the CLI is built).
std::vector<std::pair<int, CommandFactory>>& commandRegistry();

/// Registers a subcommand factory at static-initialisation time; `order` fixes --help order.
struct CommandRegistration {
  CommandRegistration(int order, CommandFactory factory) {
    commandRegistry().emplace_back(order, std::move(factory));
  }
};

/// The subcommand `name` of `root`, created with `description` if it does not exist yet; lets
/// several files add children to one group (`om show` and `om query` live in different files).
inline CLI::App& subcommandGroup(CLI::App& root, const std::string& name,
                                 const std::string& description) {
  for (auto* sub : root.get_subcommands({})) {
    if (sub->get_name() == name) return *sub;
  }
  auto* group = root.add_subcommand(name, description);
  group->require_subcommand(1);
  return *group;
}

}  // namespace redplan::app
