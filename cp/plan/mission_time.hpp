// SPDX-License-Identifier: BSD-3-Clause
// Mission time for people: seconds since the mission start written as days, hours, minutes and
// seconds ("2d 03:04:05", "1:34:01", "0:00:12"), always next to the seconds themselves in
// output, so that 231700 s reads as 2d 16:21:40 without a calculator.
#pragma once

#include <optional>
#include <string>

namespace redplan::cp {

/// "[Nd ]h:mm:ss" of `seconds` (rounded to the second; negative times get a leading '-').
[[nodiscard]] std::string missionTime(double seconds);
/// "231700 s (2d 16:21:40)".
[[nodiscard]] std::string secondsAndMissionTime(double seconds);
/// "[2101, 5101] (0:35:01 .. 1:25:01)": an interval in seconds and in mission time; without an end
/// (a route's last stay) "[7503, end] (2:05:03 .. end)".
[[nodiscard]] std::string intervalAndMissionTime(double from, std::optional<double> to);

}  // namespace redplan::cp
