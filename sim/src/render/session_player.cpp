#include "c3d/sim/render/session_player.h"

#include <algorithm>
#include <set>

#include "c3d/core/errors.h"
#include "c3d/core/interaction/pose.h"
#include "c3d/core/interaction/sample_replay.h"
#include "c3d/core/interaction/user_colors.h"

namespace c3d::sim::render {

using interaction::DeviceType;
using interaction::Pose;
using interaction::UserView;
using nlohmann::ordered_json;

SessionOverview overview_of(const journal::JournalReader& reader) {
  SessionOverview o;
  std::set<int64_t> users;
  bool first = true, all_from_pens = true;
  reader.for_each(0, [&](std::size_t, const journal::Record& r) {
    const double t = journal::time_of(r);
    if (first) o.start = t;
    first = false;
    o.end = std::max(o.end, t);
    if (const auto* s = std::get_if<journal::Sample>(&r)) {
      ++o.samples;
      if (auto d = interaction::parse_device_name(s->device)) users.insert(d->user);
    } else if (const auto* c = std::get_if<journal::CommandRecord>(&r)) {
      ++o.commands;
      users.insert(c->user);
      if (!c->hash) all_from_pens = false;
    } else {
      ++o.events;
    }
    return true;
  });
  o.users.assign(users.begin(), users.end());
  o.commands_from_pens = o.commands > 0 && all_from_pens;
  return o;
}

namespace {

std::optional<Menu> menu_by_name(const std::string& name) {
  for (int i = 0; i <= static_cast<int>(Menu::Tools); ++i)
    if (menu_name(static_cast<Menu>(i)) == name) return static_cast<Menu>(i);
  return std::nullopt;
}

struct PreviewState {
  std::string key;  // the command's text
  nlohmann::json command;
  std::shared_ptr<const Evaluation> evaluation;
  std::size_t evaluated_at = static_cast<std::size_t>(-1);  // commands applied when evaluated
};

}  // namespace

struct SessionPlayer::Impl {
  const journal::JournalReader& reader;
  PlayerOptions options;
  UiSource ui;
  /// A session of samples only: what is drawn is what the layer builds from
  /// them (the shadow), there being no command records to follow.
  bool derived = false;
  Construction drawn;
  Construction shadow;
  std::unique_ptr<interaction::InteractionLayer> layer;
  std::unique_ptr<journal::Replayer> replayer;
  double target = -1e300;
  std::size_t commands_applied = 0;
  std::map<int64_t, UserView> event_views;  // UiSource::Events
  std::map<int64_t, PreviewState> previews;
  std::map<int64_t, std::optional<Pose>> hmds;
  std::map<int64_t, std::string> layer_commands;  // seq -> command text, for the divergence check
  bool reported_mismatch = false;
  std::vector<std::string>* warnings = nullptr;

  Impl(const journal::JournalReader& r, PlayerOptions o, UiSource source, bool samples_only)
      : reader(r), options(std::move(o)), ui(source), derived(samples_only && source == UiSource::Layer) {
    if (ui == UiSource::Layer) {
      // The shadow's state hashes are never compared (the journal's commands
      // are verified on the drawn construction): skip computing them.
      interaction::InteractionOptions io = options.interaction;
      io.record_hashes = false;
      layer = std::make_unique<interaction::InteractionLayer>(shadow, io);
    }
    journal::ReplayOptions ro;
    ro.verify = options.verify;
    replayer = std::make_unique<journal::Replayer>(
        reader, drawn, ro, [this] { return target; },
        [this](const journal::Sample& s) { on_sample(s); });
    replayer->set_event_sink([this](const journal::EventRecord& e) {
      if (ui == UiSource::Events) on_event(e);
    });
    replayer->set_command_sink([this](const journal::CommandRecord& c, const CommandOutcome&) {
      ++commands_applied;
      if (ui != UiSource::Layer || reported_mismatch) return;
      auto it = layer_commands.find(c.seq);
      if (it == layer_commands.end() || it->second != c.command.dump()) {
        reported_mismatch = true;
        warnings->push_back("the samples do not reproduce command seq " + std::to_string(c.seq) +
                            " (t " + std::to_string(c.t) +
                            "): the highlight, selection and PIP may differ from the recording");
      }
      layer_commands.erase(layer_commands.begin(), layer_commands.upper_bound(c.seq));
    });
  }

  UserView& event_view(int64_t user) {
    auto it = event_views.find(user);
    if (it != event_views.end()) return it->second;
    UserView v;
    v.user = user;
    v.color = interaction::user_color(user);
    return event_views.emplace(user, std::move(v)).first->second;
  }

  void on_sample(const journal::Sample& s) {
    const auto d = interaction::parse_device_name(s.device);
    if (!d) return;
    const auto pose = Pose::from_sample(s);
    if (d->type == DeviceType::Hmd && pose) hmds[d->user] = pose;
    if (ui == UiSource::Layer) {
      try {
        interaction::LayerOutput out = layer->feed(s);
        if (derived) commands_applied += out.commands.size();
        else
          for (const auto& c : out.commands) layer_commands[c.seq] = c.command.dump();
        for (const auto& e : out.events)
          if (e.key == "preview") on_preview(e.data);
      } catch (const Error& e) {
        warnings->push_back(std::string("a sample was refused: ") + e.what());
      }
      return;
    }
    if (!pose) return;
    UserView& v = event_view(d->user);
    if (d->type == DeviceType::Pen) v.pen = pose;
    else if (d->type == DeviceType::Pip) v.pip = pose;
    else v.viewpoint = pose;
  }

  void on_preview(const ordered_json& data) {
    const int64_t user = data.value("user", int64_t{0});
    const auto widget = data.find("widget");
    const auto command = data.find("command");
    if (widget == data.end() || widget->is_null() || command == data.end() || !command->is_object()) {
      previews.erase(user);
      return;
    }
    PreviewState p;
    p.key = command->dump();
    p.command = nlohmann::json::parse(p.key);
    previews[user] = std::move(p);
  }

  void on_event(const journal::EventRecord& e) {
    const ordered_json& d = e.data;
    if (!d.is_object()) return;
    try {
      if (e.key == "preview") return on_preview(d);
      if (!d.contains("user") || !d["user"].is_number_integer()) return;
      UserView& v = event_view(d["user"].get<int64_t>());
      if (e.key == "highlight") {
        v.highlight.reset();
        if (d.value("id", ordered_json()).is_string()) v.highlight = d["id"].get<std::string>();
      } else if (e.key == "selection") {
        v.selection.clear();
        for (const auto& id : d.value("ids", ordered_json::array()))
          if (id.is_string()) v.selection.push_back(id.get<std::string>());
      } else if (e.key == "menu") {
        v.menu_offset = d.value("offset", 0);
        v.open_menu.reset();
        if (d.value("open", ordered_json()).is_string()) v.open_menu = menu_by_name(d["open"].get<std::string>());
      } else if (e.key == "hover") {
        v.hovered = d.value("widget", ordered_json()).is_string() ? d["widget"].get<std::string>() : "";
        v.help = d.value("help", ordered_json()).is_string() ? d["help"].get<std::string>() : "";
      } else if (e.key == "status") {
        v.status = d.value("text", std::string());
        v.status_error = d.value("error", false);
      } else if (e.key == "mode") {
        v.point_mode = d.value("point_mode", false);
      } else if (e.key == "layer") {
        v.active_layer = d.value("active", int64_t{0});
        v.hidden_layers.clear();
        for (const auto& h : d.value("hidden", ordered_json::array()))
          if (h.is_number_integer()) v.hidden_layers.push_back(h.get<int64_t>());
      } else if (e.key == "slider") {
        if (d.value("field", ordered_json()).is_string() && d.value("value", ordered_json()).is_number())
          v.slider_values[d["field"].get<std::string>()] = d["value"].get<double>();
      } else if (e.key == "drag") {
        if (d.value("phase", std::string()) == "start" && d.value("id", ordered_json()).is_string())
          v.dragging = d["id"].get<std::string>();
        else
          v.dragging.reset();
      }
    } catch (const nlohmann::json::exception& ex) {  // a malformed event: skipped
      warnings->push_back("event '" + e.key + "' at t " + std::to_string(e.t) +
                          " is malformed and was skipped (" + ex.what() + ")");
    }
  }
};

SessionPlayer::SessionPlayer(const journal::JournalReader& reader, PlayerOptions options)
    : overview_(overview_of(reader)) {
  ui_ = options.ui;
  if (ui_ == UiSource::Auto) {
    if (overview_.samples == 0) ui_ = UiSource::Events;
    else if (overview_.commands == 0) ui_ = UiSource::Layer;
    else
      ui_ = interaction::samples_drive_commands(reader, options.interaction) ? UiSource::Layer
                                                                          : UiSource::Events;
  }
  impl_ = std::make_unique<Impl>(reader, std::move(options), ui_,
                                 overview_.commands == 0 && overview_.samples > 0);
  impl_->warnings = &warnings_;
}

SessionPlayer::~SessionPlayer() = default;

const journal::ReplayResult& SessionPlayer::advance_to(double t) {
  if (t < time_) throw Error("replay time went back from " + std::to_string(time_) + " to " + std::to_string(t));
  time_ = t;
  impl_->target = t;
  return impl_->replayer->advance();
}

const Construction& SessionPlayer::construction() const {
  return impl_->derived ? impl_->shadow : impl_->drawn;
}

std::vector<UserView> SessionPlayer::user_views() const {
  std::vector<UserView> out;
  if (impl_->ui == UiSource::Layer) {
    for (int64_t u : impl_->layer->users()) out.push_back(impl_->layer->view(u));
  } else {
    for (const auto& [u, v] : impl_->event_views) out.push_back(v);
  }
  return out;
}

std::optional<Pose> SessionPlayer::hmd_pose(int64_t user) const {
  auto it = impl_->hmds.find(user);
  return it == impl_->hmds.end() ? std::nullopt : it->second;
}

DisplayState SessionPlayer::display_state(std::optional<int64_t> viewer, const DisplayOptions& options) const {
  DisplayState d;
  d.options = options;
  d.viewer = viewer;
  d.users = user_views();
  for (const auto& u : d.users)
    if (viewer && u.user == *viewer) d.hidden_layers = u.hidden_layers;
  for (auto& [user, p] : impl_->previews) {
    if (p.evaluated_at != impl_->commands_applied) {  // the construction changed: evaluate again
      p.evaluated_at = impl_->commands_applied;
      try {
        p.evaluation = std::make_shared<const Evaluation>(construction().preview(p.command));
      } catch (const Error&) {
        p.evaluation.reset();
      }
    }
    if (p.evaluation) d.previews.push_back({user, p.key, p.evaluation});
  }
  return d;
}

}  // namespace c3d::sim::render
