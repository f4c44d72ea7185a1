#include "c3d/core/solid_geometry.h"

#include <BRepBndLib.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepGProp.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <Geom_Surface.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include "c3d/core/errors.h"
#include "canonical.h"
#include "geometry/occt_convert.h"
#include "geometry/occt_guard.h"
#include "geometry/occt_surface.h"

namespace c3d {

SolidGeometry::SolidGeometry(TopoDS_Shape shape) : shape_(std::move(shape)) {
  if (shape_.IsNull()) throw Undefined("the solid is empty");
  GProp_GProps volume, surface;
  BRepGProp::VolumeProperties(shape_, volume);
  BRepGProp::SurfaceProperties(shape_, surface);
  volume_ = volume.Mass();
  area_ = surface.Mass();
  if (!(volume_ > 0)) throw Undefined("the solid is empty (its volume is zero)");
  for (TopExp_Explorer ex(shape_, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face& f = TopoDS::Face(ex.Current());
    ParameterBounds b;
    BRepTools::UVBounds(f, b.u0, b.u1, b.v0, b.v1);
    opencascade::handle<Geom_Surface> surface = BRep_Tool::Surface(f);
    if (f.Orientation() == TopAbs_REVERSED) {
      // Reverse u so that x_u x x_v is the outward normal of the solid.
      opencascade::handle<Geom_Surface> reversed = surface->UReversed();
      const double u0 = surface->UReversedParameter(b.u1), u1 = surface->UReversedParameter(b.u0);
      b.u0 = u0;
      b.u1 = u1;
      surface = reversed;
    }
    faces_.push_back(std::make_shared<OcctSurface>(surface, b));
  }
  Bnd_Box box;
  BRepBndLib::AddOptimal(shape_, box, false, false);
  bbox_ = to_bbox(box);
}

std::size_t SolidGeometry::nearest_face(const Vec3& q) const {
  return detail::occt_guarded("the solid's nearest face", [&] {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  const TopoDS_Shape v = BRepBuilderAPI_MakeVertex(to_gp_pnt(q)).Shape();
  std::size_t i = 0;
  for (TopExp_Explorer ex(shape_, TopAbs_FACE); ex.More(); ex.Next(), ++i) {
    BRepExtrema_DistShapeShape d(v, ex.Current());
    if (d.IsDone() && d.Value() < best_d - 1e-12) best_d = d.Value(), best = i;
  }
  return best;
  });
}

void SolidGeometry::append_canonical(std::string& out) const {
  out += "solid ";
  canonical::append(out, volume_);
  canonical::append(out, area_);
  canonical::append(out, bbox_.min);
  canonical::append(out, bbox_.max);
  for (const auto& f : faces_) f->append_canonical(out);
}

}  // namespace c3d
