// The student creating objects: points by clicking (or on the desktop grid),
// every other operation by its menu button, its inputs selected and its
// sliders set, with what the PIP implies left out of the comparison.
#include <algorithm>
#include <cmath>

#include "c3d/core/errors.h"
#include "c3d/core/interaction/desktop_rig.h"
#include "c3d/core/interaction/input_mapping.h"
#include "c3d/core/scene_writer.h"
#include "synth/pointing.h"
#include "synth/student.h"
#include "synth/student_gestures.h"

namespace c3d::sim::synth::detail {

using interaction::SliderSpec;
using nlohmann::ordered_json;

namespace {

/// A slider whose value a new object takes (not the scale slider, which only sets).
const SliderSpec* creating_slider_of(const std::string& field) {
  const SliderSpec* s = slider_of(field);
  return s && s->fills_new_objects ? s : nullptr;
}

/// The value a field has when a command leaves it out, as a number (the
/// registry's default). The PIP always gives a slider's value, so for a slider
/// field the script leaves out the student sets the slider to it.
std::optional<double> number_default(const FieldSpec& f) {
  if (const auto* d = std::get_if<double>(&f.default_value)) return *d;
  if (const auto* i = std::get_if<int64_t>(&f.default_value)) return static_cast<double>(*i);
  return std::nullopt;
}

/// Whether pen and PIP can give the field a value of the script's: references
/// by selecting, sliders, the height through the parameter slider, a part's
/// index with Next.
bool pip_gives(const OperationSpec& op, const FieldSpec& f) {
  switch (f.type) {
    case FieldType::Ref:
    case FieldType::RefList:
    case FieldType::RefGrid:
    case FieldType::RefOrName:
      return true;
    case FieldType::Number:
    case FieldType::Integer:
      return creating_slider_of(f.name) || (f.name == "height" && slider_of("parameter") && op.field("parameter")) ||
             (f.name == "index" && f.settable);
    default:
      return false;
  }
}

/// Whether two evaluations are the same object: the same kind and value
/// fields to the bit, or both undefined for the same reason.
bool same_evaluation(const Evaluation& a, const Evaluation& b) {
  if (a.kind != b.kind || a.defined() != b.defined()) return false;
  if (!a.defined()) return a.reason == b.reason;
  ordered_json ja = ordered_json::object(), jb = ordered_json::object();
  value_to_json(*a.value, ja);
  value_to_json(*b.value, jb);
  return ja.dump() == jb.dump();
}

bool has_slider_field(const ObjectView& o) {
  for (const SliderSpec& s : interaction::slider_specs()) {
    if (!s.fills_new_objects) continue;
    const int i = o.definition.op->field_index(s.field);
    if (i >= 0 && o.definition.op->fields[i].settable) return true;
  }
  return false;
}

std::string describe(const ordered_json& j) { return j.dump(); }

}  // namespace

void Student::create_point(const ScriptCommand& sc, int64_t user) {
  const ordered_json& cmd = sc.command;
  if (cmd.contains("color")) fail(sc.line, "a colour cannot be given with pen and PIP");
  if (cmd.contains("visible") && !cmd["visible"].get<bool>())
    fail(sc.line, "an invisible point cannot be made with pen and PIP");
  const CommandOutcome ref = reference_.apply(nlohmann::json(cmd));
  const Vec3 expected = std::get<PointValue>(*reference_.find(ref.id)->evaluation.value).point;
  set_active_layer(user, cmd.value("layer", int64_t(0)));

  Vec3 at;
  if (cmd["op"] == "point") {
    at = Vec3(cmd["at"][0].get<double>(), cmd["at"][1].get<double>(), cmd["at"][2].get<double>());
    // Nothing selected that a click could glue the point to.
    for (const auto& id : layer().view(user).selection)
      if (auto o = session().find(id); o && (kCurveKinds | kSurfaceKinds).contains(o->evaluation.kind)) {
        deselect(user);
        break;
      }
  } else {
    const std::string object = session_id(sc.line, cmd["object"].get<std::string>());
    select(sc.line, user, {object});
    // Click at `near` when the pen glues there (then the command is the
    // script's); else at the point itself, which gives the same point up to
    // the kernel's nearest-point tolerance.
    at = expected;
    bool clicked_at_near = false;
    if (cmd.contains("near")) {
      const Vec3 near(cmd["near"][0].get<double>(), cmd["near"][1].get<double>(),
                      cmd["near"][2].get<double>());
      if ((near - expected).norm() <= 0.6 * layer().options().pick_radius) {
        at = near;
        clicked_at_near = true;
      }
    }
    if (!clicked_at_near)
      approximate(sc.line, "the glued point is clicked at the point itself, not at the script's "
                           "'near' or parameter");
  }
  const bool glued = cmd["op"] == "point_on";
  const std::string object = glued ? session_id(sc.line, cmd["object"].get<std::string>()) : "";
  if (p_.desktop()) at = desktop_point_place(sc.line, user, at, object);
  if (p_.at_any_pip(at)) fail(sc.line, "the point is where the student holds the PIP");
  const std::size_t before = p_.result().command_records.size();
  for (int a = 0; a < kAttempts; ++a) {
    set_point_mode(user, true);
    p_.click(user, at);
    if (issued_since(before) > 0) break;
  }
  if (issued_since(before) != 1)
    fail(sc.line, "clicking in point mode did not make one point (" +
                      layer().view(user).status + ")");
  const ordered_json& made = p_.result().command_records.back().command;
  if (made["op"] != cmd["op"] || (glued && made["object"] != object))
    fail(sc.line, "clicking in point mode made " + made.dump() + ", not a point " +
                      (glued ? "glued to '" + cmd["object"].get<std::string>() + "'" : "in space"));
  ids_[ref.id] = session().objects().back().definition.id;
  check(sc.line, ref.id);
}

Vec3 Student::desktop_point_place(std::size_t line, int64_t user, const Vec3& at,
                                  const std::string& object) {
  // The virtual pen's grid points around the target, nearest first: the first
  // whose point is clear of every existing point (a point on top of another
  // could never be picked again) and, for a glued point, near its object.
  const double s = interaction::DesktopRig::kStep;
  const Vec3 base = p_.reachable(user, at);
  std::vector<Vec3> grid;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) grid.push_back(base + Vec3(i, j, k) * s);
  std::stable_sort(grid.begin(), grid.end(), [&](const Vec3& a, const Vec3& b) {
    return (a - at).norm() < (b - at).norm();
  });
  for (const Vec3& g : grid) {
    Vec3 point = g;
    if (!object.empty()) {
      try {
        const Evaluation e = session().preview(
            nlohmann::json{{"op", "point_on"}, {"object", object}, {"near", {g.x(), g.y(), g.z()}}});
        if (!e.defined()) continue;
        point = std::get<PointValue>(*e.value).point;
      } catch (const Error&) {
        continue;
      }
      if ((point - g).norm() > 0.7 * layer().options().pick_radius) continue;
    }
    bool clear = true;
    for (const ObjectView& o : session().objects())
      if (o.evaluation.defined())
        if (const auto* p = std::get_if<PointValue>(&*o.evaluation.value))
          clear &= (p->point - point).norm() >= 0.006;
    if (clear && !p_.at_any_pip(g)) return g;
  }
  fail(line, "the virtual pen's grid has no free place for this point near its target");
}

ordered_json Student::without_fields_the_pip_implies(const OperationSpec& op, const ordered_json& cmd) const {
  ordered_json out = cmd;
  for (const FieldSpec& f : op.fields) {
    if (f.required || !out.contains(f.name) || pip_gives(op, f)) continue;
    ordered_json left_out = out;
    left_out.erase(f.name);
    try {
      if (same_evaluation(reference_.preview(nlohmann::json(out)), reference_.preview(nlohmann::json(left_out))))
        out = std::move(left_out);
    } catch (const Error&) {
      // A command the kernel rejects either way: refused below, with the field named.
    }
  }
  return out;
}

void Student::create(const ScriptCommand& sc, int64_t user) {
  const std::string name = sc.command["op"];
  const OperationSpec* op = session().registry().find(name);
  if (!op) fail(sc.line, "unknown operation '" + name + "'");
  // A field that pen and PIP cannot set but that says what they give anyway
  // (a bspline's "degree": 3 with four control points) is left out.
  const ordered_json cmd = without_fields_the_pip_implies(*op, sc.command);
  if (cmd.contains("color")) fail(sc.line, "a colour cannot be given with pen and PIP");
  if (cmd.contains("visible") && !cmd["visible"].get<bool>())
    fail(sc.line, "an invisible object cannot be made with pen and PIP");

  // The inputs to select, in declaration order, and the values of the sliders.
  std::vector<std::string> selection;
  std::vector<std::size_t> rows;
  std::map<std::string, double, std::less<>> sliders;
  std::optional<std::string> choice;
  std::optional<int64_t> index;
  ordered_json expected = {{"op", name}};  // the command the PIP is to build
  for (const FieldSpec& f : op->fields) {
    if (!cmd.contains(f.name)) continue;
    const auto& v = cmd[f.name];
    switch (f.type) {
      case FieldType::Ref:
        selection.push_back(session_id(sc.line, v));
        expected[f.name] = selection.back();
        break;
      case FieldType::RefList: {
        ordered_json ids = ordered_json::array();
        for (const auto& r : v) {
          selection.push_back(session_id(sc.line, r));
          ids.push_back(selection.back());
        }
        expected[f.name] = ids;
        break;
      }
      case FieldType::RefGrid: {
        ordered_json grid = ordered_json::array();
        for (std::size_t r = 0; r < v.size(); ++r) {
          ordered_json row = ordered_json::array();
          for (const auto& id : v[r]) {
            selection.push_back(session_id(sc.line, id));
            row.push_back(selection.back());
          }
          grid.push_back(row);
          if (r + 1 < v.size()) rows.push_back(selection.size());
        }
        expected[f.name] = grid;
        break;
      }
      case FieldType::RefOrName:
        if (std::find(f.choices.begin(), f.choices.end(), v.get<std::string>()) != f.choices.end()) {
          choice = v.get<std::string>();
          expected[f.name] = *choice;
        } else {
          selection.push_back(session_id(sc.line, v));
          expected[f.name] = selection.back();
        }
        break;
      case FieldType::Number:
      case FieldType::Integer:
        if (creating_slider_of(f.name)) {
          sliders[f.name] = v.get<double>();
        } else if (f.name == "height" && slider_of("parameter") && op->field("parameter")) {
          const double c = v.get<double>() / (2 * M_PI);
          const SliderSpec* s = slider_of("parameter");
          if (s->value(s->step_of(c)) != c)
            fail(sc.line, "height " + v.dump() + " is parameter " + ordered_json(c).dump() +
                              ", which the parameter slider cannot give exactly (steps of 0.001)");
          sliders["parameter"] = c;
        } else if (f.name == "index" && f.settable) {
          index = v.get<int64_t>();
        } else {
          fail(sc.line, "'" + f.name + "' of " + name +
                            " cannot be given with pen and PIP (it is built from selected "
                            "objects and the sliders only)");
        }
        break;
      default:
        fail(sc.line, "'" + f.name + "' of " + name + " cannot be given with pen and PIP");
    }
  }
  // Slider fields the script leaves out take the language's default.
  for (const SliderSpec& s : interaction::slider_specs()) {
    const FieldSpec* f = op->field(s.field);
    if (!s.fills_new_objects || !f || sliders.count(s.field)) continue;
    if (auto d = number_default(*f)) sliders[s.field] = *d;
  }
  for (const FieldSpec& f : op->fields)
    if (sliders.count(f.name)) expected[f.name] = sliders[f.name];

  // What the PIP will build from this selection: it must be the script's command.
  interaction::MappingInput in;
  for (const auto& id : selection)
    in.selection.push_back({id, session().find(id)->evaluation.kind});
  in.row_ends = rows;
  for (const auto& [k, v] : layer().view(user).slider_values)
    if (creating_slider_of(k)) in.values[k] = v;
  for (const auto& [k, v] : sliders) in.values[k] = v;
  in.choice = choice;
  std::optional<std::string> alternative;
  for (const std::string& a : interaction::alternative_buttons(*op))
    if (cmd.contains(a)) alternative = a;
  in.alternative = alternative;
  const interaction::MappingResult m = interaction::map_selection(*op, in);
  if (!m.command) fail(sc.line, "the PIP cannot build this from its inputs: " + m.error);
  if (*m.command != expected)
    fail(sc.line, "the PIP cannot build this command: selecting its inputs in order gives " +
                      describe(*m.command) + " instead of " + describe(expected));

  const CommandOutcome ref = reference_.apply(nlohmann::json(cmd));
  const std::string button =
      "op:" + name + (choice ? ":" + *choice : alternative ? ":" + *alternative : std::string());

  // Sliders first, with nothing selected that they would change.
  for (const auto& id : layer().view(user).selection)
    if (auto o = session().find(id); o && has_slider_field(*o)) {
      deselect(user);
      break;
    }
  for (const auto& [field, value] : sliders) set_slider(sc.line, user, field, value);
  set_active_layer(user, cmd.value("layer", int64_t(0)));
  select(sc.line, user, selection, rows);
  for (const auto& [field, value] : sliders)
    if (layer().view(user).slider_values.at(field) != value && !p_.desktop())
      fail(sc.line, "selecting the inputs moves the " + field +
                        " slider to their value: the PIP cannot build this command");
  const std::size_t before = p_.result().command_records.size();
  const std::size_t objects_before = session().size();
  press(user, button);
  if (issued_since(before) != 1 || session().size() != objects_before + 1)
    fail(sc.line, "pressing '" + button + "' made no object: " + layer().view(user).status);
  const std::string sid = session().objects().back().definition.id;
  ids_[ref.id] = sid;
  if (index && *index != 0) {
    // The part of an intersection or the common tangent: Next, as often as needed.
    select(sc.line, user, {sid});
    const int i = op->field_index("index");
    const auto size = static_cast<int64_t>(op->fields[i].max) + 1;
    for (int64_t k = 0; k < *index % size; ++k) p_.press_widget(user, "sys:next");
    deselect(user);
    approximate(sc.line, "index " + std::to_string(*index) + " is reached with Next (" +
                             std::to_string(*index) + " more commands)");
  }
  if (!exact_ && op->field("index") && op->field("index")->settable)
    follow_reference_part(sc.line, user, sid, ref.id);
  check(sc.line, ref.id);
}

}  // namespace c3d::sim::synth::detail
