#pragma once
// Back and forth in closed form, written independently of AnimationRun (the
// tests compare the layer's sets with it): the distance run from `start`,
// reflected into [a, b].
#include <cmath>

namespace c3d::anim_test {

inline double folded(double a, double b, double start, double speed, double dt) {
  const double L = b - a;
  double d = start - a + speed * dt;
  d -= 2 * L * std::floor(d / (2 * L));
  return d <= L ? a + d : b - (d - L);
}

}  // namespace c3d::anim_test
