#pragma once
// The computed geometry of an object: one alternative per kind of
// construction.md's output table.
#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "c3d/core/curve_geometry.h"
#include "c3d/core/kind.h"
#include "c3d/core/solid_geometry.h"
#include "c3d/core/surface_geometry.h"
#include "c3d/core/vec.h"

namespace c3d {

struct PointValue {
  Vec3 point;
};

/// An infinite line; `segment` holds the two points of a line through two
/// points (printed as from/to). Parameter t of its curve is metres from
/// `point` along `direction`.
struct LineValue {
  Vec3 point, direction;  // direction: unit
  std::optional<std::pair<Vec3, Vec3>> segment;
};

struct PlaneValue {
  Vec3 point, normal;  // normal: unit
};

/// Parameter t is the angle (radians) from `x_axis`, counter-clockwise about
/// `normal`; the circle runs in that sense.
struct CircleValue {
  Vec3 center, normal, x_axis;  // units, x_axis ⟂ normal
  double radius;
};

/// Runs from the major vertex counter-clockwise about `normal`.
struct EllipseValue {
  Vec3 center, normal, major_direction;  // units
  double major_radius, minor_radius;
};

struct SphereValue {
  Vec3 center;
  double radius;
};

struct FrameValue {
  Vec3 origin, tangent, normal, binormal;
  double curvature, torsion;
};

struct CurvaturesValue {
  Vec3 point;
  double k1, k2;
  Vec3 dir1, dir2, normal;
  double gaussian, mean;
  std::string classification;
};

struct ScalarValue {
  double value;
};

struct CurveValue {
  CurvePtr curve;
};

struct SurfaceValue {
  SurfacePtr surface;
};

struct SolidValue {
  SolidPtr solid;
};

using Value = std::variant<PointValue, LineValue, PlaneValue, CircleValue, EllipseValue,
                           SphereValue, FrameValue, CurvaturesValue, ScalarValue, CurveValue,
                           SurfaceValue, SolidValue>;

Kind kind_of(const Value& v);

/// The curve of a line, circle, ellipse or curve value; null for other kinds.
CurvePtr as_curve(const Value& v);
/// The surface of a plane, sphere or surface value; null for other kinds
/// (a solid has several faces: see SolidGeometry).
SurfacePtr as_surface(const Value& v);

/// True when every number of the value is finite.
bool is_finite(const Value& v);

}  // namespace c3d
