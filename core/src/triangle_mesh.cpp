#include "c3d/core/triangle_mesh.h"

#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Face.hxx>

#include "geometry/occt_convert.h"
#include "geometry/occt_guard.h"
#include "ops/value_shape.h"

namespace c3d {

void TriangleMesh::append(const TriangleMesh& other) {
  const auto offset = static_cast<uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  for (auto t : other.triangles) triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

TriangleMesh triangulate(const TopoDS_Shape& shape, double deflection) {
  return detail::occt_guarded("the mesher", [&] {
  BRepMesh_IncrementalMesh mesher(shape, deflection, false, 0.5, false);  // serial: deterministic
  TriangleMesh mesh;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face& face = TopoDS::Face(ex.Current());
    TopLoc_Location loc;
    opencascade::handle<Poly_Triangulation> tri = BRep_Tool::Triangulation(face, loc);
    if (tri.IsNull()) continue;
    const auto offset = static_cast<uint32_t>(mesh.vertices.size());
    const gp_Trsf trsf = loc.Transformation();
    if (!tri->HasNormals()) tri->ComputeNormals();
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (int i = 1; i <= tri->NbNodes(); ++i) {
      mesh.vertices.push_back(to_vec3(tri->Node(i).Transformed(trsf)));
      gp_Dir n = tri->Normal(i).Transformed(trsf);
      Vec3 nv = to_vec3(n);
      mesh.normals.push_back(reversed ? -nv : nv);
    }
    for (int i = 1; i <= tri->NbTriangles(); ++i) {
      int a, b, c;
      tri->Triangle(i).Get(a, b, c);
      if (reversed) std::swap(b, c);
      mesh.triangles.push_back({offset + a - 1, offset + b - 1, offset + c - 1});
    }
  }
  return mesh;
  });
}

TopoDS_Shape construction_shape(const Construction& c) {
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for (const auto& o : c.objects()) {
    if (!o.evaluation.defined() || !o.definition.attributes.visible) continue;
    const Kind k = o.evaluation.kind;
    if (k != Kind::Curve && k != Kind::Surface && k != Kind::Solid && k != Kind::Sphere &&
        k != Kind::Circle && k != Kind::Ellipse)
      continue;
    builder.Add(compound, ops::shape_of(*o.evaluation.value));
  }
  return compound;
}

}  // namespace c3d
