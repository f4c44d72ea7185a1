#include "c3d/core/export.h"

#include <fstream>
#include <sstream>

#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Writer.hxx>
#include <StlAPI_Writer.hxx>
#include <TopExp_Explorer.hxx>

#include "c3d/core/errors.h"
#include "c3d/core/triangle_mesh.h"

namespace c3d {

namespace {

std::string extension_of(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return "";
  std::string e = path.substr(dot + 1);
  for (char& ch : e) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return e;
}

/// OCCT's writers print banners through the default messenger: remove its
/// console printers so that stdout stays clean.
void silence_occt() {
  const opencascade::handle<Message_Messenger>& m = Message::DefaultMessenger();
  m->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
}

void write_step(const TopoDS_Shape& shape, const std::string& path) {
  silence_occt();
  STEPControl_Writer writer;
  if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone)
    throw Error("the construction could not be converted to STEP");
  if (writer.Write(path.c_str()) != IFSelect_RetDone) throw Error("could not write " + path);
}

void write_obj(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw Error("could not write " + path);
  out.precision(17);
  out << "# c3d construction\n";
  for (const Vec3& v : mesh.vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const Vec3& n : mesh.normals) out << "vn " << n.x() << " " << n.y() << " " << n.z() << "\n";
  for (const auto& t : mesh.triangles)
    out << "f " << t[0] + 1 << "//" << t[0] + 1 << " " << t[1] + 1 << "//" << t[1] + 1 << " "
        << t[2] + 1 << "//" << t[2] + 1 << "\n";
  if (!out) throw Error("could not write " + path);
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t n = (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8) | uint8_t(bytes[i + 2]);
    for (int k = 3; k >= 0; --k) out.push_back(table[(n >> (6 * k)) & 63]);
  }
  if (i < bytes.size()) {
    uint32_t n = uint8_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= uint8_t(bytes[i + 1]) << 8;
    out.push_back(table[(n >> 18) & 63]);
    out.push_back(table[(n >> 12) & 63]);
    out.push_back(i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

/// glTF 2.0 with one mesh, its buffer embedded as a data URI.
void write_gltf(const TriangleMesh& mesh, const std::string& path) {
  std::string buffer;
  auto put_float = [&](double d) {
    const float f = static_cast<float>(d);
    buffer.append(reinterpret_cast<const char*>(&f), 4);
  };
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Vec3& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) put_float(v[k]);
    lo = lo.cwiseMin(v.cast<float>().cast<double>());
    hi = hi.cwiseMax(v.cast<float>().cast<double>());
  }
  const std::size_t normals_at = buffer.size();
  for (const Vec3& n : mesh.normals)
    for (int k = 0; k < 3; ++k) put_float(n[k]);
  const std::size_t indices_at = buffer.size();
  for (const auto& t : mesh.triangles)
    for (uint32_t i : t) buffer.append(reinterpret_cast<const char*>(&i), 4);
  const std::size_t n = mesh.vertices.size();
  nlohmann::ordered_json g = {
      {"asset", {{"version", "2.0"}, {"generator", "c3d"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes",
       {{{"primitives",
          {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}, {"mode", 4}}}}}}},
      {"buffers",
       {{{"byteLength", buffer.size()},
         {"uri", "data:application/octet-stream;base64," + base64(buffer)}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", normals_at}, {"target", 34962}},
        {{"buffer", 0}, {"byteOffset", normals_at}, {"byteLength", indices_at - normals_at},
         {"target", 34962}},
        {{"buffer", 0}, {"byteOffset", indices_at}, {"byteLength", buffer.size() - indices_at},
         {"target", 34963}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"},
         {"min", {lo.x(), lo.y(), lo.z()}}, {"max", {hi.x(), hi.y(), hi.z()}}},
        {{"bufferView", 1}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"}},
        {{"bufferView", 2}, {"componentType", 5125}, {"count", 3 * mesh.triangles.size()},
         {"type", "SCALAR"}}}}};
  std::ofstream out(path, std::ios::binary);
  out << g.dump() << "\n";
  if (!out) throw Error("could not write " + path);
}

}  // namespace

void export_construction(const Construction& c, const std::string& path, double deflection) {
  const std::string ext = extension_of(path);
  if (ext != "step" && ext != "stp" && ext != "stl" && ext != "obj" && ext != "gltf")
    throw Error("unknown export format '." + ext + "' (use .step, .stl, .obj or .gltf)");
  const TopoDS_Shape shape = construction_shape(c);
  if (!TopExp_Explorer(shape, TopAbs_EDGE).More())
    throw Error("nothing to export: the construction has no defined curve, surface or solid");
  if (ext == "step" || ext == "stp") return write_step(shape, path);
  const TriangleMesh mesh = triangulate(shape, deflection);
  if (ext == "stl") {
    if (mesh.triangles.empty()) throw Error("nothing to export to STL: no surface or solid");
    StlAPI_Writer writer;
    if (!writer.Write(shape, path.c_str())) throw Error("could not write " + path);
    return;
  }
  if (ext == "obj") return write_obj(mesh, path);
  write_gltf(mesh, path);
}

}  // namespace c3d
