// SPDX-License-Identifier: BSD-3-Clause
// Per-run random streams of the failure simulation. Run i of a simulation with seed S draws from
// its own stream, derived from (S, i) alone, so a run's outcome does not depend on which thread
// executes it or on how many threads there are (docs/simulation.md, "Determinism"). The
// generator is SplitMix64 (Steele, Lea, Flood 2014) written out here rather than a standard
// library distribution, whose output the C++ standard leaves to the implementation.
#pragma once

#include <cmath>
#include <cstdint>

namespace redplan::sim {

/// A reproducible stream of 64-bit words and uniform doubles.
class RandomStream {
 public:
  /// The stream of run `run` of a simulation seeded with `seed`.
  RandomStream(std::uint64_t seed, std::uint64_t run) : state_(mix(mix(seed) ^ (run * 0xD1B54A32D192ED03ULL))) {}

  /// Next 64-bit word.
  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ULL;
    return mix(state_);
  }
  /// Uniform in the open interval (0, 1): 53 random bits, never 0 (logarithms are safe).
  double uniform() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }
  /// Exponential(1) variate.
  double exponential() { return -std::log(uniform()); }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

}  // namespace redplan::sim
