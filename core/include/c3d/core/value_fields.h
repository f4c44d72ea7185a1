#pragma once
// The fields of each plain value kind (point, line, plane, circle, ellipse,
// sphere, frame, curvatures, scalar), listed once. `c3d eval`'s output, the
// state hash, the snapshot codec, the finiteness check and the grader's field
// comparisons all walk this table, so a field is added in one place.
//
// A field is a Vec3, a double, a std::string or, for the line through two
// points, the optional pair of those points (printed as "from" and "to").
// Order: construction.md's output order, which is also the declaration order.
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "c3d/core/value.h"

namespace c3d {

/// One field of a value type V: its printed name (for the segment: "from"),
/// its member, whether it is a unit vector (a direction: compared by angle),
/// and whether `c3d eval` prints it (the circle's x_axis, where its parameter
/// starts, is kept but not printed).
template <class V, class M>
struct ValueField {
  const char* name;
  M V::*member;
  bool unit = false;
  bool printed = true;
};

template <class V, class M>
constexpr ValueField<V, M> value_field(const char* name, M V::*member) {
  return {name, member};
}
template <class V>
constexpr ValueField<V, Vec3> direction_field(const char* name, Vec3 V::*member) {
  return {name, member, true};
}

/// The table: value_fields<V>() is a tuple of ValueFields, in order.
template <class V>
constexpr auto value_fields();

template <>
constexpr auto value_fields<PointValue>() {
  return std::tuple{value_field("point", &PointValue::point)};
}
template <>
constexpr auto value_fields<LineValue>() {
  return std::tuple{value_field("point", &LineValue::point),
                    direction_field("direction", &LineValue::direction),
                    value_field("from", &LineValue::segment)};
}
template <>
constexpr auto value_fields<PlaneValue>() {
  return std::tuple{value_field("point", &PlaneValue::point), direction_field("normal", &PlaneValue::normal)};
}
template <>
constexpr auto value_fields<CircleValue>() {
  return std::tuple{value_field("center", &CircleValue::center), direction_field("normal", &CircleValue::normal),
                    ValueField<CircleValue, Vec3>{"x_axis", &CircleValue::x_axis, true, false},
                    value_field("radius", &CircleValue::radius)};
}
template <>
constexpr auto value_fields<EllipseValue>() {
  return std::tuple{value_field("center", &EllipseValue::center), direction_field("normal", &EllipseValue::normal),
                    direction_field("major_direction", &EllipseValue::major_direction),
                    value_field("major_radius", &EllipseValue::major_radius),
                    value_field("minor_radius", &EllipseValue::minor_radius)};
}
template <>
constexpr auto value_fields<SphereValue>() {
  return std::tuple{value_field("center", &SphereValue::center), value_field("radius", &SphereValue::radius)};
}
template <>
constexpr auto value_fields<FrameValue>() {
  return std::tuple{value_field("origin", &FrameValue::origin), direction_field("tangent", &FrameValue::tangent),
                    direction_field("normal", &FrameValue::normal), direction_field("binormal", &FrameValue::binormal),
                    value_field("curvature", &FrameValue::curvature),
                    value_field("torsion", &FrameValue::torsion)};
}
template <>
constexpr auto value_fields<CurvaturesValue>() {
  return std::tuple{value_field("point", &CurvaturesValue::point), value_field("k1", &CurvaturesValue::k1),
                    value_field("k2", &CurvaturesValue::k2), direction_field("dir1", &CurvaturesValue::dir1),
                    direction_field("dir2", &CurvaturesValue::dir2), direction_field("normal", &CurvaturesValue::normal),
                    value_field("gaussian", &CurvaturesValue::gaussian),
                    value_field("mean", &CurvaturesValue::mean),
                    value_field("class", &CurvaturesValue::classification)};
}
template <>
constexpr auto value_fields<ScalarValue>() {
  return std::tuple{value_field("value", &ScalarValue::value)};
}

/// True for the value types of the table (their geometry is these numbers);
/// curves, surfaces and solids are objects of their own.
template <class V>
inline constexpr bool is_plain_value_v =
    !std::is_same_v<V, CurveValue> && !std::is_same_v<V, SurfaceValue> && !std::is_same_v<V, SolidValue>;

/// Calls f(field, member) for each field of `x` in order; `x` may be const
/// (reading) or not (decoding). `field` is the ValueField (name, printed).
template <class V, class F>
void for_each_field(V& x, F&& f) {
  std::apply([&](const auto&... field) { (f(field, x.*(field.member)), ...); },
             value_fields<std::remove_const_t<V>>());
}

/// The line's optional segment is the only optional field: its two points
/// are printed as "from" and "to".
using Segment = std::optional<std::pair<Vec3, Vec3>>;

/// The fields `c3d eval` prints for an object of `kind` (its bbox aside), in
/// order; a line's "from" and "to" only when it runs through two points, so
/// they are left out here.
std::vector<std::string> printed_field_names(Kind kind);

/// True when `name` is a printed unit-vector field of `kind` ("normal").
bool is_direction_field(Kind kind, std::string_view name);

}  // namespace c3d
