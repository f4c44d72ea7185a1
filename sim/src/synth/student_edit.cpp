// The student editing: dragging points, setting fields with sliders,
// deleting, undo and redo, and pressing Next until an intersection is the
// script's part.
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

}  // namespace c3d::sim::synth::detail
