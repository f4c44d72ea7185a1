#include "c3d/core/value.h"

#include <cmath>

#include "c3d/core/value_fields.h"

#include "geometry/analytic_curves.h"
#include "geometry/analytic_surfaces.h"

namespace c3d {

Kind kind_of(const Value& v) {
  return std::visit(
      [](const auto& x) -> Kind {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, PointValue>) return Kind::Point;
        else if constexpr (std::is_same_v<T, LineValue>) return Kind::Line;
        else if constexpr (std::is_same_v<T, PlaneValue>) return Kind::Plane;
        else if constexpr (std::is_same_v<T, CircleValue>) return Kind::Circle;
        else if constexpr (std::is_same_v<T, EllipseValue>) return Kind::Ellipse;
        else if constexpr (std::is_same_v<T, SphereValue>) return Kind::Sphere;
        else if constexpr (std::is_same_v<T, FrameValue>) return Kind::Frame;
        else if constexpr (std::is_same_v<T, CurvaturesValue>) return Kind::Curvatures;
        else if constexpr (std::is_same_v<T, ScalarValue>) return Kind::Scalar;
        else if constexpr (std::is_same_v<T, CurveValue>) return Kind::Curve;
        else if constexpr (std::is_same_v<T, SurfaceValue>) return Kind::Surface;
        else return Kind::Solid;
      },
      v);
}

CurvePtr as_curve(const Value& v) {
  if (auto* l = std::get_if<LineValue>(&v)) return std::make_shared<LineCurve>(*l);
  if (auto* c = std::get_if<CircleValue>(&v)) return std::make_shared<CircleCurve>(*c);
  if (auto* e = std::get_if<EllipseValue>(&v)) return std::make_shared<EllipseCurve>(*e);
  if (auto* c = std::get_if<CurveValue>(&v)) return c->curve;
  return nullptr;
}

SurfacePtr as_surface(const Value& v) {
  if (auto* p = std::get_if<PlaneValue>(&v)) return std::make_shared<PlaneSurface>(*p);
  if (auto* s = std::get_if<SphereValue>(&v)) return std::make_shared<SphereSurface>(*s);
  if (auto* s = std::get_if<SurfaceValue>(&v)) return s->surface;
  return nullptr;
}

bool is_finite(const Value& v) {
  return std::visit(
      [](const auto& x) -> bool {
        using T = std::decay_t<decltype(x)>;
        if constexpr (is_plain_value_v<T>) {
          bool finite = true;
          for_each_field(x, [&](const auto&, const auto& m) {
            using M = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<M, Vec3>) finite &= m.allFinite();
            else if constexpr (std::is_same_v<M, double>) finite &= std::isfinite(m);
            else if constexpr (std::is_same_v<M, Segment>)
              finite &= !m || (m->first.allFinite() && m->second.allFinite());
          });
          return finite;
        } else {
          return true;  // curves, surfaces, solids check themselves when built
        }
      },
      v);
}

}  // namespace c3d
