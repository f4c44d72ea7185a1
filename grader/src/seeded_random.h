#pragma once
// A seeded generator whose numbers are the same on every platform and
// library (std distributions are implementation-defined): splitmix64, and
// uniform doubles from its top 53 bits.
#include <cstdint>

#include "c3d/core/vec.h"

namespace c3d::grader {

class SeededRandom {
 public:
  explicit SeededRandom(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in the ball of this radius (rejection from the cube).
  Vec3 in_ball(double radius) {
    for (;;) {
      Vec3 v(2 * uniform() - 1, 2 * uniform() - 1, 2 * uniform() - 1);
      if (v.squaredNorm() <= 1) return radius * v;
    }
  }

 private:
  uint64_t state_;
};

}  // namespace c3d::grader
