#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>


#include "c3d/core/errors.h"
#include "c3d/sim/render/construction_scene.h"

namespace c3d::sim::render {

namespace {

void add_value(BBox& box, const Value& v) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, PointValue>) box.add(x.point);
        else if constexpr (std::is_same_v<T, LineValue>) {
          if (x.segment) {
            box.add(x.segment->first);
            box.add(x.segment->second);
          } else {
            box.add(x.point);
          }
        } else if constexpr (std::is_same_v<T, PlaneValue>) box.add(x.point);
        else if constexpr (std::is_same_v<T, CircleValue>) {
          box.add(x.center - Vec3::Constant(x.radius));
          box.add(x.center + Vec3::Constant(x.radius));
        } else if constexpr (std::is_same_v<T, EllipseValue>) {
          box.add(x.center - Vec3::Constant(x.major_radius));
          box.add(x.center + Vec3::Constant(x.major_radius));
        } else if constexpr (std::is_same_v<T, SphereValue>) {
          box.add(x.center - Vec3::Constant(x.radius));
          box.add(x.center + Vec3::Constant(x.radius));
        } else if constexpr (std::is_same_v<T, FrameValue>) box.add(x.origin);
        else if constexpr (std::is_same_v<T, CurvaturesValue>) box.add(x.point);
        else if constexpr (std::is_same_v<T, CurveValue>) {
          if (x.curve && !x.curve->is_unbounded()) box.add(x.curve->cached_bbox());
        } else if constexpr (std::is_same_v<T, SurfaceValue>) {
          if (x.surface && !x.surface->is_unbounded()) box.add(x.surface->cached_bbox());
        } else if constexpr (std::is_same_v<T, SolidValue>) {
          if (x.solid) box.add(x.solid->bbox());
        }
      },
      v);
}

/// The box of every object, or of those in `only`.
BBox bounds_of(const Construction& construction, const std::set<std::string, std::less<>>* only) {
  BBox box;
  for (const ObjectView& o : construction.objects()) {
    if (!o.evaluation.defined() || !o.definition.attributes.visible) continue;
    if (only && !only->count(o.definition.id)) continue;
    if (!is_finite(*o.evaluation.value)) continue;
    BBox b;
    try {
      add_value(b, *o.evaluation.value);
    } catch (const Error&) {
      continue;  // an object whose extent cannot be computed does not frame the view
    }
    if (!b.is_empty() && b.min.allFinite() && b.max.allFinite()) box.add(b);
  }
  return box;
}

}  // namespace

BBox construction_bounds(const Construction& construction) { return bounds_of(construction, nullptr); }

BBox construction_bounds(const Construction& construction, const std::vector<std::string>& ids) {
  const std::set<std::string, std::less<>> wanted(ids.begin(), ids.end());
  return bounds_of(construction, &wanted);
}

DisplayOptions display_options_for(const BBox& box, DisplayOptions o) {
  if (box.is_empty()) return o;
  o.size_scale = std::clamp(box.diagonal() / 0.5, 0.15, 50.0);
  double extent = 0;
  for (int i = 0; i < 2; ++i) extent = std::max({extent, std::abs(box.min[i]), std::abs(box.max[i])});
  // A round extent of 1, 2 or 5 times a power of ten, ten cells either side at most.
  const double e = std::max(extent * 1.1, 0.1);
  const double p = std::pow(10.0, std::floor(std::log10(e)));
  const double m = e / p <= 1 ? 1 : e / p <= 2 ? 2 : e / p <= 5 ? 5 : 10;
  o.grid_extent = m * p;
  o.grid_step = o.grid_extent / 10;
  return o;
}

Camera frame_bounds(const BBox& box_in, const Intrinsics& intrinsics, double azimuth, double elevation) {
  BBox box = box_in;
  if (box.is_empty()) {
    box.add(Vec3(-0.5, -0.5, -0.5));
    box.add(Vec3(0.5, 0.5, 0.5));
  }
  const Vec3 center = 0.5 * (box.min + box.max);
  const double radius = std::max(0.5 * box.diagonal(), 0.05);
  const double fov_v = 2 * std::atan(0.5 * intrinsics.height / intrinsics.fy);
  const double fov_h = 2 * std::atan(0.5 * intrinsics.width / intrinsics.fx);
  const double half = 0.5 * std::min(fov_v, fov_h);
  const double distance = 1.08 * radius / std::sin(half);
  const double az = azimuth * std::numbers::pi / 180, el = elevation * std::numbers::pi / 180;
  const Vec3 dir(std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), std::sin(el));
  Camera cam = Camera::look_at(center + distance * dir, center, Vec3(0, 0, 1), intrinsics);
  cam.near_clip = std::max(1e-3, 0.02 * distance);
  cam.far_clip = 10 * (distance + radius) + 10;
  return cam;
}

Camera frame_construction(const Construction& construction, const Intrinsics& intrinsics,
                          double azimuth, double elevation) {
  return frame_bounds(construction_bounds(construction), intrinsics, azimuth, elevation);
}

}  // namespace c3d::sim::render
