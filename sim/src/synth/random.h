#pragma once
// Internal: the synthesizer's pseudo-random numbers. Its own generator and
// distributions (SplitMix64, Box-Muller) rather than <random>'s, whose
// distributions differ between standard libraries: the same seed must give
// the same session everywhere.
#include <cstdint>

namespace c3d::sim::synth::detail {

class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed ^ 0x6a09e667f3bcc909ULL) {}
  uint64_t next();
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Standard normal (Box-Muller, one value per call).
  double normal();
  /// An independent stream (for one purpose: jitter, drops, motion).
  Random fork(uint64_t salt);

 private:
  uint64_t state_;
};

}  // namespace c3d::sim::synth::detail
