// `intersect`: the index-th part of the intersection of two objects. Closed
// forms for lines, planes and spheres, a curve's own jets against a plane;
// otherwise OpenCASCADE finds the parts
// (section edges or points) and each is evaluated exactly on the two objects.
// Once created, the object follows its branch: the part nearest to where it
// was, never the index-th of a new ordering.
#include <algorithm>
#include <cmath>

#include <BRepAlgoAPI_Section.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRep_Tool.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>

#include "c3d/core/build_inputs.h"
#include "geometry/intersection_curve.h"
#include "geometry/occt_convert.h"
#include "geometry/sweep_surfaces.h"
#include "ops/analytic_intersections.h"
#include "ops/curve_plane_intersection.h"
#include "ops/field_specs.h"
#include "ops/geometry_checks.h"
#include "ops/intersection_parts.h"
#include "ops/register_ops.h"
#include "ops/value_shape.h"

namespace c3d::ops {

namespace {

/// A point that stands for a part, for ordering and branch following.
Vec3 representative(const Value& v) {
  if (auto* p = std::get_if<PointValue>(&v)) return p->point;
  if (auto* l = std::get_if<LineValue>(&v)) return l->point;
  if (auto* c = std::get_if<CircleValue>(&v)) return c->center;
  const CurvePtr c = as_curve(v);
  return to_vec3(c->to_occt()->Value(0.5 * (c->first_parameter() + c->last_parameter())));
}

/// How far a part is from a remembered representative point.
double distance_to(const Value& part, const Vec3& q) {
  if (auto* p = std::get_if<PointValue>(&part)) return (p->point - q).norm();
  if (auto* c = std::get_if<CircleValue>(&part)) return (c->center - q).norm();
  const CurvePtr c = as_curve(part);
  return (c->nearest_point(q) - q).norm();
}

/// Documented order: lexicographic in the representative's (x, y, z), each
/// rounded to 1e-9 m so that rounding noise cannot swap two parts.
void sort_parts(std::vector<Value>& parts) {
  auto key = [](const Value& v) {
    const Vec3 r = representative(v);
    return std::array<double, 3>{std::round(r.x() * 1e9), std::round(r.y() * 1e9),
                                 std::round(r.z() * 1e9)};
  };
  std::stable_sort(parts.begin(), parts.end(),
                   [&](const Value& a, const Value& b) { return key(a) < key(b); });
}

struct FaceSurface {
  TopoDS_Face face;
  SurfacePtr surface;
};

/// The faces of a surface-like value's shape with their exact surfaces.
std::vector<FaceSurface> faces_of(const Value& v, const TopoDS_Shape& shape) {
  std::vector<FaceSurface> out;
  std::vector<SurfacePtr> surfaces;
  if (auto* s = std::get_if<SolidValue>(&v)) surfaces = s->solid->faces();
  else if (auto* sv = std::get_if<SurfaceValue>(&v)) {
    if (auto* patched = dynamic_cast<const PatchedSurface*>(sv->surface.get()))
      surfaces = patched->patches();
    else
      surfaces = {sv->surface};
  } else {
    surfaces = {as_surface(v)};
  }
  std::size_t i = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next(), ++i)
    out.push_back({TopoDS::Face(ex.Current()), surfaces.at(std::min(i, surfaces.size() - 1))});
  return out;
}

SurfacePtr surface_of_face(const std::vector<FaceSurface>& faces, const TopoDS_Face& f) {
  for (const auto& fs : faces)
    if (fs.face.IsSame(f)) return fs.surface;
  return nullptr;
}

std::vector<Value> intersect_surfaces(const Value& a, const Value& b) {
  const TopoDS_Shape sa = shape_of(a), sb = shape_of(b);
  BRepAlgoAPI_Section section(sa, sb, false);
  section.Approximation(true);
  section.ComputePCurveOn1(false);
  section.Build();
  if (!section.IsDone()) throw Undefined("OpenCASCADE could not intersect the two surfaces");
  const auto fa = faces_of(a, sa), fb = faces_of(b, sb);
  std::vector<Value> parts;
  for (TopExp_Explorer ex(section.Shape(), TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
    TopoDS_Shape f1, f2;
    if (!section.HasAncestorFaceOn1(e, f1) || !section.HasAncestorFaceOn2(e, f2)) continue;
    SurfacePtr s1 = surface_of_face(fa, TopoDS::Face(f1)), s2 = surface_of_face(fb, TopoDS::Face(f2));
    double first, last;
    opencascade::handle<Geom_Curve> seed = BRep_Tool::Curve(e, first, last);
    if (!s1 || !s2 || seed.IsNull()) continue;
    auto part = refinable_stretch(std::make_shared<IntersectionCurve>(s1, s2, seed, first, last));
    if (part) parts.push_back(CurveValue{std::move(part)});
  }
  return parts;
}

/// Newton on c(t) = S(u, v): an intersection point exact to rounding.
Vec3 refine_curve_surface(const CurveGeometry& c, const SurfaceGeometry& s, const Vec3& guess) {
  double t = c.nearest_parameter(guess);
  Vec2 uv = s.nearest_uv(guess);
  for (int it = 0; it < 30; ++it) {
    const CurveJet cj = c.jet(t);
    const SurfaceJet sj = s.jet(uv.x(), uv.y());
    const Vec3 f = cj.p - sj.p;
    if (f.norm() <= 1e-15 * std::max(1.0, cj.p.norm())) break;
    Eigen::Matrix3d J;
    J << cj.d1, -sj.du, -sj.dv;
    const Vec3 step = J.colPivHouseholderQr().solve(-f);
    if (!step.allFinite()) break;
    t = c.normalize_parameter(t + step.x());
    uv = s.normalize_uv(uv + step.tail<2>());
  }
  return c.point(t);
}

std::vector<Value> intersect_curve_surface(const Value& curve, const Value& surface) {
  const CurvePtr c = as_curve(curve);
  const TopoDS_Shape sc = shape_of(curve), ss = shape_of(surface);
  BRepAlgoAPI_Section section(sc, ss, false);
  section.Build();
  if (!section.IsDone()) throw Undefined("OpenCASCADE could not intersect the curve and surface");
  const auto faces = faces_of(surface, ss);
  std::vector<Value> parts;
  for (TopExp_Explorer ex(section.Shape(), TopAbs_VERTEX); ex.More(); ex.Next()) {
    const Vec3 guess = to_vec3(BRep_Tool::Pnt(TopoDS::Vertex(ex.Current())));
    // The face the point lies on: the nearest of the target's faces.
    SurfacePtr best;
    double best_d = std::numeric_limits<double>::infinity();
    for (const auto& f : faces) {
      const Vec2 uv = f.surface->nearest_uv(guess);
      const double d = (f.surface->point(uv.x(), uv.y()) - guess).norm();
      if (d < best_d) best_d = d, best = f.surface;
    }
    const Vec3 p = best ? refine_curve_surface(*c, *best, guess) : guess;
    const bool duplicate = std::any_of(parts.begin(), parts.end(), [&](const Value& v) {
      return (std::get<PointValue>(v).point - p).norm() < 1e-9 * std::max(1.0, p.norm());
    });
    if (!duplicate) parts.push_back(PointValue{p});
  }
  return parts;
}

/// Gauss-Newton on c1(t) = c2(s).
Vec3 refine_curve_curve(const CurveGeometry& c1, const CurveGeometry& c2, const Vec3& guess) {
  double t = c1.nearest_parameter(guess), s = c2.nearest_parameter(guess);
  for (int it = 0; it < 30; ++it) {
    const CurveJet a = c1.jet(t), b = c2.jet(s);
    const Vec3 f = a.p - b.p;
    if (f.norm() <= 1e-15 * std::max(1.0, a.p.norm())) break;
    Eigen::Matrix<double, 3, 2> J;
    J << a.d1, -b.d1;
    const Vec2 step = J.colPivHouseholderQr().solve(-f);
    if (!step.allFinite()) break;
    t = c1.normalize_parameter(t + step.x());
    s = c2.normalize_parameter(s + step.y());
  }
  return 0.5 * (c1.point(t) + c2.point(s));
}

std::vector<Value> intersect_curves(const Value& a, const Value& b) {
  const CurvePtr c1 = as_curve(a), c2 = as_curve(b);
  BRepExtrema_DistShapeShape dist(shape_of(a), shape_of(b));
  if (!dist.IsDone()) throw Undefined("OpenCASCADE could not intersect the two curves");
  std::vector<Value> parts;
  if (dist.Value() > 1e-7) return parts;
  for (int i = 1; i <= dist.NbSolution(); ++i) {
    const Vec3 p = refine_curve_curve(*c1, *c2, to_vec3(dist.PointOnShape1(i)));
    if ((c1->nearest_point(p) - p).norm() > 1e-9 || (c2->nearest_point(p) - p).norm() > 1e-9) continue;
    const bool duplicate = std::any_of(parts.begin(), parts.end(), [&](const Value& v) {
      return (std::get<PointValue>(v).point - p).norm() < 1e-9 * std::max(1.0, p.norm());
    });
    if (!duplicate) parts.push_back(PointValue{p});
  }
  return parts;
}

bool is_surface_like(const Value& v) { return kSurfaceKinds.contains(kind_of(v)); }
bool is_curve_like(const Value& v) { return kCurveKinds.contains(kind_of(v)); }

std::vector<Value> all_parts_unsorted(const Value& a, const Value& b) {
  if (auto parts = intersect_analytic(a, b)) return *parts;
  if (auto* plane = std::get_if<PlaneValue>(&b); plane && is_curve_like(a))
    if (auto parts = intersect_curve_plane(a, *plane)) return *parts;
  if (auto* plane = std::get_if<PlaneValue>(&a); plane && is_curve_like(b))
    if (auto parts = intersect_curve_plane(b, *plane)) return *parts;
  if (is_surface_like(a) && is_surface_like(b)) return intersect_surfaces(a, b);
  if (is_curve_like(a) && is_surface_like(b)) return intersect_curve_surface(a, b);
  if (is_surface_like(a) && is_curve_like(b)) return intersect_curve_surface(b, a);
  if (is_curve_like(a) && is_curve_like(b)) return intersect_curves(a, b);
  throw Undefined("a " + std::string(kind_name(kind_of(a))) + " and a " +
                  std::string(kind_name(kind_of(b))) + " cannot be intersected");
}

}  // namespace

std::vector<Value> intersection_parts(const Value& a, const Value& b) {
  std::vector<Value> parts = all_parts_unsorted(a, b);
  sort_parts(parts);
  return parts;
}

namespace {

Value build_intersect(const BuildInputs& in) {
  const auto objs = in.refs("of");
  std::vector<Value> parts = intersection_parts(*objs[0], *objs[1]);
  if (parts.empty()) throw Undefined("the two objects do not meet");
  if (const Value* prev = in.previous()) {
    // Follow the branch: the part nearest to where this object was.
    const Vec3 q = representative(*prev);
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const double d = distance_to(parts[i], q);
      if (d < best_d - 1e-12) best_d = d, best = i;
    }
    return parts[best];
  }
  // The index is taken modulo the number of parts, so that a PIP button can
  // cycle through them and a scene written for another splitting stays defined.
  const auto index = static_cast<std::size_t>(in.integer("index")) % parts.size();
  return parts[index];
}

}  // namespace

void register_intersection_ops(OperationRegistry& r) {
  r.add({.name = "intersect", .menu = Menu::Intersect, .result = Kind::Curve,
         .results = {Kind::Point, Kind::Line, Kind::Circle, Kind::Ellipse, Kind::Curve},
         .fields = {ref_list("of", KindSet{Kind::Line} | kCurveKinds | kSurfaceKinds, 2, 2,
                             "two objects"),
                    settable(defaulted(integer("index", 0, 1000, "which part (modulo the number of parts), default 0"), int64_t{0}))},
         .build = build_intersect,
         .help = "The index-th part of the intersection (point, line, circle or curve); it "
                 "follows its branch when the inputs move."});
}

}  // namespace c3d::ops
