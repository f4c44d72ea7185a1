#pragma once
// Internal: conversions between Eigen vectors and OpenCASCADE's gp types.
#include <Bnd_Box.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include "c3d/core/bbox.h"
#include "c3d/core/vec.h"

namespace c3d {

inline gp_Pnt to_gp_pnt(const Vec3& v) { return gp_Pnt(v.x(), v.y(), v.z()); }
inline gp_Vec to_gp_vec(const Vec3& v) { return gp_Vec(v.x(), v.y(), v.z()); }
inline gp_Dir to_gp_dir(const Vec3& v) { return gp_Dir(v.x(), v.y(), v.z()); }
inline Vec3 to_vec3(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
inline Vec3 to_vec3(const gp_Vec& p) { return {p.X(), p.Y(), p.Z()}; }
inline Vec3 to_vec3(const gp_Dir& p) { return {p.X(), p.Y(), p.Z()}; }
inline Vec3 to_vec3(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }

inline BBox to_bbox(const Bnd_Box& box) {
  BBox b;
  if (box.IsVoid()) return b;
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  b.add(Vec3(x0, y0, z0));
  b.add(Vec3(x1, y1, z1));
  return b;
}

}  // namespace c3d
