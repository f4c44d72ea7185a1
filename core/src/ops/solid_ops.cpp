// Booleans of solids, slices by a plane and orthogonal projections.
#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepAlgoAPI_Section.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRep_Builder.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <GeomProjLib.hxx>
#include <Geom_Plane.hxx>
#include <ShapeAnalysis_FreeBounds.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_HSequenceOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Ax3.hxx>
#include <gp_Pln.hxx>

#include "c3d/core/build_inputs.h"
#include "geometry/occt_convert.h"
#include "geometry/occt_curve.h"
#include "geometry/occt_surface.h"
#include "ops/field_specs.h"
#include "ops/geometry_checks.h"
#include "ops/intersection_parts.h"
#include "ops/register_ops.h"

namespace c3d::ops {

namespace {

/// A solid or a (solid) ball.
TopoDS_Shape solid_shape(const Value& v) {
  if (auto* s = std::get_if<SphereValue>(&v))
    return BRepPrimAPI_MakeSphere(to_gp_pnt(s->center), s->radius).Solid();
  return std::get<SolidValue>(v).solid->shape();
}

template <class Algorithm>
Value boolean(const BuildInputs& in, const char* what) {
  const auto objs = in.refs("of");
  Algorithm op(solid_shape(*objs[0]), solid_shape(*objs[1]));
  op.Build();
  if (!op.IsDone()) throw Undefined(std::string("OpenCASCADE could not compute the ") + what);
  return SolidValue{std::make_shared<SolidGeometry>(op.Shape())};
}

/// The slice of a curve-bearing surface is its (exact) intersection curve with
/// the plane — the first part in intersect's order; the slice of a solid is
/// the planar cross-section face.
Value build_slice(const BuildInputs& in) {
  const Value& object = in.ref("object");
  const auto& plane = in.ref_as<PlaneValue>("plane");
  const auto* solid = std::get_if<SolidValue>(&object);
  if (!solid) {
    const std::vector<Value> parts = intersection_parts(object, in.ref("plane"));
    if (parts.empty()) throw Undefined("the plane does not cut the surface");
    return parts.front();
  }
  BRepAlgoAPI_Section section(solid->solid->shape(),
                              gp_Pln(to_gp_pnt(plane.point), to_gp_dir(plane.normal)), false);
  section.Build();
  if (!section.IsDone()) throw Undefined("OpenCASCADE could not cut the solid");
  opencascade::handle<TopTools_HSequenceOfShape> edges = new TopTools_HSequenceOfShape;
  for (TopExp_Explorer ex(section.Shape(), TopAbs_EDGE); ex.More(); ex.Next())
    edges->Append(ex.Current());
  if (edges->IsEmpty()) throw Undefined("the plane does not cut the solid");
  opencascade::handle<TopTools_HSequenceOfShape> wires;
  ShapeAnalysis_FreeBounds::ConnectEdgesToWires(edges, 1e-7, false, wires);
  BRepBuilderAPI_MakeFace face(gp_Pln(to_gp_pnt(plane.point), to_gp_dir(plane.normal)),
                               TopoDS::Wire(wires->Value(1)));
  for (int i = 2; i <= wires->Length(); ++i) face.Add(TopoDS::Wire(wires->Value(i)));
  if (!face.IsDone()) throw Undefined("the cross-section could not be made into a face");
  opencascade::handle<Geom_Surface> s = BRep_Tool::Surface(face.Face());
  ParameterBounds b;
  BRepTools::UVBounds(face.Face(), b.u0, b.u1, b.v0, b.v1);
  return SurfaceValue{std::make_shared<OcctSurface>(s, b)};
}

PlaneValue projection_plane(const BuildInputs& in) {
  if (const Name* n = in.name("onto")) {
    if (n->text == "xy") return {Vec3::Zero(), Vec3::UnitZ()};
    if (n->text == "xz") return {Vec3::Zero(), Vec3::UnitY()};
    return {Vec3::Zero(), Vec3::UnitX()};
  }
  return in.ref_as<PlaneValue>("onto");
}

Vec3 project_point(const Vec3& p, const PlaneValue& pl) {
  return p - (p - pl.point).dot(pl.normal) * pl.normal;
}

Value build_project(const BuildInputs& in) {
  const PlaneValue pl = projection_plane(in);
  const Value& v = in.ref("object");
  if (auto* p = std::get_if<PointValue>(&v)) return PointValue{project_point(p->point, pl)};
  if (auto* l = std::get_if<LineValue>(&v)) {
    const Vec3 d = l->direction - l->direction.dot(pl.normal) * pl.normal;
    if (d.norm() < 1e-12) return PointValue{project_point(l->point, pl)};
    LineValue out{project_point(l->point, pl), d.normalized(), {}};
    if (l->segment)
      out.segment = std::make_pair(project_point(l->segment->first, pl),
                                   project_point(l->segment->second, pl));
    return out;
  }
  if (CurvePtr c = as_curve(v)) {
    // Circles become ellipses, B-splines project pole by pole: OCCT's exact
    // orthogonal projection of a curve onto a plane.
    opencascade::handle<Geom_Plane> plane =
        new Geom_Plane(gp_Ax3(to_gp_pnt(pl.point), to_gp_dir(pl.normal)));
    opencascade::handle<Geom_Curve> projected = GeomProjLib::ProjectOnPlane(
        c->to_occt(), plane, to_gp_dir(pl.normal), true);
    if (projected.IsNull()) throw Undefined("the curve projects to a point or a segment");
    return CurveValue{std::make_shared<OcctCurve>(projected)};
  }
  throw Undefined("only points, lines and curves can be projected");
}

}  // namespace

void register_solid_ops(OperationRegistry& r) {
  const KindSet solid{Kind::Solid};
  const KindSet solids{Kind::Solid, Kind::Sphere};
  r.add({.name = "union", .menu = Menu::ThreeD, .result = Kind::Solid,
         .fields = {ref_list("of", solids, 2, 2, "two solids (or spheres)")},
         .build = [](const BuildInputs& in) { return boolean<BRepAlgoAPI_Fuse>(in, "union"); },
         .help = "Union of two solids."});
  r.add({.name = "difference", .menu = Menu::ThreeD, .result = Kind::Solid,
         .fields = {ref_list("of", solids, 2, 2, "a solid and the solid to remove")},
         .build = [](const BuildInputs& in) { return boolean<BRepAlgoAPI_Cut>(in, "difference"); },
         .help = "The first solid minus the second."});
  r.add({.name = "intersection", .menu = Menu::ThreeD, .result = Kind::Solid,
         .fields = {ref_list("of", solids, 2, 2, "two solids (or spheres)")},
         .build = [](const BuildInputs& in) { return boolean<BRepAlgoAPI_Common>(in, "intersection"); },
         .help = "Common part of two solids."});
  r.add({.name = "slice", .menu = Menu::Intersect, .result = Kind::Surface,
         .results = {Kind::Curve, Kind::Surface},
         .fields = {ref("object", KindSet{Kind::Surface, Kind::Sphere, Kind::Solid},
                        "a surface or a solid"),
                    ref("plane", kPlane)},
         .build = build_slice,
         .help = "Cut by a plane: the curve of a surface, the cross-section face of a solid."});
  FieldSpec onto = make_field("onto", FieldType::RefOrName, kPlane);
  onto.choices = {"xy", "xz", "yz"};
  onto.help = "\"xy\", \"xz\", \"yz\" or a plane";
  r.add({.name = "project", .menu = Menu::Transform, .result = Kind::Curve,
         .results = {Kind::Point, Kind::Line, Kind::Curve},
         .fields = {ref("object", KindSet{Kind::Point} | kCurveKinds), onto},
         .build = build_project, .help = "Orthogonal projection onto a plane."});
}

}  // namespace c3d::ops
