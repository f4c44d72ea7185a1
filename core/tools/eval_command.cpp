// `c3d eval SCENE.jsonl`: evaluates a scene and prints construction.md's output.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "c3d/core/construction.h"
#include "c3d/core/scene_reader.h"
#include "c3d/core/scene_writer.h"
#include "c3d/core/state_hash.h"
#include "commands.h"

namespace c3d::tools {

namespace {

struct EvalOptions {
  std::string scene;
  bool hash = false;
  bool summary = false;
};

std::string short_vec(const nlohmann::ordered_json& v) {
  std::ostringstream s;
  s << std::setprecision(6) << "(" << v[0].get<double>() << ", " << v[1].get<double>() << ", "
    << v[2].get<double>() << ")";
  return s.str();
}

/// One human-readable line per object, for the demo.
void print_summary(const Construction& c, std::ostream& out) {
  for (const auto& o : c.objects()) {
    const nlohmann::ordered_json j = object_to_json(c, o);
    out << "  " << std::left << std::setw(10) << o.definition.id << " " << std::setw(20)
        << o.definition.op->name << " " << std::setw(11) << j["kind"].get<std::string>();
    if (!o.evaluation.defined()) {
      out << "undefined: " << o.evaluation.reason << "\n";
      continue;
    }
    std::ostringstream s;
    s << std::setprecision(8);
    for (const char* key : {"value", "point", "center", "origin", "radius", "curvature", "torsion",
                            "k1", "k2", "length", "area", "volume"}) {
      if (!j.contains(key) || j[key].is_null()) continue;
      s << key << "=";
      if (j[key].is_array()) s << short_vec(j[key]);
      else s << j[key].get<double>();
      s << " ";
    }
    out << s.str() << "\n";
  }
}

int run_eval(const EvalOptions& opt) {
  std::ifstream in(opt.scene, std::ios::binary);
  if (!in) {
    std::cerr << opt.scene << ": cannot open the file\n";
    return 1;
  }
  Construction c;
  try {
    read_scene(in, [&](std::size_t, const nlohmann::json& command) { c.apply(command); });
  } catch (const LineError& e) {
    std::cerr << opt.scene << ":" << e.line() << ": " << e.what() << "\n";
    return 1;
  }
  if (opt.hash) {
    std::cout << state_hash(c) << "\n";
  } else if (opt.summary) {
    print_summary(c, std::cout);
  } else {
    std::cout << construction_to_text(c);
  }
  return 0;
}

}  // namespace

Runner add_eval_command(CLI::App& app) {
  auto opt = std::make_shared<EvalOptions>();
  CLI::App* sub = app.add_subcommand("eval", "Evaluate a scene (JSON Lines) and print its objects");
  sub->add_option("scene", opt->scene, "scene file (.jsonl)")->required();
  auto* h = sub->add_flag("--hash", opt->hash, "print only the state hash (SHA-256)");
  sub->add_flag("--summary", opt->summary, "print one readable line per object")->excludes(h);
  return [opt] { return run_eval(*opt); };
}

}  // namespace c3d::tools
