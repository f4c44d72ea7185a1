#pragma once
// Axis-aligned bounding box.
#include <limits>

#include "c3d/core/vec.h"

namespace c3d {

struct BBox {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

  bool is_empty() const { return min.x() > max.x(); }
  void add(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void add(const BBox& b) {
    if (!b.is_empty()) {
      add(b.min);
      add(b.max);
    }
  }
  double diagonal() const { return is_empty() ? 0.0 : (max - min).norm(); }
};

}  // namespace c3d
