#include "c3d/core/interaction/interaction_layer.h"

#include <algorithm>
#include <cmath>

#include "c3d/core/errors.h"
#include "c3d/core/interaction/user_colors.h"
#include "c3d/core/number_text.h"
#include "c3d/core/scene_writer.h"
#include "c3d/core/state_hash.h"
#include "interaction/layer_impl.h"

namespace c3d::interaction {

namespace detail {

ordered_json vec_json(const Vec3& v) { return ordered_json::array({v.x(), v.y(), v.z()}); }

}  // namespace detail

using detail::ordered_json;
using detail::vec_json;

void LayerOutput::append(LayerOutput&& o) {
  samples.insert(samples.end(), std::make_move_iterator(o.samples.begin()),
                 std::make_move_iterator(o.samples.end()));
  commands.insert(commands.end(), std::make_move_iterator(o.commands.begin()),
                  std::make_move_iterator(o.commands.end()));
  events.insert(events.end(), std::make_move_iterator(o.events.begin()),
                std::make_move_iterator(o.events.end()));
  outcomes.insert(outcomes.end(), std::make_move_iterator(o.outcomes.begin()),
                  std::make_move_iterator(o.outcomes.end()));
}

InteractionLayer::Impl::Impl(Construction& construction, InteractionOptions o)
    : c(construction), opt(o), layout(construction.registry()), index(o.pick_radius) {
  layout.set_forbidden(opt.forbidden);
  sync_tools();
}

detail::UserState& InteractionLayer::Impl::user(int64_t id) {
  auto it = users.find(id);
  if (it != users.end()) return it->second;
  UserState u;
  u.user = id;
  for (const SliderSpec& s : slider_specs()) {
    u.slider_steps[s.field] = s.initial_step;
    u.slider_values[s.field] = s.value(s.initial_step);
  }
  return users.emplace(id, std::move(u)).first->second;
}

void InteractionLayer::Impl::emit(LayerOutput& out, double t, const char* key,
                                  ordered_json data) const {
  out.events.push_back({t, key, std::move(data)});
}

void InteractionLayer::Impl::set_status(LayerOutput& out, double t, UserState& u, std::string text,
                                        bool error) const {
  u.status = text;
  u.status_error = error;
  emit(out, t, "status", {{"user", u.user}, {"text", std::move(text)}, {"error", error}});
}

void InteractionLayer::Impl::add_attributes(const UserState& u, ordered_json& cmd) const {
  cmd["user"] = u.user;
  if (u.active_layer != 0) cmd["layer"] = u.active_layer;
}

std::optional<CommandOutcome> InteractionLayer::Impl::apply(LayerOutput& out, double t,
                                                            UserState& u, ordered_json cmd) {
  // A forbidden operation has no button; point mode and Frenet must not make one either.
  if (const auto op = cmd.find("op"); op != cmd.end() && op->is_string() && layout.is_forbidden(op->get<std::string>())) {
    set_status(out, t, u, "'" + op->get<std::string>() + "' is not offered in this exercise", true);
    return std::nullopt;
  }
  stop_animations_for(out, t, cmd);
  CommandOutcome outcome;
  try {
    outcome = c.apply(nlohmann::json(cmd));
  } catch (const CommandError& e) {
    set_status(out, t, u, e.what(), true);
    return std::nullopt;
  }
  journal::CommandRecord r;
  r.t = t;
  r.seq = opt.first_seq + issued++;
  r.user = u.user;
  const bool drag_move = cmd.contains("drag");
  r.command = std::move(cmd);
  if (opt.record_hashes && (opt.hash_drag_moves || !drag_move)) r.hash = state_hash(c);
  out.commands.push_back(std::move(r));
  out.outcomes.push_back(outcome);
  sync_tools();
  prune(out, t);
  return outcome;
}

void InteractionLayer::Impl::emit_selection(LayerOutput& out, double t, UserState& u) {
  ordered_json ids = ordered_json::array(), rows = ordered_json::array();
  for (const auto& id : u.selection) ids.push_back(id);
  for (std::size_t r : u.row_ends) rows.push_back(r);
  emit(out, t, "selection", {{"user", u.user}, {"ids", std::move(ids)}, {"rows", std::move(rows)}});
  sliders_from_selection(out, t, u);
}

void InteractionLayer::Impl::clear_selection(LayerOutput& out, double t, UserState& u) {
  if (u.selection.empty() && u.row_ends.empty()) return;
  u.selection.clear();
  u.row_ends.clear();
  emit_selection(out, t, u);
}

void InteractionLayer::Impl::set_highlight(LayerOutput& out, double t, UserState& u,
                                           std::optional<std::string> id) {
  if (u.highlight == id) return;
  u.highlight = std::move(id);
  emit(out, t, "highlight",
       {{"user", u.user}, {"id", u.highlight ? ordered_json(*u.highlight) : ordered_json(nullptr)}});
}

void InteractionLayer::Impl::prune(LayerOutput& out, double t) {
  for (auto& [id, u] : users) {
    std::vector<std::string> kept;
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < u.selection.size(); ++i) {
      if (c.find(u.selection[i])) kept.push_back(u.selection[i]);
      // a row end after a removed object moves to the previous kept one
      if (std::find(u.row_ends.begin(), u.row_ends.end(), i + 1) != u.row_ends.end() &&
          !kept.empty() && (rows.empty() || rows.back() != kept.size()))
        rows.push_back(kept.size());
    }
    if (kept != u.selection || rows != u.row_ends) {
      u.selection = std::move(kept);
      u.row_ends = std::move(rows);
      emit_selection(out, t, u);
    }
    if (u.highlight && !c.find(*u.highlight)) set_highlight(out, t, u, std::nullopt);
    if (u.animation && !c.find(u.animation->id)) stop_animation(out, t, u, "gone");
    if (u.press_target && !c.find(*u.press_target)) {
      if (u.dragging)
        emit(out, t, "drag",
             {{"user", u.user}, {"id", *u.press_target}, {"token", u.drag_token}, {"phase", "end"}});
      u.press_target.reset();
      u.dragging = false;
      u.press_movable = false;
    }
  }
}

std::vector<SelectedObject> InteractionLayer::Impl::selected_objects(const UserState& u) const {
  std::vector<SelectedObject> out;
  for (const auto& id : u.selection)
    if (auto o = c.find(id)) out.push_back({id, o->evaluation.kind});
  return out;
}

void InteractionLayer::Impl::sliders_from_selection(LayerOutput& out, double t, UserState& u) {
  for (const SliderSpec& s : slider_specs()) {
    for (const auto& id : u.selection) {
      auto o = c.find(id);
      if (!o) continue;
      const int i = o->definition.op->field_index(s.field);
      if (i < 0 || !o->definition.op->fields[i].settable) continue;
      const double* v = std::get_if<double>(&o->definition.fields[i]);
      if (!v) break;  // the object leaves that field to its default (or gives height)
      if (u.slider_values[s.field] != *v) {
        u.slider_values[s.field] = *v;
        u.slider_steps[s.field] = s.step_of(*v);
        emit(out, t, "slider", {{"user", u.user}, {"field", s.field}, {"value", *v}});
      }
      break;
    }
  }
}

PickFilter InteractionLayer::Impl::filter(const UserState& u) const {
  PickFilter f;
  f.hidden_layers = u.hidden_layers;
  return f;
}

std::string InteractionLayer::Impl::describe_created(const CommandOutcome& o) const {
  auto v = c.find(o.id);
  if (!v) return "created " + o.id;
  std::string s = "created " + o.id + " (" + v->definition.op->name + ")";
  if (!v->evaluation.defined()) return s + ": undefined, " + v->evaluation.reason;
  if (const auto* sc = std::get_if<ScalarValue>(&*v->evaluation.value))
    s += " = " + number_text(sc->value);
  return s;
}

// ---------------------------------------------------------------------------

InteractionLayer::InteractionLayer(Construction& construction, InteractionOptions options)
    : impl_(std::make_unique<Impl>(construction, options)) {}
InteractionLayer::~InteractionLayer() = default;

LayerOutput InteractionLayer::feed(const journal::Sample& s) {
  Impl& m = *impl_;
  if (!(s.t >= m.last_t))
    throw Error("sample of '" + s.device + "' at t = " + number_text(s.t) +
                " comes before t = " + number_text(m.last_t) +
                ": samples must be in time order");
  LayerOutput out;
  const auto name = parse_device_name(s.device);
  if (!name || !std::isfinite(s.t)) return out;
  const auto pose = Pose::from_sample(s);
  if (!pose) return out;
  m.last_t = s.t;
  m.animate(out, s.t);
  detail::UserState& u = m.user(name->user);
  if (u.rig) u.rig->follow(name->type, *pose, s.buttons);
  switch (name->type) {
    case DeviceType::Pen:
      m.on_pen(out, s.t, u, *pose, s.buttons);
      break;
    case DeviceType::Pip:
      u.pip = *pose;
      break;
    case DeviceType::Hmd:
      u.hmd = *pose;
      if (s.t - u.last_gaze >= m.opt.gaze_interval) {
        u.last_gaze = s.t;
        m.emit(out, s.t, "gaze",
               {{"user", u.user},
                {"position", vec_json(pose->position)},
                {"direction", vec_json(-pose->axis(2))},
                {"up", vec_json(pose->axis(1))}});
      }
      break;
  }
  return out;
}

LayerOutput InteractionLayer::feed_key(const KeyEvent& k) {
  Impl& m = *impl_;
  detail::UserState& u = m.user(k.user);
  LayerOutput out;
  std::vector<journal::Sample> samples;
  if (!u.rig) {
    // Devices the user has moved otherwise stay where they are; the others
    // start at their home poses.
    u.rig.emplace(k.user);
    if (u.pen) u.rig->follow(DeviceType::Pen, *u.pen, u.buttons);
    if (u.pip) u.rig->follow(DeviceType::Pip, *u.pip, 0);
    if (u.hmd) u.rig->follow(DeviceType::Hmd, *u.hmd, 0);
    for (auto& h : u.rig->home_samples(k.t)) {
      const auto d = parse_device_name(h.device);
      const bool known = d && ((d->type == DeviceType::Pen && u.pen) || (d->type == DeviceType::Pip && u.pip) ||
                               (d->type == DeviceType::Hmd && u.hmd));
      if (!known) samples.push_back(std::move(h));
    }
  }
  for (auto& s : u.rig->on_key(k)) samples.push_back(std::move(s));
  for (const auto& s : samples) {
    out.append(feed(s));
    out.samples.push_back(s);
  }
  return out;
}

std::vector<int64_t> InteractionLayer::users() const {
  std::vector<int64_t> out;
  for (const auto& [id, u] : impl_->users) out.push_back(id);
  return out;
}

UserView InteractionLayer::view(int64_t user) const {
  UserView v;
  v.user = user;
  v.color = user_color(user);
  auto it = impl_->users.find(user);
  if (it == impl_->users.end()) {
    v.visible_menus = impl_->layout.visible_menus(0);
    for (const SliderSpec& s : slider_specs()) v.slider_values[s.field] = s.value(s.initial_step);
    return v;
  }
  const detail::UserState& u = it->second;
  v.point_mode = u.point_mode;
  v.selection = u.selection;
  v.row_ends = u.row_ends;
  v.highlight = u.highlight;
  v.menu_offset = u.menu_offset;
  v.open_menu = u.open_menu;
  v.visible_menus = impl_->layout.visible_menus(u.menu_offset);
  v.hovered = u.hovered;
  v.help = u.help;
  v.status = u.status;
  v.status_error = u.status_error;
  v.pen = u.pen;
  v.pip = u.pip;
  v.viewpoint = u.hmd;
  v.pen_at_pip = u.at_pip;
  if (u.dragging && u.press_target) v.dragging = u.press_target;
  v.active_layer = u.active_layer;
  v.hidden_layers = u.hidden_layers;
  v.slider_values = u.slider_values;
  if (u.animation) v.animating = u.animation->id;
  v.animation_seconds = detail::run_seconds(u.speed_exponent);
  v.checks = u.checks;
  return v;
}

std::optional<PickHit> InteractionLayer::pick(int64_t user, const Vec3& tip) {
  impl_->index.sync(impl_->c);
  auto it = impl_->users.find(user);
  return impl_->index.nearest(tip, it == impl_->users.end() ? PickFilter{}
                                                            : impl_->filter(it->second));
}

std::vector<Widget> InteractionLayer::widgets(int64_t user) const {
  auto it = impl_->users.find(user);
  if (it == impl_->users.end()) return impl_->layout.widgets(0, std::nullopt);
  return impl_->layout.widgets(it->second.menu_offset, it->second.open_menu);
}

std::optional<Vec3> InteractionLayer::panel_to_world(int64_t user, const Vec3& panel) const {
  auto it = impl_->users.find(user);
  if (it == impl_->users.end() || !it->second.pip) return std::nullopt;
  return it->second.pip->to_world(panel);
}

const PipLayout& InteractionLayer::layout() const { return impl_->layout; }
const InteractionOptions& InteractionLayer::options() const { return impl_->opt; }
Construction& InteractionLayer::construction() { return impl_->c; }
int64_t InteractionLayer::command_count() const { return impl_->issued; }

}  // namespace c3d::interaction
