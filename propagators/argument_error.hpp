// SPDX-License-Identifier: BSD-3-Clause
// ArgumentError: the typed exception post functions throw on programmer misuse (mismatched array
// sizes, negative demands). It names the post function, like Gecode's Int::ArgumentSizeMismatch.
// Never used for user input (that is a Diagnostic) or for search outcomes (those are statuses).
#pragma once

#include <stdexcept>
#include <string>

namespace redplan::propagators {

/// Misuse of a post function: `function` is the post function's name.
class ArgumentError : public std::invalid_argument {
 public:
  ArgumentError(const std::string& function, const std::string& what)
      : std::invalid_argument(function + ": " + what) {}
};

}  // namespace redplan::propagators
