// SPDX-License-Identifier: BSD-3-Clause
// "Did you mean ...?" for every name a user can misspell (agent types, functionalities,
// locations, timepoints, model properties, options). One rule everywhere, so that a typo is
// caught the same way in a mission, a TOML model and on the command line: a candidate that
// differs only in letter case wins; otherwise the single closest candidate within a small edit
// distance (1 for short names, 2 from 8 characters on), compared case-insensitively.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace redplan {

/// The candidate `name` most likely meant, or nullopt if none is close or several are equally close.
/// `name` itself (an exact match) is never suggested.
[[nodiscard]] std::optional<std::string> suggestName(std::string_view name, const std::vector<std::string>& candidates);

/// " (did you mean 'X'?)" for suggestName's answer, or "" when there is none.
[[nodiscard]] std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace redplan
