#include "c3d/grader/place_by_eye.h"

#include <cmath>

#include "c3d/core/errors.h"

namespace c3d::grader {

namespace {

using nlohmann::json;

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

/// Some unit vector orthogonal to n.
Vec3 orthogonal(const Vec3& n) {
  const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return n.cross(a).normalized();
}

class Builder {
 public:
  explicit Builder(std::string id) : id_(std::move(id)) {}
  std::string point(const Vec3& p) {
    const std::string pid = id_ + "_" + std::to_string(++count_);
    out_.push_back({{"op", "point"}, {"id", pid}, {"at", vec(p)}});
    return pid;
  }
  void add(json c) { out_.push_back(std::move(c)); }
  const std::string& id() const { return id_; }
  std::vector<json> take() { return std::move(out_); }

 private:
  std::string id_;
  int count_ = 0;
  std::vector<json> out_;
};

void circle_through(Builder& b, const Vec3& center, const Vec3& normal, double radius, const std::string& id) {
  const Vec3 u = orthogonal(normal), v = normal.cross(u);
  json through = json::array();
  for (double a : {0.0, 2.0943951023931953, 4.1887902047863905})
    through.push_back(b.point(center + radius * (std::cos(a) * u + std::sin(a) * v)));
  b.add({{"op", "circle"}, {"id", id}, {"through", through}});
}

void frame_on_helix(Builder& b, const FrameValue& f) {
  const double k = f.curvature, tau = f.torsion;
  const std::string curve = b.id() + "_curve", on = b.id() + "_at";
  if (std::abs(tau) < 1e-12) {
    circle_through(b, f.origin + f.normal / k, f.binormal, 1 / k, curve);
  } else {
    // x(s) = (r cos s, r sin s, c s) about e3 has curvature r/(r^2+c^2) and
    // torsion c/(r^2+c^2); at s = 0 its normal points to the axis and
    // e3 = (r b + c t) / sqrt(r^2 + c^2).
    const double d = k * k + tau * tau, r = k / d, c = tau / d;
    const Vec3 e3 = (r * f.binormal + c * f.tangent).normalized();
    const Vec3 a = f.origin + r * f.normal;
    const std::string a0 = b.point(a), a1 = b.point(a + e3), q = b.point(f.origin);
    b.add({{"op", "line"}, {"id", b.id() + "_axis"}, {"through", json::array({a0, a1})}});
    b.add({{"op", "helix"}, {"id", curve}, {"axis", b.id() + "_axis"}, {"point", q}, {"parameter", c}, {"angle", 360}});
  }
  b.add({{"op", "point_on"}, {"id", on}, {"object", curve}, {"near", vec(f.origin)}});
  b.add({{"op", "frenet_frame"}, {"id", b.id()}, {"curve", curve}, {"point", on}});
}

void curvatures_on_patch(Builder& b, const CurvaturesValue& k) {
  constexpr double h = 0.2;
  Vec3 d1 = k.dir1, d2 = k.dir2;
  if (d1.cross(d2).dot(k.normal) < 0) d2 = -d2;  // x_u x x_v along the normal
  const double a = k.k1 / 2, c = k.k2 / 2;
  const double xs[3] = {-h, 0, h};
  const double za[3] = {a * h * h, -a * h * h, a * h * h}, zc[3] = {c * h * h, -c * h * h, c * h * h};
  json grid = json::array();
  for (int i = 0; i < 3; ++i) {
    json row = json::array();
    for (int j = 0; j < 3; ++j) row.push_back(b.point(k.point + xs[i] * d1 + xs[j] * d2 + (za[i] + zc[j]) * k.normal));
    grid.push_back(row);
  }
  const std::string surface = b.id() + "_patch", on = b.id() + "_at";
  b.add({{"op", "nurbs_surface"}, {"id", surface}, {"control", grid}, {"degree_u", 2}, {"degree_v", 2}});
  b.add({{"op", "point_on"}, {"id", on}, {"object", surface}, {"near", vec(k.point)}});
  b.add({{"op", "principal_curvatures"}, {"id", b.id()}, {"surface", surface}, {"point", on}});
}

}  // namespace

std::vector<json> commands_placing(const Value& value, const std::string& id) {
  Builder b(id);
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, PointValue>) {
          b.add({{"op", "point"}, {"id", id}, {"at", vec(x.point)}});
        } else if constexpr (std::is_same_v<T, LineValue>) {
          const std::string p = b.point(x.point), q = b.point(x.point + x.direction);
          b.add({{"op", "line"}, {"id", id}, {"through", json::array({p, q})}});
        } else if constexpr (std::is_same_v<T, PlaneValue>) {
          const Vec3 u = orthogonal(x.normal), v = x.normal.cross(u);
          const std::string p = b.point(x.point), q = b.point(x.point + u), r = b.point(x.point + v);
          b.add({{"op", "plane"}, {"id", id}, {"through", json::array({p, q, r})}});
        } else if constexpr (std::is_same_v<T, CircleValue>) {
          circle_through(b, x.center, x.normal, x.radius, id);
        } else if constexpr (std::is_same_v<T, EllipseValue>) {
          const std::string c = b.point(x.center), m = b.point(x.center + x.major_radius * x.major_direction),
                            n = b.point(x.center + x.minor_radius * x.normal.cross(x.major_direction));
          b.add({{"op", "ellipse"}, {"id", id}, {"center", c}, {"major", m}, {"minor", n}});
        } else if constexpr (std::is_same_v<T, SphereValue>) {
          const std::string c = b.point(x.center);
          b.add({{"op", "sphere"}, {"id", id}, {"center", c}, {"radius", x.radius}});
        } else if constexpr (std::is_same_v<T, FrameValue>) {
          frame_on_helix(b, x);
        } else if constexpr (std::is_same_v<T, CurvaturesValue>) {
          curvatures_on_patch(b, x);
        } else if constexpr (std::is_same_v<T, ScalarValue>) {
          if (!(x.value > 0)) throw Error("a scalar of " + std::to_string(x.value) + " cannot be placed by eye as a distance");
          const std::string p = b.point(Vec3::Zero()), q = b.point(Vec3(x.value, 0, 0));
          b.add({{"op", "distance"}, {"id", id}, {"of", json::array({p, q})}});
        } else if constexpr (std::is_same_v<T, CurveValue>) {
          constexpr int kPoints = 61;
          const auto& c = *x.curve;
          json through = json::array();
          for (int i = 0; i < kPoints; ++i)
            through.push_back(b.point(c.point(c.first_parameter() + (c.last_parameter() - c.first_parameter()) * i / (kPoints - 1))));
          b.add({{"op", "interpolate"}, {"id", id}, {"through", through}});
        } else if constexpr (std::is_same_v<T, SurfaceValue>) {
          constexpr int kPoints = 25;
          const auto& s = *x.surface;
          const ParameterBounds r = s.bounds();
          json grid = json::array();
          for (int i = 0; i < kPoints; ++i) {
            json row = json::array();
            for (int j = 0; j < kPoints; ++j)
              row.push_back(b.point(s.point(r.u0 + (r.u1 - r.u0) * i / (kPoints - 1), r.v0 + (r.v1 - r.v0) * j / (kPoints - 1))));
            grid.push_back(row);
          }
          b.add({{"op", "interpolate_surface"}, {"id", id}, {"through", grid}});
        } else {
          throw Error("a " + std::string(kind_name(kind_of(value))) + " cannot be placed by eye");
        }
      },
      value);
  return b.take();
}

}  // namespace c3d::grader
