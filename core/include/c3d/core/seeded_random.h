#pragma once
// The project's one seeded generator: SplitMix64 (Steele, Lea, Flood 2014)
// and its own distributions, because <random>'s distributions differ between
// standard libraries and the same seed must give the same numbers (sessions,
// exercise variants, test data) on every platform. Recorded sessions and
// reference files depend on these exact numbers: the algorithm, the order in
// which values are drawn and every constant are part of the format.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "c3d/core/vec.h"

namespace c3d {

class SeededRandom {
 public:
  /// `stream` separates users of one seed (the synthesizer's sessions and an
  /// exercise's variants never share a sequence); forks keep it.
  explicit SeededRandom(uint64_t seed, uint64_t stream = 0) : state_(seed ^ stream), stream_(stream) {}

  uint64_t next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1), from the top 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Uniform in {0, ..., n - 1} (0 when n is 0); the modulo bias is below
  /// n / 2^64, nothing for test data and mutations.
  std::size_t below(std::size_t n) { return n ? static_cast<std::size_t>(next() % n) : 0; }
  /// Standard normal (Box-Muller, one value per call).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  /// Uniform in the ball of this radius (rejection from the cube).
  Vec3 in_ball(double radius) {
    for (;;) {
      Vec3 v(2 * uniform() - 1, 2 * uniform() - 1, 2 * uniform() - 1);
      if (v.squaredNorm() <= 1) return radius * v;
    }
  }
  /// An independent generator for one purpose (jitter, drops, motion).
  SeededRandom fork(uint64_t salt) { return SeededRandom(next() ^ (salt * 0xd1b54a32d192ed03ULL), stream_); }

 private:
  uint64_t state_;
  uint64_t stream_;
};

}  // namespace c3d
