#include "ops/value_shape.h"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRep_Builder.hxx>
#include <TopoDS_Compound.hxx>
#include <Geom_Line.hxx>
#include <Geom_Plane.hxx>
#include <gp_Ax3.hxx>
#include <gp_Pln.hxx>

#include "c3d/core/dupin_indicatrix_curve.h"
#include "c3d/core/errors.h"
#include "geometry/occt_convert.h"

namespace c3d::ops {

namespace {
/// One edge per branch: the branches are disjoint, so no single edge holds them.
TopoDS_Shape indicatrix_shape(const DupinIndicatrixCurve& d) {
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for (int i = 0; i < d.branch_count(); ++i) builder.Add(compound, BRepBuilderAPI_MakeEdge(d.branch_occt(i)).Edge());
  return compound;
}
}  // namespace

TopoDS_Shape shape_of(const Value& v) {
  if (auto* p = std::get_if<PointValue>(&v)) return BRepBuilderAPI_MakeVertex(to_gp_pnt(p->point));
  if (auto* l = std::get_if<LineValue>(&v))
    return BRepBuilderAPI_MakeEdge(new Geom_Line(to_gp_pnt(l->point), to_gp_dir(l->direction)),
                                   -kUnboundedExtent, kUnboundedExtent);
  if (auto* p = std::get_if<PlaneValue>(&v))
    return BRepBuilderAPI_MakeFace(gp_Pln(to_gp_pnt(p->point), to_gp_dir(p->normal)),
                                   -kUnboundedExtent, kUnboundedExtent, -kUnboundedExtent,
                                   kUnboundedExtent);
  if (auto* s = std::get_if<SphereValue>(&v))
    return BRepPrimAPI_MakeSphere(to_gp_pnt(s->center), s->radius).Shell();
  if (auto* s = std::get_if<SolidValue>(&v)) return s->solid->shape();
  if (auto* s = std::get_if<SurfaceValue>(&v)) return s->surface->to_face();
  if (auto* cv = std::get_if<CurveValue>(&v))
    if (auto* d = dynamic_cast<const DupinIndicatrixCurve*>(cv->curve.get())) return indicatrix_shape(*d);
  if (CurvePtr c = as_curve(v))
    return BRepBuilderAPI_MakeEdge(c->to_occt(), c->first_parameter(), c->last_parameter());
  throw Undefined("a " + std::string(kind_name(kind_of(v))) + " has no shape");
}

}  // namespace c3d::ops
