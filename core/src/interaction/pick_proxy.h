#pragma once
// Internal: the geometry that picking measures the pen's distance to, built
// once per evaluation of an object (see interaction/picking.h).
#include <cstdint>
#include <optional>
#include <vector>

#include "c3d/core/bbox.h"
#include "c3d/core/value.h"
#include "c3d/core/vec.h"

namespace c3d::interaction::detail {

/// A block of consecutive primitives with their common box.
struct Chunk {
  BBox box;
  uint32_t begin = 0, end = 0;
};

/// A rows x cols grid of surface points, triangulated cell by cell.
struct PointGrid {
  int rows = 0, cols = 0;
  std::vector<Vec3> points;  // row-major
  std::vector<Chunk> chunks;  // over cells (i * (cols - 1) + j)
  const Vec3& at(int i, int j) const { return points[static_cast<std::size_t>(i) * cols + j]; }
};

struct PickProxy {
  enum class Shape : uint8_t { Point, Segments, Disc, Circle, Sphere, Polyline, Grids };
  Shape shape = Shape::Point;
  /// Pick class: 0 points, 1 curves (lines, circles, curves, frames' axes),
  /// 2 surfaces (planes, spheres, surfaces, solids); lower classes win.
  int pick_class = 1;
  Vec3 center = Vec3::Zero(), normal = Vec3::UnitZ();
  double radius = 0;
  std::vector<Vec3> points;   // Segments: pairs; Polyline: vertices
  std::vector<Chunk> chunks;  // Polyline: over segments
  std::vector<PointGrid> grids;
  BBox box;  // of the proxy itself (not inflated)

  /// Squared distance from q; when the true squared distance exceeds
  /// `limit2`, any value above `limit2` may be returned (blocks are skipped).
  double squared_distance(const Vec3& q, double limit2) const;
};

/// The proxy of a value, or nullopt if the value is not pickable (scalars)
/// or its geometry cannot be sampled.
std::optional<PickProxy> make_proxy(const Value& v);

/// Whether two values are the same evaluation: equal numbers for closed-form
/// kinds, the same geometry object for curves, surfaces and solids.
bool same_value(const Value& a, const Value& b);

double squared_distance_to_box(const Vec3& q, const BBox& b);
double squared_distance_to_segment(const Vec3& q, const Vec3& a, const Vec3& b);
double squared_distance_to_triangle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace c3d::interaction::detail
