#pragma once
// Picking: which object the pen's tip points at. Every pickable object has a
// pick proxy (closed forms for points, segments, discs, circles and spheres;
// polylines for ellipses and curves; triangulated parameter grids for
// surfaces and solids' faces) built once per evaluation, and a uniform grid
// over the proxies' boxes (inflated by the pick radius) finds the candidates
// of a tip position in one cell lookup.
//
// What is pickable, and where (docs/interaction.md "Picking"):
//   point, curvature centre, ...   the point
//   line                           its segment (through two points), else ±1 m about its point
//   plane                          the disc of radius kPlanePickRadius about its point
//   circle, sphere                 the circle line, the sphere's surface (closed forms)
//   ellipse, curve                 the curve (a polyline of 128 chords or more)
//   surface, solid                 the surface (32 x 32 grid), the solid's faces (12 x 12 each)
//   frame, curvatures              their three axes, kAxisPickLength long from the point
//   scalar, undefined, invisible   not pickable
// Order: points first, then curves (lines, circles, ellipses, curves, the
// axes of frames and curvatures), then surfaces (planes, spheres, surfaces,
// solids) - a point on a curve wins over the curve, a circle in a plane over
// the plane - then by distance, then by creation order (ties: the older
// object).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/construction.h"
#include "c3d/core/kind.h"
#include "c3d/core/vec.h"

namespace c3d::interaction {

/// Planes are pickable within this distance (metres) of their point.
inline constexpr double kPlanePickRadius = 0.5;
/// Length (metres) of the axes of frames and curvatures for picking.
inline constexpr double kAxisPickLength = 0.1;
/// Extent (metres either side of the point) of a line that is not a segment.
inline constexpr double kLinePickHalfLength = 1.0;

struct PickHit {
  int slot = -1;
  std::string id;
  Kind kind = Kind::Point;
  double distance = 0;  // metres from the tip to the object's proxy
};

/// Which objects may be picked.
struct PickFilter {
  KindSet kinds = KindSet::all();
  /// Objects of these layers are not pickable (a user's hidden layers).
  std::vector<int64_t> hidden_layers;
  /// If set, only these slots are pickable.
  std::optional<std::vector<int>> only_slots;
};

class PickIndex {
 public:
  /// radius: the pick radius (metres); cell: the grid's cell size (metres).
  explicit PickIndex(double radius = 0.025, double cell = 0.1);
  ~PickIndex();
  PickIndex(PickIndex&&) noexcept;
  PickIndex& operator=(PickIndex&&) noexcept;

  /// Brings the index up to date with `c`: objects created, deleted, moved
  /// (a new value), hidden or moved to another layer get new proxies; the
  /// others keep theirs. Cost: a comparison per live object, plus building
  /// the proxies of what changed. Returns the number of proxies rebuilt.
  std::size_t sync(const Construction& c);

  /// The nearest pickable object within the pick radius of q (order above).
  std::optional<PickHit> nearest(const Vec3& q, const PickFilter& filter = {}) const;
  /// Every pickable object within the pick radius of q, in the order above.
  std::vector<PickHit> within(const Vec3& q, const PickFilter& filter = {}) const;
  /// Distance from q to the proxy of the object in `slot` (nullopt if it has none).
  std::optional<double> distance(int slot, const Vec3& q) const;

  double radius() const { return radius_; }
  struct Stats {
    std::size_t objects = 0;   // objects with a proxy
    std::size_t cells = 0;     // occupied grid cells
    std::size_t large = 0;     // objects too large for the grid, tested on every query
    std::size_t rebuilt = 0;   // proxies built since construction
  };
  Stats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double radius_;
};

}  // namespace c3d::interaction
