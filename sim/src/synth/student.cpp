#include "synth/student.h"

#include <algorithm>
#include <cmath>

#include "c3d/core/errors.h"
#include "c3d/core/interaction/desktop_rig.h"
#include "c3d/core/interaction/input_mapping.h"
#include "c3d/core/scene_writer.h"
#include "synth/pointing.h"

namespace c3d::sim::synth::detail {

using interaction::SliderSpec;
using nlohmann::ordered_json;

namespace {

const SliderSpec* slider_of(const std::string& field) {
  for (const SliderSpec& s : interaction::slider_specs())
    if (s.field == field) return &s;
  return nullptr;
}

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

/// object_to_json without what may differ between two namings of one construction.
ordered_json comparable(const Construction& c, const ObjectView& o) {
  ordered_json j = object_to_json(c, o);
  j.erase("id");
  j.erase("reason");  // names the inputs by id
  return j;
}

std::string describe(const ordered_json& j) { return j.dump(); }

constexpr int kAttempts = 3;

}  // namespace

Student::Student(Performer& performer, const SynthOptions& options)
    : p_(performer), opt_(options), exact_(!options.noise.any() && !options.desktop) {}

std::string Student::session_id(std::size_t line, const std::string& script_id) const {
  auto it = ids_.find(script_id);
  if (it == ids_.end()) fail(line, "internal: no session object for '" + script_id + "'");
  return it->second;
}

void Student::approximate(std::size_t line, const std::string& why) {
  notes_.push_back("line " + std::to_string(line) + ": " + why);
  exact_ = false;
}

void Student::fail(std::size_t line, const std::string& why) const { throw ScriptError(line, why); }

std::size_t Student::issued_since(std::size_t before) const {
  return p_.result().command_records.size() - before;
}

// --- on the PIP

void Student::show_button(int64_t user, const std::string& widget) {
  if (p_.widget(user, widget)) return;
  const interaction::PipLayout& layout = layer().layout();
  std::optional<Menu> menu;
  for (Menu m : layout.bar())
    for (const auto& b : layout.buttons(m))
      if (b.name == widget) menu = m;
  if (!menu && widget.starts_with("slider:")) menu = Menu::Transform;
  if (!menu && widget.starts_with("tool:")) menu = Menu::Tools;
  if (!menu) throw ScriptError(0, "internal: no menu holds '" + widget + "'");
  const std::string tab = "tab:" + std::string(menu_name(*menu));
  const auto& bar = layout.bar();
  const int n = static_cast<int>(bar.size());
  const int index = static_cast<int>(std::find(bar.begin(), bar.end(), *menu) - bar.begin());
  for (int attempt = 0; attempt < 2 * n && !p_.widget(user, tab); ++attempt) {
    // Scroll the shorter way round.
    const int offset = layer().view(user).menu_offset;
    int right = 0, left = 0;
    while (((index - (offset + right)) % n + n) % n >= interaction::PanelGeometry::kVisibleMenus)
      ++right;
    while (((index - (offset - left)) % n + n) % n >= interaction::PanelGeometry::kVisibleMenus)
      ++left;
    p_.press_widget(user, right <= left ? "menu_right" : "menu_left");
  }
  for (int attempt = 0; attempt < kAttempts && !p_.widget(user, widget); ++attempt)
    p_.press_widget(user, tab);
  if (!p_.widget(user, widget))
    throw ScriptError(0, "the student could not open the menu of '" + widget + "'");
}

void Student::press(int64_t user, const std::string& widget) {
  show_button(user, widget);
  p_.press_widget(user, widget);
}

void Student::set_point_mode(int64_t user, bool on) {
  for (int a = 0; a < kAttempts && layer().view(user).point_mode != on; ++a)
    p_.press_widget(user, "sys:point");
}

void Student::deselect(int64_t user) {
  for (int a = 0; a < kAttempts; ++a) {
    const auto v = layer().view(user);
    if (v.selection.empty() && v.row_ends.empty()) return;
    p_.press_widget(user, "sys:deselect");
  }
}

void Student::click_object(std::size_t line, int64_t user, const std::string& id) {
  const auto tip = tip_for(p_, user, id);
  if (!tip) {
    std::string name = id;
    for (const auto& [script_id, session_id] : ids_)
      if (session_id == id) name = script_id;
    fail(line, "the pen cannot point at '" + name +
                   "': other objects are always nearer (a point at the same place?)");
  }
  p_.click(user, *tip);
}

void Student::select(std::size_t line, int64_t user, const std::vector<std::string>& ids,
                     const std::vector<std::size_t>& rows) {
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    auto v = layer().view(user);
    if (v.selection == ids && v.row_ends == rows) return;
    const bool prefix = v.selection.size() <= ids.size() &&
                        std::equal(v.selection.begin(), v.selection.end(), ids.begin()) &&
                        v.row_ends.empty();
    if (!prefix) deselect(user);
    set_point_mode(user, false);
    for (std::size_t i = layer().view(user).selection.size(); i < ids.size(); ++i) {
      click_object(line, user, ids[i]);
      if (std::find(rows.begin(), rows.end(), i + 1) != rows.end()) p_.press_widget(user, "sys:row");
    }
  }
  const auto v = layer().view(user);
  if (v.selection != ids || v.row_ends != rows) {
    std::string got;
    for (const auto& s : v.selection) got += (got.empty() ? "" : ", ") + s;
    fail(line, "selecting the inputs by pointing failed (selected: " + got + ")");
  }
}

void Student::set_slider(std::size_t line, int64_t user, const std::string& field, double value) {
  const SliderSpec* s = slider_of(field);
  if (!s) fail(line, "internal: no slider '" + field + "'");
  const int64_t step = s->step_of(value);
  if (!p_.desktop() && s->value(step) != value)
    fail(line, "the " + field + " slider cannot give " + ordered_json(value).dump() + " (steps of " +
                   ordered_json(s->value(1) - s->value(0)).dump() + " " + s->unit + " from " +
                   ordered_json(s->value(s->min_step)).dump() + " to " +
                   ordered_json(s->value(s->max_step)).dump() + ")");
  const double fraction = double(step - s->min_step) / double(s->max_step - s->min_step);
  for (int a = 0; a < kAttempts; ++a) {
    const auto v = layer().view(user);
    auto it = v.slider_values.find(field);
    if (it != v.slider_values.end() && (it->second == s->value(step) || (p_.desktop() && a > 0)))
      return;
    show_button(user, "slider:" + field);
    p_.press_slider(user, "slider:" + field, fraction);
  }
  if (layer().view(user).slider_values.at(field) != s->value(step))
    approximate(line, field + " slider set to " +
                          ordered_json(layer().view(user).slider_values.at(field)).dump());
}

void Student::set_active_layer(int64_t user, int64_t target) {
  const int64_t n = layer().options().max_layer + 1;
  for (int a = 0; a < 2 * n && layer().view(user).active_layer != target; ++a) {
    const int64_t cur = layer().view(user).active_layer;
    const int64_t up = ((target - cur) % n + n) % n;
    p_.press_widget(user, up <= n - up ? "sys:layer_next" : "sys:layer_prev");
  }
}

// --- commands

void Student::perform(const ScriptCommand& sc, int64_t user) {
  const std::string op = sc.command.value("op", "");
  if (op == "set" && sc.command.contains("drag")) return animate(sc, user);
  if (op == "set") return set(sc, user);
  if (op == "delete") return erase(sc, user);
  if (op == "undo" || op == "redo") return history(sc, user, op == "undo");
  if (op == "move") return drag({sc}, user);
  if (op == "point" || op == "point_on") return create_point(sc, user);
  if (op == "define_tool") return define_tool(sc, user);
  if (const UserTool* tool = reference_.find_tool(op)) return apply_tool(sc, user, *tool);
  create(sc, user);
}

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

namespace {

std::optional<Vec3> bbox_center(const Construction& c, const std::string& id) {
  auto o = c.find(id);
  if (!o || !o->evaluation.defined()) return std::nullopt;
  const ordered_json j = object_to_json(c, *o);
  if (!j.contains("bbox") || !j["bbox"].is_array()) return std::nullopt;
  const auto& b = j["bbox"];
  return Vec3((b[0][0].get<double>() + b[1][0].get<double>()) / 2,
              (b[0][1].get<double>() + b[1][1].get<double>()) / 2,
              (b[0][2].get<double>() + b[1][2].get<double>()) / 2);
}

}  // namespace

void Student::follow_reference_part(std::size_t line, int64_t user, const std::string& sid,
                                    const std::string& script_id) {
  // Away from the script's exact positions (noise, the desktop grid) the parts
  // of an intersection may come in another order: the student presses Next
  // until the part is the one the script means.
  auto close = [&] {
    const auto a = bbox_center(session(), sid), b = bbox_center(reference_, script_id);
    return !a || !b || (*a - *b).norm() < 0.03;
  };
  if (close()) return;
  select(line, user, {sid});
  for (int k = 0; k < 8 && !close(); ++k) p_.press_widget(user, "sys:next");
  deselect(user);
  approximate(line, "the parts come in another order here: Next chose the script's part");
}

void Student::drag(const std::vector<ScriptCommand>& moves, int64_t user) {
  const std::size_t line = moves.front().line;
  const std::string sid = session_id(line, moves.front().command["id"].get<std::string>());
  auto o = session().find(sid);
  if (!o || !o->evaluation.defined())
    fail(line, "'" + moves.front().command["id"].get<std::string>() +
                   "' cannot be dragged: it is not defined now");
  const Vec3 p0 = std::get<PointValue>(*o->evaluation.value).point;
  for (const auto& m : moves) reference_.apply(nlohmann::json(m.command));

  set_point_mode(user, false);
  const auto tip0 = tip_for(p_, user, sid);
  if (!tip0) fail(line, "the pen cannot point at '" + sid + "' to drag it");
  // The layer moves the point to tip + (p0 - tip0): find the tip that gives
  // the script's target exactly (tip0 is p0 itself wherever the pen picks it
  // there; then the tip is the target).
  const Vec3 offset = p0 - *tip0;
  std::vector<Vec3> path;
  for (const auto& m : moves) {
    const auto& to = m.command["to"];
    const Vec3 target(to[0].get<double>(), to[1].get<double>(), to[2].get<double>());
    Vec3 tip = target - offset;
    bool hit = true;
    for (int c = 0; c < 3; ++c) {
      int k = 0;
      for (; k < 64; ++k) {
        const double got = tip[c] + offset[c];
        if (got == target[c]) break;
        tip[c] = std::nextafter(tip[c], got < target[c] ? INFINITY : -INFINITY);
      }
      hit &= k < 64;
    }
    if (!hit) approximate(m.line, "the drag ends within a rounding error of the script's target");
    path.push_back(tip);
  }
  // A drag starts once the tip has moved more than the threshold: a small
  // move goes out and back.
  const double threshold = layer().options().drag_threshold;
  if ((path.front() - *tip0).norm() <= 2 * threshold) {
    Vec3 d = path.front() - *tip0;
    d = d.norm() > 1e-9 ? d.normalized() : Vec3::UnitX();
    path.insert(path.begin(), *tip0 + 4 * threshold * d);
  }
  for (const Vec3& t : path)
    if (p_.at_any_pip(t)) fail(line, "the drag would pass over the student's PIP");
  const std::size_t before = p_.result().command_records.size();
  p_.drag(user, *tip0, path);
  if (issued_since(before) == 0) fail(line, "dragging '" + sid + "' issued no move");
  check(line, moves.front().command["id"].get<std::string>());
}

void Student::set(const ScriptCommand& sc, int64_t user) {
  const ordered_json& cmd = sc.command;
  const std::string script_id = cmd["id"];
  const std::string sid = session_id(sc.line, script_id);
  const ObjectView o = *session().find(sid);
  const OperationSpec& op = *o.definition.op;
  reference_.apply(nlohmann::json(cmd));
  std::size_t fields = 0;
  for (const auto& [key, value] : cmd.items()) {
    if (key == "op" || key == "id") continue;
    ++fields;
    const std::size_t before = p_.result().command_records.size();
    if (slider_of(key) || key == "height") {
      double v = value.get<double>();
      std::string field = key;
      if (key == "height") {
        field = "parameter";
        v /= 2 * M_PI;
      }
      deselect(user);
      select(sc.line, user, {sid});
      set_slider(sc.line, user, field, v);
    } else if (key == "index") {
      const int i = op.field_index("index");
      const auto size = static_cast<int64_t>(op.fields[i].max) + 1;
      const int64_t* cur = std::get_if<int64_t>(&o.definition.fields[i]);
      const int64_t k = ((value.get<int64_t>() - (cur ? *cur : 0)) % size + size) % size;
      deselect(user);
      select(sc.line, user, {sid});
      for (int64_t j = 0; j < k; ++j) p_.press_widget(user, "sys:next");
      if (k != 1) approximate(sc.line, "index reached with " + std::to_string(k) + " presses of Next");
    } else if (key == "visible" && op.name == "frenet_frame") {
      if (value.get<bool>() == o.definition.attributes.visible)
        approximate(sc.line, "the frame is already " + std::string(value.get<bool>() ? "shown" : "hidden"));
      else {
        // The Frenet toggle with the frame's curve and point selected (a
        // hidden frame cannot be pointed at).
        const Ref* curve = std::get_if<Ref>(&o.definition.fields[op.field_index("curve")]);
        const Ref* point = std::get_if<Ref>(&o.definition.fields[op.field_index("point")]);
        if (!curve || !point) fail(sc.line, "internal: a frame without curve and point");
        deselect(user);
        select(sc.line, user, {session().id_of_slot(curve->slot), session().id_of_slot(point->slot)});
        p_.press_widget(user, "sys:frenet");
        deselect(user);
      }
    } else if (key == "layer") {
      set_active_layer(user, value.get<int64_t>());
      deselect(user);
      select(sc.line, user, {sid});
      p_.press_widget(user, "sys:layer_assign");
    } else {
      fail(sc.line, "'set " + key + "' cannot be done with pen and PIP (sliders: parameter, "
                    "angle; Next: index; Frenet: visible of a frame; To layer: layer)");
    }
    if (issued_since(before) != 1)
      approximate(sc.line, "'set " + key + "' took " + std::to_string(issued_since(before)) +
                               " commands on the PIP");
  }
  if (fields > 1) approximate(sc.line, "one command per field on the PIP");
  deselect(user);
  check(sc.line, script_id);
}

void Student::erase(const ScriptCommand& sc, int64_t user) {
  const std::string sid = session_id(sc.line, sc.command["id"].get<std::string>());
  reference_.apply(nlohmann::json(sc.command));
  deselect(user);
  select(sc.line, user, {sid});
  const std::size_t before = p_.result().command_records.size();
  p_.press_widget(user, "sys:delete");
  if (issued_since(before) != 1) fail(sc.line, "Delete did not delete: " + layer().view(user).status);
  check(sc.line, "");
}

void Student::history(const ScriptCommand& sc, int64_t user, bool undo) {
  reference_.apply(nlohmann::json(sc.command));
  const std::size_t before = p_.result().command_records.size();
  p_.press_widget(user, undo ? "sys:undo" : "sys:redo");
  if (issued_since(before) != 1)
    fail(sc.line, std::string(undo ? "Undo" : "Redo") + " did nothing: " + layer().view(user).status);
  check(sc.line, "");
}

// --- checks

void Student::check(std::size_t line, const std::string& script_id) {
  if (session().size() != reference_.size())
    fail(line, "the session holds " + std::to_string(session().size()) +
                   " objects after this command, the script " + std::to_string(reference_.size()));
  if (!exact_) return;
  if (script_id.empty()) return check_all(line);
  auto r = reference_.find(script_id);
  auto it = ids_.find(script_id);
  if (!r || it == ids_.end()) return;
  auto s = session().find(it->second);
  if (!s) fail(line, "internal: the session lost '" + it->second + "'");
  const ordered_json a = comparable(session(), *s), b = comparable(reference_, *r);
  if (a != b)
    fail(line, "performed with pen and PIP this gives " + a.dump() + " instead of " + b.dump());
}

void Student::check_all(std::size_t line) const {
  const auto refs = reference_.objects();
  const auto mine = p_.layer().construction().objects();
  if (refs.size() != mine.size())
    fail(line, "the session holds " + std::to_string(mine.size()) + " objects, the script " +
                   std::to_string(refs.size()));
  if (!exact_) return;
  for (std::size_t i = 0; i < refs.size(); ++i) {
    auto it = ids_.find(refs[i].definition.id);
    if (it == ids_.end() || it->second != mine[i].definition.id)
      fail(line, "object " + std::to_string(i + 1) + " of the session is not the script's '" +
                     refs[i].definition.id + "'");
    const ordered_json a = comparable(p_.layer().construction(), mine[i]),
                       b = comparable(reference_, refs[i]);
    if (a != b)
      fail(line, "'" + refs[i].definition.id + "' is " + a.dump() + " in the session, " + b.dump() +
                     " in the script");
  }
}

}  // namespace c3d::sim::synth::detail
