// `c3d export SCENE.jsonl OUT`: writes the construction as STEP, STL, OBJ or glTF.
#include <fstream>
#include <iostream>

#include "c3d/core/export.h"
#include "c3d/core/scene_reader.h"
#include "commands.h"

namespace c3d::tools {

Runner add_export_command(CLI::App& app) {
  struct Options {
    std::string scene, out;
    double deflection = 1e-3;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("export", "Write a scene's curves, surfaces and solids to "
                                               "STEP, STL, OBJ or glTF (by extension)");
  sub->add_option("scene", opt->scene, "scene file (.jsonl)")->required();
  sub->add_option("out", opt->out, "output file (.step, .stl, .obj, .gltf)")->required();
  sub->add_option("--deflection", opt->deflection, "mesh chordal deflection in metres")
      ->check(CLI::PositiveNumber);
  return [opt] {
    std::ifstream in(opt->scene, std::ios::binary);
    if (!in) {
      std::cerr << opt->scene << ": cannot open the file\n";
      return 1;
    }
    Construction c;
    try {
      read_scene(in, [&](std::size_t, const nlohmann::json& cmd) { c.apply(cmd); });
    } catch (const LineError& e) {
      std::cerr << opt->scene << ":" << e.line() << ": " << e.what() << "\n";
      return 1;
    }
    try {
      export_construction(c, opt->out, opt->deflection);
    } catch (const Error& e) {
      std::cerr << opt->out << ": " << e.what() << "\n";
      return 1;
    }
    return 0;
  };
}

}  // namespace c3d::tools
