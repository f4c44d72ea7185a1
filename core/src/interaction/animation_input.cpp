// Animation from the PIP: Animate / Run once start or stop a run of the
// selected glued point's curve parameter or of a slider field; every new
// sample time then issues one `set` with the run's drag token, so the whole
// run is one undo step and a replay of the samples gives the same sets.
#include <algorithm>
#include <cmath>

#include "c3d/core/errors.h"
#include "c3d/core/number_text.h"
#include "interaction/layer_impl.h"

namespace c3d::interaction {

double detail::run_seconds(int speed_exponent) { return std::ldexp(4.0, -speed_exponent); }

using detail::ordered_json;

namespace {

struct Target {
  std::string id, field;
  bool integer = false;
  double from = 0, to = 0, current = 0;
};

/// What of object `o` the animation can run, or an error (empty field and the reason).
struct TargetOrError {
  std::optional<Target> target;
  std::string error;
};

TargetOrError glued_target(const Construction& c, const ObjectView& o) {
  const OperationSpec& op = *o.definition.op;
  const Ref* object = std::get_if<Ref>(&o.definition.fields[op.field_index("object")]);
  if (!object) return {std::nullopt, ""};
  const std::string& glued_to = c.id_of_slot(object->slot);
  const auto carrier = c.find(glued_to);
  if (!carrier || !carrier->evaluation.defined())
    return {std::nullopt, "'" + o.definition.id + "' is glued to '" + glued_to + "', which is undefined now"};
  const CurvePtr curve = as_curve(*carrier->evaluation.value);
  if (!curve)
    return {std::nullopt, "'" + o.definition.id + "' is glued to the surface '" + glued_to +
                              "': animation runs points glued to curves (a surface has two parameters)"};
  if (curve->is_unbounded())
    return {std::nullopt, "'" + o.definition.id + "' is glued to the unbounded '" + glued_to +
                              "': it has no range to run (glue it to a segment or a curve)"};
  Target t{o.definition.id, "t", false, curve->first_parameter(), curve->last_parameter(), 0};
  const double* given = std::get_if<double>(&o.definition.fields[op.field_index("t")]);
  if (given) t.current = curve->normalize_parameter(*given);
  else if (o.evaluation.defined())
    t.current = curve->nearest_parameter(std::get<PointValue>(*o.evaluation.value).point);
  else t.current = t.from;
  return {t, ""};
}

/// A slider field of the object: the last slider used if it has that one, else the first it has.
std::optional<Target> slider_target(const ObjectView& o, const std::string& preferred,
                                    const std::map<std::string, double, std::less<>>& slider_values) {
  const OperationSpec& op = *o.definition.op;
  const SliderSpec* chosen = nullptr;
  for (const SliderSpec& s : slider_specs()) {
    const int i = op.field_index(s.field);
    if (i < 0 || !op.fields[i].settable) continue;
    if (!chosen || s.field == preferred) chosen = &s;
  }
  if (!chosen) return std::nullopt;
  const int i = op.field_index(chosen->field);
  Target t{o.definition.id, chosen->field, op.fields[i].type == FieldType::Integer,
           chosen->value(chosen->min_step), chosen->value(chosen->max_step), 0};
  if (const double* v = std::get_if<double>(&o.definition.fields[i])) t.current = *v;
  else if (const int64_t* k = std::get_if<int64_t>(&o.definition.fields[i])) t.current = double(*k);
  else t.current = slider_values.at(chosen->field);
  return t;
}

}  // namespace

void InteractionLayer::Impl::press_animate(LayerOutput& out, double t, UserState& u, AnimationMode mode) {
  if (u.animation) {
    stop_animation(out, t, u, "stopped");
    set_status(out, t, u, "animation stopped", false);
    return;
  }
  std::optional<Target> target;
  std::string error;
  for (const auto& id : u.selection) {
    const auto o = c.find(id);
    if (!o) continue;
    if (o->definition.op->name == "point_on") {
      TargetOrError g = glued_target(c, *o);
      if (g.target) {
        target = g.target;
        break;
      }
      if (error.empty()) error = g.error;
      continue;
    }
    if ((target = slider_target(*o, u.last_slider, u.slider_values))) break;
  }
  if (!target) {
    set_status(out, t, u,
               "Animate: " + (error.empty() ? std::string("select a point glued to a curve, or a helix or sweep "
                                                          "(its parameter or angle runs)")
                                            : error),
               true);
    return;
  }
  UserState::Animation a;
  a.id = target->id;
  a.field = target->field;
  a.integer = target->integer;
  a.run = make_animation_run(target->from, target->to, (target->to - target->from) / detail::run_seconds(u.speed_exponent),
                             mode, t, target->current);
  a.token = "anim" + std::to_string(u.user) + ":" + std::to_string(++u.animations);
  a.last_t = t;
  u.animation = a;
  emit(out, t, "animation",
       {{"user", u.user},
        {"id", a.id},
        {"field", a.field},
        {"phase", "start"},
        {"mode", std::string(animation_mode_name(mode))},
        {"speed", a.run.speed},
        {"from", a.run.from},
        {"to", a.run.to},
        {"token", a.token}});
  set_status(out, t, u,
             "animating " + a.id + ": " + a.field + " from " + number_text(a.run.from) + " to " +
                 number_text(a.run.to) + ", " + number_text(a.run.speed) + " per s" +
                 (mode == AnimationMode::Bounce ? ", back and forth" : ", once"),
             false);
  // The first set: the start value at the press's own time.
  ordered_json cmd = {{"op", "set"}, {"id", a.id}};
  const double v = a.run.value_at(t);
  if (a.integer) cmd[a.field] = static_cast<int64_t>(std::llround(v));
  else cmd[a.field] = v;
  cmd["drag"] = a.token;
  if (!apply(out, t, u, std::move(cmd)) && u.animation) stop_animation(out, t, u, "rejected");
}

void InteractionLayer::Impl::animate(LayerOutput& out, double t) {
  for (auto& [id, u] : users) {
    if (!u.animation || !(t > u.animation->last_t)) continue;
    UserState::Animation& a = *u.animation;
    a.last_t = t;
    const double v = a.run.value_at(t);
    const bool finished = a.run.finished_at(t);
    ordered_json cmd = {{"op", "set"}, {"id", a.id}};
    if (a.integer) cmd[a.field] = static_cast<int64_t>(std::llround(v));
    else cmd[a.field] = v;
    cmd["drag"] = a.token;
    // A rejected set (the object became undefined) ends the run; apply says why on the status line.
    if (!apply(out, t, u, std::move(cmd))) {
      if (u.animation) stop_animation(out, t, u, "rejected");
      continue;
    }
    if (finished && u.animation) {
      stop_animation(out, t, u, "end");
      set_status(out, t, u, "animation ended", false);
    }
  }
}

void InteractionLayer::Impl::press_speed(LayerOutput& out, double t, UserState& u, int step) {
  const int k = std::clamp(u.speed_exponent + step, detail::kMinSpeedExponent, detail::kMaxSpeedExponent);
  const double seconds = detail::run_seconds(k);
  if (k == u.speed_exponent) {
    set_status(out, t, u,
               std::string(step > 0 ? "Faster" : "Slower") + ": the animation is at its " +
                   (step > 0 ? "fastest" : "slowest") + " (the whole range in " + number_text(seconds) + " s)",
               true);
    return;
  }
  u.speed_exponent = k;
  ordered_json data = {{"user", u.user}, {"phase", "speed"}, {"seconds", seconds}};
  std::string text = "animation speed: the whole range in " + number_text(seconds) + " s";
  if (u.animation) {
    // The running run goes on from where it is now, in its direction, at the new speed.
    UserState::Animation& a = *u.animation;
    a.run = a.run.rebased(t, (a.run.to - a.run.from) / seconds);
    data["id"] = a.id;
    data["field"] = a.field;
    data["speed"] = a.run.speed;
    data["token"] = a.token;
    text += " (" + a.id + ": " + number_text(a.run.speed) + " per s)";
  }
  emit(out, t, "animation", std::move(data));
  set_status(out, t, u, text, false);
}

void InteractionLayer::Impl::stop_animation(LayerOutput& out, double t, UserState& u, const std::string& reason) {
  if (!u.animation) return;
  const UserState::Animation a = *u.animation;
  u.animation.reset();
  emit(out, t, "animation",
       {{"user", u.user}, {"id", a.id}, {"field", a.field}, {"phase", "stop"}, {"reason", reason}, {"token", a.token}});
}

void InteractionLayer::Impl::stop_animations_for(LayerOutput& out, double t, const ordered_json& cmd) {
  const auto it = cmd.find("drag");
  const std::string token = it != cmd.end() && it->is_string() ? it->get<std::string>() : std::string();
  for (auto& [id, u] : users)
    if (u.animation && u.animation->token != token) stop_animation(out, t, u, "another command");
}

}  // namespace c3d::interaction
