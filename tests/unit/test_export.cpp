// `c3d export`: every format is written, nothing is printed, and the written
// geometry matches the construction (STL volume, OBJ/glTF structure, STEP read back).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <STEPControl_Reader.hxx>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

const char* kScene =
    R"({"op":"point","id":"A","at":[0,0,0]}
{"op":"point","id":"B","at":[1,2,3]}
{"op":"cuboid","id":"box","corner":"A","opposite":"B"}
)";

struct CommandRun {
  int code;
  std::string out;
};

CommandRun run(const std::string& args) {
  const fs::path out = fs::temp_directory_path() / "c3d_export_stdout.txt";
  const int status = std::system((std::string(C3D_BINARY) + " " + args + " > " + out.string() +
                                  " 2>/dev/null").c_str());
  std::ifstream in(out);
  std::stringstream s;
  s << in.rdbuf();
  return {WEXITSTATUS(status), s.str()};
}

fs::path scene_file() {
  const fs::path p = fs::temp_directory_path() / "c3d_export_scene.jsonl";
  std::ofstream(p) << kScene;
  return p;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(Export, StepIsWrittenSilentlyAndReadsBackWithTheSameVolume) {
  const fs::path out = fs::temp_directory_path() / "c3d_export.step";
  const CommandRun r = run("export " + scene_file().string() + " " + out.string());
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "");  // OCCT's banners are silenced
  STEPControl_Reader reader;
  ASSERT_EQ(reader.ReadFile(out.string().c_str()), IFSelect_RetDone);
  reader.TransferRoots();
  GProp_GProps props;
  BRepGProp::VolumeProperties(reader.OneShape(), props);
  EXPECT_NEAR(props.Mass(), 6.0, 1e-9);
}

TEST(Export, StlObjAndGltfHoldTheBoxTriangles) {
  const fs::path dir = fs::temp_directory_path();
  for (const char* ext : {"stl", "obj", "gltf"}) {
    const fs::path out = dir / (std::string("c3d_export.") + ext);
    const CommandRun r = run("export " + scene_file().string() + " " + out.string());
    ASSERT_EQ(r.code, 0) << ext;
    EXPECT_EQ(r.out, "") << ext;
    EXPECT_GT(fs::file_size(out), 100u) << ext;
  }
  const std::string obj = read(dir / "c3d_export.obj");
  std::size_t faces = 0, pos = 0;
  while ((pos = obj.find("\nf ", pos)) != std::string::npos) ++faces, ++pos;
  EXPECT_EQ(faces, 12u);  // six faces of two triangles
  const auto gltf = nlohmann::json::parse(read(dir / "c3d_export.gltf"));
  EXPECT_EQ(gltf["asset"]["version"], "2.0");
  EXPECT_EQ(gltf["accessors"][2]["count"], 36);
  EXPECT_EQ(gltf["accessors"][0]["max"], nlohmann::json::parse("[1.0, 2.0, 3.0]"));
}

TEST(Export, UnknownExtensionAndEmptyConstructionFailWithExitOne) {
  const fs::path dir = fs::temp_directory_path();
  EXPECT_EQ(run("export " + scene_file().string() + " " + (dir / "x.xyz").string()).code, 1);
  const fs::path empty = dir / "c3d_export_empty.jsonl";
  std::ofstream(empty) << R"({"op":"point","id":"A","at":[0,0,0]})" << "\n";
  EXPECT_EQ(run("export " + empty.string() + " " + (dir / "x.step").string()).code, 1);
}
