// SPDX-License-Identifier: BSD-3-Clause
// Mission time formatting (see mission_time.hpp).
#include "cp/plan/mission_time.hpp"

#include <fmt/format.h>

#include <cmath>

namespace redplan::cp {

std::string missionTime(double seconds) {
  if (!std::isfinite(seconds)) return seconds > 0 ? "inf" : "-inf";
  const bool negative = seconds < 0;
  auto total = static_cast<long long>(std::llround(std::fabs(seconds)));
  const long long days = total / 86400;
  total %= 86400;
  const long long h = total / 3600, m = (total % 3600) / 60, s = total % 60;
  const std::string sign = negative ? "-" : "";
  if (days > 0) return fmt::format("{}{}d {:02}:{:02}:{:02}", sign, days, h, m, s);
  return fmt::format("{}{}:{:02}:{:02}", sign, h, m, s);
}

std::string secondsAndMissionTime(double seconds) {
  return fmt::format("{} s ({})", seconds, missionTime(seconds));
}

std::string intervalAndMissionTime(double from, std::optional<double> to) {
  if (!to) return fmt::format("[{}, end] ({} .. end)", from, missionTime(from));
  return fmt::format("[{}, {}] ({} .. {})", from, *to, missionTime(from), missionTime(*to));
}

}  // namespace redplan::cp
