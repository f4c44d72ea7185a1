// A script's animation: `set` of a glued point's `t` or of a slider field
// with a "drag" token, to the end of its range, performed as a student
// would: the slider pressed at its value (so it is the one that runs), the
// object selected, Run once, and the pen resting on the panel until the run
// ends. The run's last set is the range's end exactly, so the session's
// construction is the script's.
#include <cmath>

#include "synth/student.h"

namespace c3d::sim::synth::detail {

using nlohmann::ordered_json;

namespace {

/// Longest a run may take (the PIP runs a whole range in 4 s).
constexpr double kMaxRunSeconds = 10;

}  // namespace

void Student::animate(const ScriptCommand& sc, int64_t user) {
  const ordered_json& cmd = sc.command;
  const std::string script_id = cmd["id"];
  const std::string sid = session_id(sc.line, script_id);
  std::string field;
  double value = 0;
  for (const auto& [key, v] : cmd.items()) {
    if (key == "op" || key == "id" || key == "drag") continue;
    if (!field.empty()) fail(sc.line, "an animation runs one field ('" + field + "' and '" + key + "' given)");
    if (!v.is_number()) fail(sc.line, "an animation's '" + key + "' must be a number");
    field = key;
    value = v.get<double>();
  }
  const ObjectView o = *session().find(sid);
  const OperationSpec& op = *o.definition.op;
  const interaction::SliderSpec* slider = nullptr;
  for (const auto& s : interaction::slider_specs())
    if (s.field == field) slider = &s;
  double end = 0;
  if (field == "t" && op.name == "point_on") {
    const Ref* object = std::get_if<Ref>(&o.definition.fields[op.field_index("object")]);
    const auto carrier = object ? session().find(session().id_of_slot(object->slot)) : std::nullopt;
    const CurvePtr curve = carrier && carrier->evaluation.defined() ? as_curve(*carrier->evaluation.value) : nullptr;
    if (!curve || curve->is_unbounded())
      fail(sc.line, "'" + script_id + "' is not glued to a bounded curve: its t cannot run");
    end = curve->last_parameter();
  } else if (slider && op.field_index(field) >= 0 && op.fields[op.field_index(field)].settable) {
    end = slider->value(slider->max_step);
    // The slider pressed at its own value with nothing selected: it becomes
    // the one that runs, and no object changes.
    deselect(user);
    const double now = layer().view(user).slider_values.at(field);
    const double fraction =
        double(slider->step_of(now) - slider->min_step) / double(slider->max_step - slider->min_step);
    show_button(user, "slider:" + field);
    p_.press_slider(user, "slider:" + field, fraction);
  } else {
    fail(sc.line, "an animation ('set' with \"drag\") runs a glued point's t or a slider's field "
                  "(parameter, angle) of '" + script_id + "', not '" + field + "'");
  }
  if (!(std::abs(value - end) <= 1e-12 * std::max(1.0, std::abs(end))))
    fail(sc.line, "pen and PIP run an animation once to the end of its range: '" + field + "' must be " +
                      ordered_json(end).dump() + " (Run once), not " + ordered_json(value).dump());
  reference_.apply(nlohmann::json(cmd));
  deselect(user);
  select(sc.line, user, {sid});
  p_.press_widget(user, "sys:animate_once");
  if (!layer().view(user).animating)
    fail(sc.line, "Run once did not start: " + layer().view(user).status);
  for (double waited = 0; waited < kMaxRunSeconds && layer().view(user).animating; waited += 0.25)
    p_.dwell(user, 0.25);
  if (layer().view(user).animating) fail(sc.line, "the animation did not end within 10 s");
  deselect(user);
  check(sc.line, script_id);
}

}  // namespace c3d::sim::synth::detail
