#include "c3d/core/value_fields.h"

namespace c3d {

namespace {

template <class V>
struct TypeTag {
  using type = V;
};

/// f(TypeTag<V>{}) for the value type of a plain kind; false for the others.
template <class F>
bool with_plain_type(Kind kind, F&& f) {
  switch (kind) {
    case Kind::Point: f(TypeTag<PointValue>{}); return true;
    case Kind::Line: f(TypeTag<LineValue>{}); return true;
    case Kind::Plane: f(TypeTag<PlaneValue>{}); return true;
    case Kind::Circle: f(TypeTag<CircleValue>{}); return true;
    case Kind::Ellipse: f(TypeTag<EllipseValue>{}); return true;
    case Kind::Sphere: f(TypeTag<SphereValue>{}); return true;
    case Kind::Frame: f(TypeTag<FrameValue>{}); return true;
    case Kind::Curvatures: f(TypeTag<CurvaturesValue>{}); return true;
    case Kind::Scalar: f(TypeTag<ScalarValue>{}); return true;
    case Kind::Curve:
    case Kind::Surface:
    case Kind::Solid: return false;
  }
  return false;
}

/// f(field) for every printed field of a plain kind but the line's segment.
template <class F>
void for_each_printed(Kind kind, F&& f) {
  with_plain_type(kind, [&](auto tag) {
    const typename decltype(tag)::type probe{};
    for_each_field(probe, [&](const auto& field, const auto& m) {
      if (field.printed && !std::is_same_v<std::decay_t<decltype(m)>, Segment>) f(field);
    });
  });
}

}  // namespace

std::vector<std::string> printed_field_names(Kind kind) {
  // What value_to_json measures of a geometry object (a test holds the two
  // together).
  if (kind == Kind::Curve) return {"length", "start", "end", "closed"};
  if (kind == Kind::Surface) return {"area"};
  if (kind == Kind::Solid) return {"volume", "area"};
  std::vector<std::string> out;
  for_each_printed(kind, [&](const auto& field) { out.push_back(field.name); });
  return out;
}

bool is_direction_field(Kind kind, std::string_view name) {
  bool unit = false;
  for_each_printed(kind, [&](const auto& field) { unit |= field.unit && name == field.name; });
  return unit;
}

}  // namespace c3d
