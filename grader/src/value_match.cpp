#include "c3d/grader/value_match.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "c3d/core/errors.h"
#include "c3d/core/scene_writer.h"
#include "c3d/core/value_fields.h"

namespace c3d::grader {

namespace {

/// Accumulates per-field errors; the worst relative to its tolerance wins.
class FieldErrors {
 public:
  explicit FieldErrors(const Tolerance& tol) : tol_(tol) {}

  /// `error` = |a - b|, `size` = |b| (the reference's magnitude).
  void add(const std::string& field, double error, double size) {
    const double allowed = std::max(tol_.absolute, tol_.relative * std::abs(size));
    double score = allowed > 0 ? error / allowed : (error == 0 ? 0 : HUGE_VAL);
    if (!std::isfinite(error)) score = HUGE_VAL;
    if (first_ || score > result_.score) {
      result_.score = score;
      result_.error = error;
      result_.worst_field = field;
      first_ = false;
    }
  }
  void scalar(const std::string& f, double a, double b) { add(f, std::abs(a - b), b); }
  void vector(const std::string& f, const Vec3& a, const Vec3& b) { add(f, (a - b).norm(), b.norm()); }
  /// Unit vectors up to sign.
  void direction(const std::string& f, const Vec3& a, const Vec3& b) {
    add(f, std::min((a - b).norm(), (a + b).norm()), 1.0);
  }
  void flag(const std::string& f, bool equal) { add(f, equal ? 0.0 : HUGE_VAL, 0.0); }

  /// The worst score so far (0 before any field).
  double score() const { return first_ ? 0 : result_.score; }

  MatchResult finish() {
    if (first_) result_.score = 0, result_.error = 0;
    result_.matches = result_.score <= 1.0;
    return result_;
  }

 private:
  Tolerance tol_;
  MatchResult result_;
  bool first_ = true;
};

double distance_to_line(const Vec3& p, const LineValue& l) {
  const Vec3 d = p - l.point;
  return (d - d.dot(l.direction) * l.direction).norm();
}

/// Largest distance from samples of `a` to the curve `b` (one way).
double curve_one_way(const CurveGeometry& a, const CurveGeometry& b) {
  constexpr int kSamples = 16;
  const double t0 = a.first_parameter(), t1 = a.last_parameter();
  double worst = 0;
  for (int i = 0; i <= kSamples; ++i) {
    const Vec3 p = a.point(t0 + (t1 - t0) * i / kSamples);
    worst = std::max(worst, (b.nearest_point(p) - p).norm());
  }
  return worst;
}

double surface_one_way(const SurfaceGeometry& a, const SurfaceGeometry& b) {
  constexpr int kSamples = 4;  // 5 x 5 points: nearest-point searches dominate the grading of sweeps
  const ParameterBounds r = a.bounds();
  double worst = 0;
  for (int i = 0; i <= kSamples; ++i)
    for (int j = 0; j <= kSamples; ++j) {
      const Vec3 p = a.point(r.u0 + (r.u1 - r.u0) * i / kSamples, r.v0 + (r.v1 - r.v0) * j / kSamples);
      const Vec2 uv = b.nearest_uv(p);
      worst = std::max(worst, (b.point(uv.x(), uv.y()) - p).norm());
    }
  return worst;
}

void compare_curvatures(FieldErrors& e, const CurvaturesValue& s, CurvaturesValue r) {
  // A surface parametrized the other way round has the opposite normal: its
  // principal curvatures are the negatives, in swapped order.
  if (s.normal.dot(r.normal) < 0) {
    std::swap(r.k1, r.k2);
    r.k1 = -r.k1;
    r.k2 = -r.k2;
    std::swap(r.dir1, r.dir2);
    r.mean = -r.mean;
    r.normal = -r.normal;
  }
  e.vector("point", s.point, r.point);
  e.scalar("k1", s.k1, r.k1);
  e.scalar("k2", s.k2, r.k2);
  // Principal directions are undetermined at an umbilic.
  if (r.classification != "umbilic" && r.classification != "planar") {
    e.direction("dir1", s.dir1, r.dir1);
    e.direction("dir2", s.dir2, r.dir2);
  }
  e.direction("normal", s.normal, r.normal);
  e.scalar("gaussian", s.gaussian, r.gaussian);
  e.scalar("mean", s.mean, r.mean);
  e.flag("class", s.classification == r.classification);
}

}  // namespace

MatchResult match_values(const Value& student, const Value& reference, const Tolerance& tol) {
  if (kind_of(student) != kind_of(reference)) {
    MatchResult m;
    m.mismatch = "a " + std::string(kind_name(kind_of(student))) + ", not a " +
                 std::string(kind_name(kind_of(reference)));
    return m;
  }
  FieldErrors e(tol);
  try {
    std::visit(
        [&](const auto& r) {
          using T = std::decay_t<decltype(r)>;
          const T& s = std::get<T>(student);
          if constexpr (std::is_same_v<T, PointValue>) {
            e.vector("point", s.point, r.point);
          } else if constexpr (std::is_same_v<T, LineValue>) {
            // A line is a point set: any of its points may be its "point".
            e.direction("direction", s.direction, r.direction);
            e.add("point", distance_to_line(s.point, r), r.point.norm());
          } else if constexpr (std::is_same_v<T, PlaneValue>) {
            e.direction("normal", s.normal, r.normal);
            e.add("point", std::abs((s.point - r.point).dot(r.normal)), r.point.norm());
          } else if constexpr (std::is_same_v<T, CircleValue>) {
            e.vector("center", s.center, r.center);
            e.direction("normal", s.normal, r.normal);
            e.scalar("radius", s.radius, r.radius);
          } else if constexpr (std::is_same_v<T, EllipseValue>) {
            e.vector("center", s.center, r.center);
            e.direction("normal", s.normal, r.normal);
            e.direction("major_direction", s.major_direction, r.major_direction);
            e.scalar("major_radius", s.major_radius, r.major_radius);
            e.scalar("minor_radius", s.minor_radius, r.minor_radius);
          } else if constexpr (std::is_same_v<T, SphereValue>) {
            e.vector("center", s.center, r.center);
            e.scalar("radius", s.radius, r.radius);
          } else if constexpr (std::is_same_v<T, FrameValue>) {
            e.vector("origin", s.origin, r.origin);
            e.direction("tangent", s.tangent, r.tangent);
            e.direction("normal", s.normal, r.normal);
            e.direction("binormal", s.binormal, r.binormal);
            e.scalar("curvature", s.curvature, r.curvature);
            e.scalar("torsion", s.torsion, r.torsion);
          } else if constexpr (std::is_same_v<T, CurvaturesValue>) {
            compare_curvatures(e, s, r);
          } else if constexpr (std::is_same_v<T, ScalarValue>) {
            e.scalar("value", s.value, r.value);
          } else if constexpr (std::is_same_v<T, CurveValue>) {
            const auto& a = *s.curve;
            const auto& b = *r.curve;
            e.scalar("length", a.cached_length(), b.cached_length());
            const Vec3 as = a.point(a.first_parameter()), ae = a.point(a.last_parameter());
            const Vec3 bs = b.point(b.first_parameter()), be = b.point(b.last_parameter());
            // A curve run backwards is the same curve.
            const bool reversed = (as - be).norm() + (ae - bs).norm() < (as - bs).norm() + (ae - be).norm();
            e.vector("start", reversed ? ae : as, bs);
            e.vector("end", reversed ? as : ae, be);
            e.flag("closed", a.is_closed() == b.is_closed());
            // The shape costs nearest-point searches: only when the rest matches.
            if (e.score() <= 1.0) e.add("shape", std::max(curve_one_way(b, a), curve_one_way(a, b)), b.cached_bbox().diagonal());
          } else if constexpr (std::is_same_v<T, SurfaceValue>) {
            const auto& a = *s.surface;
            const auto& b = *r.surface;
            e.scalar("area", a.cached_area(), b.cached_area());
            if (e.score() <= 1.0) e.add("shape", std::max(surface_one_way(b, a), surface_one_way(a, b)), b.cached_bbox().diagonal());
          } else if constexpr (std::is_same_v<T, SolidValue>) {
            e.scalar("volume", s.solid->volume(), r.solid->volume());
            e.scalar("area", s.solid->area(), r.solid->area());
            e.vector("bbox.min", s.solid->bbox().min, r.solid->bbox().min);
            e.vector("bbox.max", s.solid->bbox().max, r.solid->bbox().max);
          }
        },
        reference);
  } catch (const Error& err) {  // a length or area that cannot be computed
    MatchResult m;
    m.mismatch = err.what();
    return m;
  }
  return e.finish();
}

MatchResult match_fields(const Value& student, Kind kind, const nlohmann::json& fields,
                         const Tolerance& tol) {
  if (kind_of(student) != kind) {
    MatchResult m;
    m.mismatch = "a " + std::string(kind_name(kind_of(student))) + ", not a " + std::string(kind_name(kind));
    return m;
  }
  // The student's printed fields are read off the same output as `c3d eval`.
  nlohmann::ordered_json printed = nlohmann::ordered_json::object();
  try {
    value_to_json(student, printed);
  } catch (const Error& err) {
    MatchResult m;
    m.mismatch = err.what();
    return m;
  }
  FieldErrors e(tol);
  auto to_vec = [](const auto& j) { return Vec3(j[0].template get<double>(), j[1].template get<double>(), j[2].template get<double>()); };
  auto is_vec = [](const auto& j) {
    return j.is_array() && j.size() == 3 && j[0].is_number() && j[1].is_number() && j[2].is_number();
  };
  for (const auto& [field, want] : fields.items()) {
    auto it = printed.find(field);
    if (it == printed.end()) throw ExerciseError("fields: a " + std::string(kind_name(kind)) + " has no field '" + field + "'");
    const auto& got = *it;
    if (want.is_number()) {
      if (!got.is_number()) throw ExerciseError("fields." + field + ": not a number field");
      e.scalar(field, got.get<double>(), want.get<double>());
    } else if (is_vec(want)) {
      if (!is_vec(got)) throw ExerciseError("fields." + field + ": not a vector field");
      const Vec3 a = to_vec(got), b = to_vec(want);
      const bool dir = is_direction_field(kind, field);
      if (kind == Kind::Line && field == "point")
        e.add(field, distance_to_line(b, std::get<LineValue>(student)), b.norm());
      else if (kind == Kind::Plane && field == "point") {
        const auto& pl = std::get<PlaneValue>(student);
        e.add(field, std::abs((b - pl.point).dot(pl.normal)), b.norm());
      } else if (dir) e.direction(field, a, b.normalized());
      else e.vector(field, a, b);
    } else if (want.is_boolean() || want.is_string()) {
      e.flag(field, got == want);
    } else {
      throw ExerciseError("fields." + field + ": expected a number, [x, y, z], a bool or a string");
    }
  }
  return e.finish();
}

}  // namespace c3d::grader
