// Reading construction scripts: a scene of construction.md, checked by
// evaluating it once, so that a bad line is reported before anything is
// synthesized.
#include <filesystem>
#include <fstream>

#include "c3d/core/construction.h"
#include "c3d/sim/synth/synthesize.h"

namespace c3d::sim::synth {

Script parse_script(std::istream& in, const std::string& name) {
  Script script;
  script.name = name;
  Construction reference;
  try {
    read_scene(in, [&](std::size_t line, const nlohmann::json& command) {
      reference.apply(command);  // throws CommandError: read_scene adds the line
      script.commands.push_back({line, nlohmann::ordered_json(command)});
    });
  } catch (const LineError& e) {
    throw ScriptError(e.line(), e.what());
  }
  if (script.commands.empty()) throw ScriptError(0, "the script holds no command");
  return script;
}

Script read_script_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScriptError(0, "cannot open the script '" + path + "'");
  return parse_script(in, std::filesystem::path(path).filename().string());
}

}  // namespace c3d::sim::synth
