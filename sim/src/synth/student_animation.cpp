// A script's animation: `set` of a glued point's `t` or of a slider field
// with a "drag" token, performed as a student would: the speed set with
// Slower / Faster, the slider pressed at its value (so it is the one that
// runs), the object selected, then
// - once (the default): Run once, the pen resting until the run ends; the
//   run's last set is the range's end exactly, so the session's construction
//   is the script's;
// - back and forth: Animate, the pen held over Animate until the run has
//   reached the range's end, turned and come back to the script's value, then
//   Animate pressed again. A run stops at a sample, so the value the session
//   reaches is the run's closed form at that sample's time, within one
//   sample's run of the script's: the reference takes the session's value
//   (and a note says by how much it differs), so the rest stays comparable.
// The token names the run: "<name>[ once|bounce][ x<factor>]", the factor a
// power of two from 1/8 to 8 (the PIP's speeds: the whole range in 4 / factor s).
#include <cmath>
#include <sstream>

#include <functional>

#include "c3d/core/interaction/animation.h"
#include "synth/student.h"

namespace c3d::sim::synth::detail {

using nlohmann::ordered_json;

namespace {

struct RunSpec {
  interaction::AnimationMode mode = interaction::AnimationMode::Once;
  int speed_exponent = 0;  // the whole range in 4 / 2^k s
};

/// The run a script's drag token describes (see the top of the file).
RunSpec parse_run(const std::string& token, const std::function<void(const std::string&)>& fail) {
  RunSpec r;
  std::istringstream words(token);
  std::string word;
  words >> word;  // the run's name
  while (words >> word) {
    if (const auto mode = interaction::parse_animation_mode(word)) {
      r.mode = *mode;
      continue;
    }
    double factor = 0;
    if (word.size() > 1 && word[0] == 'x') {
      std::istringstream f(word.substr(1));
      if (!(f >> factor) || !f.eof()) factor = 0;
    }
    int k = 0;
    const double m = factor > 0 ? std::frexp(factor, &k) : 0;
    if (m != 0.5 || k - 1 < -3 || k - 1 > 3)
      fail("the animation token '" + token + "': '" + word +
           "' is neither a mode (once, bounce) nor a speed x<factor> with a factor from 1/8 to 8 in powers of two "
           "(x0.125 ... x8)");
    r.speed_exponent = k - 1;
  }
  return r;
}

/// A value the run sets (the field of a set command).
double field_value(const ObjectView& o, const std::string& field) {
  const OperationSpec& op = *o.definition.op;
  const auto& v = o.definition.fields[op.field_index(field)];
  if (const double* d = std::get_if<double>(&v)) return *d;
  if (const int64_t* i = std::get_if<int64_t>(&v)) return double(*i);
  return std::nan("");
}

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
  const RunSpec run = parse_run(cmd["drag"].get<std::string>(), [&](const std::string& why) { fail(sc.line, why); });
  const bool once = run.mode == interaction::AnimationMode::Once;
  if (once && !(std::abs(value - end) <= 1e-12 * std::max(1.0, std::abs(end))))
    fail(sc.line, "pen and PIP run an animation once to the end of its range: '" + field + "' must be " +
                      ordered_json(end).dump() + " (Run once), not " + ordered_json(value).dump());
  if (p_.desktop())
    fail(sc.line, "desktop mode gives samples only at key presses, so an animation cannot run there: "
                  "perform animations in tracked mode");
  if (!once && !(value < end))
    fail(sc.line, "a back-and-forth run stops on its way back from the end of its range: '" + field +
                      "' must be below " + ordered_json(end).dump() + ", not " + ordered_json(value).dump());
  // The speed: Slower or Faster until the PIP runs a whole range in the token's time.
  for (int guard = 0; guard < 8; ++guard) {
    const double now = layer().view(user).animation_seconds;
    const double want = std::ldexp(4.0, -run.speed_exponent);
    if (now == want) break;
    show_button(user, now > want ? "sys:faster" : "sys:slower");
    p_.press_widget(user, now > want ? "sys:faster" : "sys:slower");
  }
  const double seconds = layer().view(user).animation_seconds;
  deselect(user);
  select(sc.line, user, {sid});
  p_.press_widget(user, once ? "sys:animate_once" : "sys:animate");
  if (!layer().view(user).animating)
    fail(sc.line, std::string(once ? "Run once" : "Animate") + " did not start: " + layer().view(user).status);
  // The longest a run may take: to the end, and (back and forth) all the way back.
  const double limit = (once ? 1 : 2) * seconds + 2;
  if (once) {
    reference_.apply(nlohmann::json(cmd));
    for (double waited = 0; waited < limit && layer().view(user).animating; waited += 0.25) p_.dwell(user, 0.25);
  } else {
    // The pen waits over Animate, 6 mm above the panel, and presses when the
    // run, back from the end, is at or below the script's value.
    const auto w = p_.widget(user, "sys:animate");
    const Vec2 c = w->rect.center();
    p_.reach(user, p_.panel_point(user, c.x(), c.y(), 0.006));
    double previous = field_value(*session().find(sid), field);
    bool back = false;
    for (double waited = 0; waited < limit && layer().view(user).animating; waited += 1.0 / opt_.rate) {
      p_.tick();
      const double v = field_value(*session().find(sid), field);
      back = back || v < previous;
      previous = v;
      if (back && v <= value) break;
    }
    p_.set_button(user, true);
    p_.set_button(user, false);
    if (layer().view(user).animating) fail(sc.line, "Animate did not stop the run");
    // The session's value (its run's closed form at the sample of the stop) is the reference's.
    nlohmann::json reached = nlohmann::json(cmd);
    reached[field] = field_value(*session().find(sid), field);
    reference_.apply(reached);
    notes_.push_back("line " + std::to_string(sc.line) + ": the back-and-forth run stopped at " + field + " = " +
                     ordered_json(reached[field]).dump() + " (the script's " + ordered_json(value).dump() +
                     "): a run stops at a sample");
  }
  if (layer().view(user).animating) fail(sc.line, "the animation did not end within " + ordered_json(limit).dump() + " s");
  deselect(user);
  check(sc.line, script_id);
}

}  // namespace c3d::sim::synth::detail
