// The closed loop: for every operation of the registry, a script that builds
// it (and drags one of its free points afterwards) is synthesized into a
// session; the session's samples replayed through a fresh interaction layer
// give exactly the recorded commands and hashes, and the construction equals
// the script's `c3d eval` result - exactly without noise, within the noise
// with it.
#include <functional>
#include <map>
#include <optional>
#include <set>

#include "c3d/core/operation_registry.h"
#include "c3d/core/state_hash.h"
#include "synth_support.h"

namespace {

using namespace c3d;
using namespace c3d::synth_test;

/// Inputs of every operation; each case takes the lines it needs.
const char* const kBase[] = {
    R"({"op":"point","id":"A","at":[0,0,0]})",
    R"({"op":"point","id":"B","at":[0.4,0,0]})",
    R"({"op":"point","id":"C","at":[0.4,0.4,0]})",
    R"({"op":"point","id":"D","at":[0.1,0.3,0.3]})",
    R"({"op":"point","id":"E","at":[0.2,0.1,0.25]})",
    R"({"op":"line","id":"lAB","through":["A","B"]})",
    R"({"op":"line","id":"lAC","through":["A","C"]})",
    R"({"op":"line","id":"lDE","through":["D","E"]})",
    R"({"op":"plane","id":"pABC","through":["A","B","C"]})",
    R"({"op":"circle","id":"k1","through":["A","B","C"]})",
    R"({"op":"point","id":"F","at":[1.2,0,0]})",
    R"({"op":"point","id":"G","at":[1.4,0.05,0]})",
    R"({"op":"point","id":"H","at":[1.25,0.2,0]})",
    R"({"op":"circle","id":"k2","through":["F","G","H"]})",
    R"({"op":"point","id":"Q1","at":[0,0,0]})",
    R"({"op":"point","id":"Q2","at":[0.3,0.2,0.1]})",
    R"({"op":"point","id":"Q3","at":[0.6,0,0.3]})",
    R"({"op":"point","id":"Q4","at":[0.9,0.3,0.2]})",
    R"({"op":"interpolate","id":"cv","through":["Q1","Q2","Q3","Q4"]})",
    R"({"op":"point_on","id":"Pc","object":"cv","near":[0.3,0.2,0.102]})",
    R"({"op":"point","id":"S0","at":[0,0,0]})",
    R"({"op":"point","id":"S3","at":[0.3,0,0]})",
    R"({"op":"sphere","id":"sp","center":"S0","point":"S3"})",
    R"({"op":"point_on","id":"Ps","object":"sp","near":[0,0.2125,0.2125]})",
    R"({"op":"point","id":"T","at":[0.3,0,0.3]})",
    // A great circle through Ps: a direction tangent to the sphere there
    // whatever a shaky hand did to Ps and T.
    R"({"op":"plane","id":"pT","through":["S0","Ps","T"]})",
    R"({"op":"slice","id":"gS","object":"sp","plane":"pT"})",
    R"({"op":"point","id":"S1","at":[0.1,0,0]})",
    R"({"op":"point","id":"S2","at":[0,0.1,0.05]})",
    R"({"op":"plane","id":"pS","through":["S0","S1","S2"]})",
    R"({"op":"point","id":"K1","at":[0,0,0]})",
    R"({"op":"point","id":"K2","at":[0.3,0.3,0.3]})",
    R"({"op":"cuboid","id":"box","corner":"K1","opposite":"K2"})",
    R"({"op":"point","id":"K3","at":[0.3,0.3,0.35]})",
    R"({"op":"point","id":"K4","at":[0.45,0.3,0.35]})",
    R"({"op":"sphere","id":"ball","center":"K3","point":"K4"})",
    R"({"op":"point","id":"Z0","at":[0.5,0.5,0]})",
    R"({"op":"point","id":"Z1","at":[0.5,0.5,0.5]})",
    R"({"op":"point","id":"Z2","at":[0.7,0.5,0]})",
    R"({"op":"line","id":"lz","through":["Z0","Z1"]})",
    R"({"op":"point","id":"N00","at":[0,0,0]})",
    R"({"op":"point","id":"N01","at":[0.2,0,0.05]})",
    R"({"op":"point","id":"N02","at":[0.4,0,0]})",
    R"({"op":"point","id":"N10","at":[0,0.2,0.05]})",
    R"({"op":"point","id":"N11","at":[0.2,0.2,0.15]})",
    R"({"op":"point","id":"N12","at":[0.4,0.2,0.05]})",
    R"({"op":"point","id":"N20","at":[0,0.4,0]})",
    R"({"op":"point","id":"N21","at":[0.2,0.4,0.05]})",
    R"({"op":"point","id":"N22","at":[0.4,0.4,0]})",
    // A saddle (z = 0.04 x y over [-1, 1]^2 in local coordinates): hyperbolic
    // everywhere, for the asymptotic directions.
    R"({"op":"point","id":"M00","at":[0,0,0.04]})",
    R"({"op":"point","id":"M01","at":[0,0.2,0]})",
    R"({"op":"point","id":"M02","at":[0,0.4,-0.04]})",
    R"({"op":"point","id":"M10","at":[0.2,0,0]})",
    R"({"op":"point","id":"M11","at":[0.2,0.2,0]})",
    R"({"op":"point","id":"M12","at":[0.2,0.4,0]})",
    R"({"op":"point","id":"M20","at":[0.4,0,-0.04]})",
    R"({"op":"point","id":"M21","at":[0.4,0.2,0]})",
    R"({"op":"point","id":"M22","at":[0.4,0.4,0.04]})",
    R"({"op":"nurbs_surface","id":"saddle","control":[["M00","M01","M02"],["M10","M11","M12"],["M20","M21","M22"]],"degree_u":2,"degree_v":2})",
    R"({"op":"point_on","id":"Pm","object":"saddle","near":[0.25,0.15,0.0]})",
    R"({"op":"midpoint","id":"Mc","of":["Pc","D"]})",
    R"({"op":"line","id":"lPD","through":["Pc","D"]})",
};

const char* const kGrid = R"([["N00","N01","N02"],["N10","N11","N12"],["N20","N21","N22"]])";

/// One command per operation (ids of kBase; the object is "X").
const std::map<std::string, std::string>& cases() {
  static const std::map<std::string, std::string> m = {
      {"point", R"({"op":"point","id":"X","at":[0.1,0.2,0.3]})"},
      {"point_on", R"({"op":"point_on","id":"X","object":"cv","near":[0.6,0.0,0.301]})"},
      {"line", R"({"op":"line","id":"X","through":["A","B"]})"},
      {"circle", R"({"op":"circle","id":"X","through":["A","B","C"]})"},
      {"ellipse", R"({"op":"ellipse","id":"X","center":"A","major":"B","minor":"E"})"},
      {"common_tangent", R"({"op":"common_tangent","id":"X","circles":["k1","k2"]})"},
      {"plane", R"({"op":"plane","id":"X","through":["A","B","C"]})"},
      {"sphere", R"({"op":"sphere","id":"X","center":"A","point":"B"})"},
      {"cylinder", R"({"op":"cylinder","id":"X","axis":["A","D"],"point":"B"})"},
      {"cone", R"({"op":"cone","id":"X","apex":"D","base_center":"A","point":"B"})"},
      {"cuboid", R"({"op":"cuboid","id":"X","corner":"A","opposite":"E"})"},
      {"bspline", R"({"op":"bspline","id":"X","control":["Q1","Q2","Q3","Q4"]})"},
      {"interpolate", R"({"op":"interpolate","id":"X","through":["A","B","C"]})"},
      {"nurbs_surface", std::string(R"({"op":"nurbs_surface","id":"X","control":)") + kGrid + "}"},
      {"interpolate_surface",
       std::string(R"({"op":"interpolate_surface","id":"X","through":)") + kGrid + "}"},
      {"union", R"({"op":"union","id":"X","of":["box","ball"]})"},
      {"difference", R"({"op":"difference","id":"X","of":["box","ball"]})"},
      {"intersection", R"({"op":"intersection","id":"X","of":["box","ball"]})"},
      {"midpoint", R"({"op":"midpoint","id":"X","of":["A","B"]})"},
      {"locus", R"({"op":"locus","id":"X","point":"Mc","driver":"Pc"})"},
      {"locus_surface", R"({"op":"locus_surface","id":"X","curve":"lPD","driver":"Pc"})"},
      {"symmetry_plane", R"({"op":"symmetry_plane","id":"X","of":["A","B"]})"},
      {"plane_normal_to_line", R"({"op":"plane_normal_to_line","id":"X","line":"lAB","point":"E"})"},
      {"line_normal_to_plane", R"({"op":"line_normal_to_plane","id":"X","plane":"pABC","point":"E"})"},
      {"angle_bisector", R"({"op":"angle_bisector","id":"X","lines":["lAB","lAC"]})"},
      {"tangent", R"({"op":"tangent","id":"X","curve":"cv","point":"Pc"})"},
      {"surface_normal", R"({"op":"surface_normal","id":"X","surface":"sp","point":"Ps"})"},
      {"tangent_plane", R"({"op":"tangent_plane","id":"X","surface":"sp","point":"Ps"})"},
      {"intersect", R"({"op":"intersect","id":"X","of":["lDE","pABC"]})"},
      {"slice", R"({"op":"slice","id":"X","object":"sp","plane":"pS"})"},
      {"helix", R"({"op":"helix","id":"X","axis":"lz","point":"Z2","parameter":0.03})"},
      {"helical_sweep",
       R"({"op":"helical_sweep","id":"X","axis":"lz","profile":"lDE","parameter":-0.01,"angle":180})"},
      {"general_sweep", R"({"op":"general_sweep","id":"X","path":"cv","profiles":["k2"]})"},
      {"revolve", R"({"op":"revolve","id":"X","profile":"cv","axis":"lz","angle":270})"},
      {"project", R"({"op":"project","id":"X","object":"cv","onto":"xy"})"},
      {"frenet_frame", R"({"op":"frenet_frame","id":"X","curve":"cv","point":"Pc"})"},
      {"curvature_center", R"({"op":"curvature_center","id":"X","curve":"cv","point":"Pc"})"},
      {"curvature_circle", R"({"op":"curvature_circle","id":"X","curve":"cv","point":"Pc"})"},
      {"curvature_plane", R"({"op":"curvature_plane","id":"X","curve":"cv","point":"Pc"})"},
      {"normal_plane", R"({"op":"normal_plane","id":"X","curve":"cv","point":"Pc"})"},
      {"rectifying_plane", R"({"op":"rectifying_plane","id":"X","curve":"cv","point":"Pc"})"},
      {"curvature_axis", R"({"op":"curvature_axis","id":"X","curve":"cv","point":"Pc"})"},
      {"meusnier_point", R"({"op":"meusnier_point","id":"X","curve":"cv","point":"Pc"})"},
      {"osculating_sphere", R"({"op":"osculating_sphere","id":"X","curve":"cv","point":"Pc"})"},
      {"curvature", R"({"op":"curvature","id":"X","curve":"cv","point":"Pc"})"},
      {"torsion", R"({"op":"torsion","id":"X","curve":"cv","point":"Pc"})"},
      {"curvature_radius", R"({"op":"curvature_radius","id":"X","curve":"cv","point":"Pc"})"},
      {"principal_curvatures", R"({"op":"principal_curvatures","id":"X","surface":"sp","point":"Ps"})"},
      {"surface_frame", R"({"op":"surface_frame","id":"X","surface":"sp","point":"Ps"})"},
      {"meusnier_sphere",
       R"({"op":"meusnier_sphere","id":"X","surface":"sp","point":"Ps","direction":"gS"})"},
      {"dupin_indicatrix", R"({"op":"dupin_indicatrix","id":"X","surface":"sp","point":"Ps"})"},
      {"normal_section",
       R"({"op":"normal_section","id":"X","surface":"sp","point":"Ps","direction":"gS"})"},
      {"osculating_paraboloid", R"({"op":"osculating_paraboloid","id":"X","surface":"sp","point":"Ps"})"},
      {"asymptotic_directions", R"({"op":"asymptotic_directions","id":"X","surface":"saddle","point":"Pm"})"},
      {"distance", R"({"op":"distance","id":"X","of":["A","E"]})"},
      {"angle", R"({"op":"angle","id":"X","of":["lAB","lAC"]})"},
      {"length", R"({"op":"length","id":"X","of":"cv"})"},
      {"area", R"({"op":"area","id":"X","of":"sp"})"},
      {"volume", R"({"op":"volume","id":"X","of":"box"})"},
  };
  return m;
}

/// The base lines a command needs (its references, transitively), in base
/// order, then the command, then a drag of the last free point it depends on.
std::string case_script(const std::string& command) {
  std::map<std::string, nlohmann::json> base;
  std::vector<std::string> order;
  for (const char* line : kBase) {
    auto j = nlohmann::json::parse(line);
    base[j["id"]] = j;
    order.push_back(j["id"]);
  }
  std::set<std::string> need;
  std::function<void(const nlohmann::json&)> refs = [&](const nlohmann::json& v) {
    if (v.is_string() && base.count(v.get<std::string>()) && !need.count(v.get<std::string>())) {
      need.insert(v.get<std::string>());
      for (const auto& [k, f] : base[v.get<std::string>()].items())
        if (k != "id" && k != "op") refs(f);
    } else if (v.is_array()) {
      for (const auto& e : v) refs(e);
    }
  };
  const auto cmd = nlohmann::json::parse(command);
  for (const auto& [k, f] : cmd.items())
    if (k != "id" && k != "op") refs(f);
  std::string out, free_point;
  for (const auto& id : order)
    if (need.count(id)) {
      out += base[id].dump() + "\n";
      if (base[id]["op"] == "point") free_point = id;
    }
  out += command + "\n";
  if (cmd["op"] == "point") free_point = "X";
  if (!free_point.empty()) {
    // The drag: the construction follows.
    auto p = free_point == "X" ? cmd["at"] : base[free_point]["at"];
    nlohmann::json to = {p[0].get<double>() + 0.03, p[1].get<double>() - 0.02,
                         p[2].get<double>() + 0.025};
    out += nlohmann::json{{"op", "move"}, {"id", free_point}, {"to", to}}.dump() + "\n";
  }
  return out;
}

std::vector<std::string> all_operations() {
  std::vector<std::string> out;
  for (const auto& op : OperationRegistry::builtin().all()) out.push_back(op->name);
  return out;
}

class SynthEveryOperation : public ::testing::TestWithParam<std::string> {};

TEST_P(SynthEveryOperation, ReplayedSamplesGiveTheScriptsConstructionExactly) {
  const std::string& name = GetParam();
  auto it = cases().find(name);
  ASSERT_NE(it, cases().end()) << "no synthesis case for the operation '" << name << "': add one";
  const Script script = script_of(case_script(it->second), name);
  MemoryJournal journal;
  SynthResult r;
  try {
    r = synthesize(script, {}, journal);
  } catch (const ScriptError& e) {
    FAIL() << name << " line " << e.line() << ": " << e.what() << "\n" << case_script(it->second);
  }
  EXPECT_TRUE(r.exact);
  EXPECT_TRUE(r.notes.empty()) << r.notes.front();
  // Replaying the samples through a fresh layer gives the recorded commands and hashes.
  const LayerReplay replay = replay_samples(journal.records);
  ASSERT_EQ(command_text(replay.commands), command_text(commands_of(journal.records)));
  EXPECT_EQ(state_hash(*replay.construction), r.final_hash);
  // ... and the construction of the script (ids renamed).
  const auto expected = evaluate(script);
  const auto difference = compare_constructions(*expected, *replay.construction, r.ids);
  EXPECT_FALSE(difference) << *difference;
  // The operation was made from the PIP (or in point mode), not typed.
  bool made = false;
  for (const auto& c : replay.commands) made |= c.command["op"] == name;
  EXPECT_TRUE(made);
}

TEST_P(SynthEveryOperation, WithNoiseTheSameObjectsAreBuiltWithinTheNoise) {
  const std::string& name = GetParam();
  auto it = cases().find(name);
  ASSERT_NE(it, cases().end()) << "no synthesis case for the operation '" << name << "': add one";
  const Script script = script_of(case_script(it->second), name);
  SynthOptions o;
  o.noise = {.position = 0.0005, .rotation = 0.2, .latency = 0.015, .drop = 0.01};
  MemoryJournal journal;
  SynthResult r;
  try {
    r = synthesize(script, o, journal);
  } catch (const ScriptError& e) {
    FAIL() << name << " line " << e.line() << ": " << e.what();
  }
  const LayerReplay replay = replay_samples(journal.records);
  ASSERT_EQ(command_text(replay.commands), command_text(commands_of(journal.records)));
  const auto expected = evaluate(script);
  // The same objects (ops, kinds, defined or not) ...
  const auto structure = compare_constructions(*expected, *replay.construction, r.ids,
                                               {.absolute = 1e300, .relative = 0});
  EXPECT_FALSE(structure) << *structure;
  // ... with the free points within a few standard deviations of the jitter.
  for (const ObjectView& v : expected->objects())
    if (v.definition.op->name == "point") {
      const Vec3& a = std::get<PointValue>(*v.evaluation.value).point;
      const auto w = replay.construction->find(r.ids.at(v.definition.id));
      ASSERT_TRUE(w && w->evaluation.defined()) << v.definition.id;
      EXPECT_LT((std::get<PointValue>(*w->evaluation.value).point - a).norm(), 0.003)
          << v.definition.id;
    }
}

/// A field's default value as the script would write it.
nlohmann::json default_json(const FieldValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<int64_t>(&v)) return *i;
  if (const auto* b = std::get_if<bool>(&v)) return *b;
  if (const auto* t = std::get_if<std::string>(&v)) return *t;
  return nullptr;
}

TEST_P(SynthEveryOperation, AFieldGivenAtItsDefaultIsPerformedWhenItGivesTheSameObject) {
  const std::string& name = GetParam();
  const OperationSpec* op = OperationRegistry::builtin().find(name);
  auto it = cases().find(name);
  ASSERT_TRUE(op && it != cases().end());
  for (const FieldSpec& f : op->fields) {
    const nlohmann::json value = default_json(f.default_value);
    if (value.is_null()) continue;
    auto command = nlohmann::ordered_json::parse(it->second);
    command[f.name] = value;
    // The kernel may refuse the default given explicitly (degree 3 of a grid
    // of three rows: left out, it is lowered to 2); then there is no script.
    std::optional<Script> with_default;
    try {
      with_default = script_of(case_script(command.dump()), name);
    } catch (const ScriptError&) {
      continue;
    }
    command.erase(f.name);
    const Script left_out = script_of(case_script(command.dump()), name);
    // Whether the kernel makes the same object of both.
    const auto a = evaluate(*with_default), b = evaluate(left_out);
    std::map<std::string, std::string> same_ids;
    for (const ObjectView& o : b->objects()) same_ids[o.definition.id] = o.definition.id;
    const bool same = !compare_constructions(*a, *b, same_ids);
    MemoryJournal journal;
    try {
      const SynthResult r = synthesize(*with_default, {}, journal);
      EXPECT_TRUE(same) << name << "." << f.name << " = " << value << " was performed, but it is not what the PIP gives";
      EXPECT_TRUE(r.exact) << name << "." << f.name;
      const LayerReplay replay = replay_samples(journal.records);
      const auto difference = compare_constructions(*a, *replay.construction, r.ids);
      EXPECT_FALSE(difference) << name << "." << f.name << ": " << *difference;
    } catch (const ScriptError& e) {
      EXPECT_FALSE(same) << name << "." << f.name << " = " << value << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("'" + f.name + "'"), std::string::npos) << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, SynthEveryOperation, ::testing::ValuesIn(all_operations()),
                         [](const auto& info) { return info.param; });

TEST(SynthClosedLoop, AFieldThePipCannotGiveIsRefusedWithItsName) {
  // Degree 2 of four control points: the PIP always gives 3.
  const Script script = script_of(case_script(R"({"op":"bspline","id":"X","control":["Q1","Q2","Q3","Q4"],"degree":2})"));
  MemoryJournal journal;
  try {
    synthesize(script, {}, journal);
    FAIL() << "degree 2 was performed";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("'degree' of bspline cannot be given with pen and PIP"), std::string::npos)
        << e.what();
  }
}

TEST(SynthClosedLoop, EditingCommandsUndoRedoDeleteAndSlidersReplayExactly) {
  const Script script = script_of(R"(
{"op":"point","id":"A","at":[0,0,0]}
{"op":"point","id":"B","at":[0,0,0.4]}
{"op":"point","id":"P","at":[0.15,0,0]}
{"op":"line","id":"ax","through":["A","B"]}
{"op":"helix","id":"h","axis":"ax","point":"P","parameter":0.02}
{"op":"set","id":"h","angle":540}
{"op":"set","id":"h","parameter":-0.015}
{"op":"move","id":"P","to":[0.2,0.05,0.01]}
{"op":"undo"}
{"op":"undo"}
{"op":"redo"}
{"op":"point","id":"Q","at":[0.3,0.2,0.1]}
{"op":"delete","id":"Q"}
{"op":"move","id":"B","to":[0.05,0.0,0.45],"drag":"d1"}
{"op":"move","id":"B","to":[0.1,0.02,0.5],"drag":"d1"}
)");
  MemoryJournal journal;
  const SynthResult r = synthesize(script, {}, journal);
  EXPECT_TRUE(r.exact) << (r.notes.empty() ? "" : r.notes.front());
  ASSERT_NO_FATAL_FAILURE(expect_samples_replay_to_the_script(script, journal.records, r));
}

TEST(SynthClosedLoop, WithNoiseTheConstructionIsWithinTheNoise) {
  const Script script = script_of(R"(
{"op":"point","id":"A","at":[0,0,0]}
{"op":"point","id":"B","at":[0.3,0.05,0.1]}
{"op":"point","id":"C","at":[0.25,0.3,0]}
{"op":"point","id":"D","at":[0,0.35,0.2]}
{"op":"interpolate","id":"k","through":["A","B","C","D"]}
{"op":"point_on","id":"P","object":"k","near":[0.3,0.05,0.1]}
{"op":"frenet_frame","id":"F","curve":"k","point":"P"}
{"op":"circle","id":"c","through":["A","B","C"]}
{"op":"move","id":"C","to":[0.28,0.33,0.05]}
)");
  SynthOptions o;
  o.noise = {.position = 0.0005, .rotation = 0.2, .latency = 0.015, .drop = 0.01};
  o.seed = 7;
  MemoryJournal journal;
  const SynthResult r = synthesize(script, o, journal);
  EXPECT_FALSE(r.exact);
  const LayerReplay replay = replay_samples(journal.records);
  ASSERT_EQ(command_text(replay.commands), command_text(commands_of(journal.records)));
  const auto expected = evaluate(script);
  // Exactly, it differs (the clicks land beside the script's points) ...
  EXPECT_TRUE(compare_constructions(*expected, *replay.construction, r.ids));
  // ... within a few standard deviations of the jitter it agrees (the frame's
  // curvature and torsion amplify it, hence the relative part).
  const auto difference =
      compare_constructions(*expected, *replay.construction, r.ids, {.absolute = 0.004, .relative = 0.05});
  EXPECT_FALSE(difference) << *difference;
}

TEST(SynthClosedLoop, EveryAlternativeOfTheRegistryIsPerformedExactly) {
  // A circle by centre has its own button (op:circle:center); a sphere by a
  // point; helices by the parameter slider.
  const Script script = script_of(R"(
{"op":"point","id":"A","at":[0,0,0]}
{"op":"point","id":"B","at":[0.2,0,0]}
{"op":"point","id":"C","at":[0.1,0.15,0.05]}
{"op":"circle","id":"k","center":"A","point":"B","plane_point":"C"}
{"op":"circle","id":"k3","through":["A","B","C"]}
{"op":"move","id":"C","to":[0.12,0.18,0.0]}
)");
  MemoryJournal journal;
  const SynthResult r = synthesize(script, {}, journal);
  EXPECT_TRUE(r.exact);
  const LayerReplay replay = replay_samples(journal.records);
  const auto expected = evaluate(script);
  const auto difference = compare_constructions(*expected, *replay.construction, r.ids);
  EXPECT_FALSE(difference) << *difference;
  EXPECT_EQ(commands_of(journal.records)[3].command["center"], r.ids.at("A"));
}

TEST(SynthClosedLoop, LayersPartsFrenetToggleAndHeightGiveTheScriptsObjects) {
  // Performed with Layer +/-, To layer, Next, the Frenet toggle (a hidden
  // frame is shown again with its curve and point selected) and the
  // parameter slider for a height of 2 pi * 0.02.
  const Script script = script_of(R"(
{"op":"point","id":"A","at":[0,0,0]}
{"op":"point","id":"B","at":[0.2,0,0],"layer":2}
{"op":"point","id":"C","at":[0.2,0.2,0]}
{"op":"point","id":"D","at":[0.6,0,0]}
{"op":"point","id":"E","at":[0.7,0,0]}
{"op":"point","id":"G","at":[0.6,0.1,0]}
{"op":"circle","id":"k1","through":["A","B","C"]}
{"op":"circle","id":"k2","through":["D","E","G"]}
{"op":"common_tangent","id":"t","circles":["k1","k2"],"index":2}
{"op":"set","id":"t","index":3}
{"op":"set","id":"t","layer":4}
{"op":"point","id":"Z","at":[0,0.4,0.3]}
{"op":"line","id":"ax","through":["A","Z"]}
{"op":"helix","id":"h","axis":"ax","point":"C","height":0.12566370614359174}
{"op":"point_on","id":"X","object":"h","t":3.0}
{"op":"frenet_frame","id":"F","curve":"h","point":"X"}
{"op":"set","id":"F","visible":false}
{"op":"set","id":"F","visible":true}
)");
  MemoryJournal journal;
  const SynthResult r = synthesize(script, {}, journal);
  EXPECT_FALSE(r.exact);  // Next adds commands, the glued point is clicked at t = 3
  const LayerReplay replay = replay_samples(journal.records);
  ASSERT_EQ(command_text(replay.commands), command_text(commands_of(journal.records)));
  const auto expected = evaluate(script);
  const auto difference = compare_constructions(*expected, *replay.construction, r.ids,
                                                {.absolute = 1e-9, .relative = 1e-9});
  EXPECT_FALSE(difference) << *difference;
  for (const auto& [id, sid] : r.ids) {
    const auto a = expected->find(id)->definition.attributes;
    const auto b = replay.construction->find(sid)->definition.attributes;
    EXPECT_EQ(a.layer, b.layer) << id;
    EXPECT_EQ(a.visible, b.visible) << id;
  }
  std::size_t frenet_toggles = 0;
  for (const auto& rec : journal.records)
    if (const auto* e = std::get_if<journal::EventRecord>(&rec); e && e->key == "frenet") ++frenet_toggles;
  EXPECT_EQ(frenet_toggles, 2u);
}

TEST(SynthClosedLoop, EveryOperationHasACase) {
  for (const auto& op : OperationRegistry::builtin().all())
    EXPECT_TRUE(cases().count(op->name)) << op->name;
}

}  // namespace
