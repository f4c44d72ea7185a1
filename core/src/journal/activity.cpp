#include "c3d/core/journal/activity.h"

#include <algorithm>
#include <cmath>

#include "c3d/core/construction.h"

namespace c3d::journal {

using nlohmann::ordered_json;

std::string_view timeline_kind_name(TimelineEntry::Kind k) {
  switch (k) {
    case TimelineEntry::Kind::Create: return "create";
    case TimelineEntry::Kind::Edit: return "edit";
    case TimelineEntry::Kind::Undo: return "undo";
    case TimelineEntry::Kind::Redo: return "redo";
    case TimelineEntry::Kind::Drag: return "drag";
    case TimelineEntry::Kind::Error: return "error";
    case TimelineEntry::Kind::Menu: return "menu";
  }
  return "?";
}

namespace {

std::optional<Vec3> vec3_of(const ordered_json& j) {
  if (!j.is_array() || j.size() != 3) return std::nullopt;
  for (const auto& x : j)
    if (!x.is_number()) return std::nullopt;
  const Vec3 v(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
  if (!v.allFinite()) return std::nullopt;
  return v;
}

std::string text_of(const ordered_json& o, const char* key) {
  if (!o.is_object()) return "";
  auto it = o.find(key);
  return it != o.end() && it->is_string() ? it->get<std::string>() : "";
}

}  // namespace

struct ActivityCounter::Impl {
  struct User {
    UserActivity a;
    bool active = false;         // an activity has been seen
    std::string open_menu;       // "" none
    std::string drag_token;      // of the drag on the timeline's last entry
  };
  ActivityOptions options;
  std::map<int64_t, User> users;
  /// Positions of points are the construction's, whoever moved them.
  std::map<std::string, Vec3, std::less<>> positions;

  User& user(int64_t id) {
    auto [it, fresh] = users.try_emplace(id);
    if (fresh) it->second.a.user = id;
    return it->second;
  }

  void activity(User& u, double t) {
    if (!u.active) {
      u.a.first_t = u.a.last_t = t;
      u.active = true;
      return;
    }
    const double gap = t - u.a.last_t;
    if (gap > options.idle_after) {
      u.a.idle_time += gap;
      ++u.a.idle_periods;
    }
    u.a.last_t = std::max(u.a.last_t, t);
    u.a.time_on_task = u.a.last_t - u.a.first_t;
  }

  void push(User& u, TimelineEntry e) {
    if (u.a.timeline.size() >= options.max_timeline) {
      ++u.a.timeline_omitted;
      return;
    }
    u.a.timeline.push_back(std::move(e));
  }

  void command(const CommandRecord& c) {
    User& u = user(c.user);
    activity(u, c.t);
    ++u.a.commands;
    const std::string op = text_of(c.command, "op");
    const std::string id = text_of(c.command, "id");
    if (op == "move") {
      ++u.a.moves;
      const std::string token = text_of(c.command, "drag");
      const auto to = c.command.is_object() && c.command.contains("to") ? vec3_of(c.command["to"]) : std::nullopt;
      if (to) {
        if (auto it = positions.find(id); it != positions.end()) u.a.drag_path += (*to - it->second).norm();
        positions[id] = *to;
      }
      if (!token.empty() && token == u.drag_token) {  // the same drag goes on
        if (!u.a.timeline.empty() && u.a.timeline.back().kind == TimelineEntry::Kind::Drag)
          u.a.timeline.back().end = c.t;
      } else {
        ++u.a.drags;
        push(u, {TimelineEntry::Kind::Drag, c.t, c.t, id});
      }
      u.drag_token = token;
      return;
    }
    // The sets of one animation run (one drag token) are one edit.
    const std::string token = op == "set" ? text_of(c.command, "drag") : std::string();
    if (!token.empty() && token == u.drag_token) return;
    u.drag_token = token;
    if (op == "undo" || op == "redo") {
      // The points undone or redone are somewhere the records do not say.
      positions.clear();
      if (op == "undo") ++u.a.undos;
      else ++u.a.redos;
      push(u, {op == "undo" ? TimelineEntry::Kind::Undo : TimelineEntry::Kind::Redo, c.t, c.t, op});
      return;
    }
    if (is_editing_op(op)) {
      ++u.a.edits;
      if (op == "delete") positions.erase(id);
      push(u, {TimelineEntry::Kind::Edit, c.t, c.t, op});
      return;
    }
    ++u.a.creating;
    if (op == "point" && c.command.contains("at"))
      if (auto at = vec3_of(c.command["at"]); at && !id.empty()) positions[id] = *at;
    push(u, {TimelineEntry::Kind::Create, c.t, c.t, op});
  }

  void event(const EventRecord& e) {
    if (e.key == "gaze" || !e.data.is_object()) return;
    auto it = e.data.find("user");
    if (it == e.data.end() || !it->is_number_integer()) return;
    User& u = user(it->get<int64_t>());
    activity(u, e.t);
    if (e.key == "status") {
      auto err = e.data.find("error");
      if (err != e.data.end() && err->is_boolean() && err->get<bool>()) {
        ++u.a.pip_errors;
        push(u, {TimelineEntry::Kind::Error, e.t, e.t, text_of(e.data, "text")});
      }
    } else if (e.key == "check") {
      ++u.a.checks;
      CheckAnswer c;
      c.t = e.t;
      if (auto n = e.data.find("n"); n != e.data.end() && n->is_number_integer()) c.n = n->get<int64_t>();
      if (auto g = e.data.find("graded"); g != e.data.end() && g->is_boolean()) c.graded = g->get<bool>();
      if (auto d = e.data.find("done"); d != e.data.end() && d->is_number_integer()) c.done = d->get<int64_t>();
      if (auto k = e.data.find("total"); k != e.data.end() && k->is_number_integer()) c.total = k->get<int64_t>();
      u.a.check_answers.push_back(c);
    } else if (e.key == "animation") {
      if (text_of(e.data, "phase") == "start") ++u.a.animations;
    } else if (e.key == "menu") {
      const std::string open = text_of(e.data, "open");
      if (!open.empty() && open != u.open_menu) {
        ++u.a.menu_opens;
        if (std::find(u.a.menus.begin(), u.a.menus.end(), open) == u.a.menus.end()) u.a.menus.push_back(open);
        push(u, {TimelineEntry::Kind::Menu, e.t, e.t, open});
      }
      u.open_menu = open;
    }
  }
};

ActivityCounter::ActivityCounter(ActivityOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
}
ActivityCounter::~ActivityCounter() = default;
ActivityCounter::ActivityCounter(ActivityCounter&&) noexcept = default;
ActivityCounter& ActivityCounter::operator=(ActivityCounter&&) noexcept = default;

void ActivityCounter::add(const Record& record) {
  if (const auto* c = std::get_if<CommandRecord>(&record)) add_command(*c);
  else if (const auto* e = std::get_if<EventRecord>(&record)) add_event(*e);
}
void ActivityCounter::add_command(const CommandRecord& command) { impl_->command(command); }
void ActivityCounter::add_event(const EventRecord& event) { impl_->event(event); }

std::vector<UserActivity> ActivityCounter::users() const {
  std::vector<UserActivity> out;
  for (const auto& [id, u] : impl_->users) out.push_back(u.a);
  return out;
}

ordered_json activity_to_json(const UserActivity& a, bool timeline) {
  ordered_json j = {{"user", a.user},
                    {"first_t", a.first_t},
                    {"last_t", a.last_t},
                    {"time_on_task", a.time_on_task},
                    {"commands", a.commands},
                    {"creating", a.creating},
                    {"edits", a.edits},
                    {"undos", a.undos},
                    {"redos", a.redos},
                    {"drags", a.drags},
                    {"moves", a.moves},
                    {"drag_path", a.drag_path},
                    {"pip_errors", a.pip_errors},
                    {"checks", a.checks},
                    {"animations", a.animations},
                    {"menu_opens", a.menu_opens},
                    {"menus", a.menus},
                    {"idle_time", a.idle_time},
                    {"idle_periods", a.idle_periods}};
  // Only with checks, so that the figures of sessions without any keep their bytes.
  if (!a.check_answers.empty()) {
    ordered_json answers = ordered_json::array();
    for (const auto& c : a.check_answers)
      answers.push_back({{"n", c.n}, {"t", c.t}, {"graded", c.graded}, {"done", c.done}, {"total", c.total}});
    j["check_answers"] = std::move(answers);
  }
  if (timeline) {
    ordered_json entries = ordered_json::array();
    for (const auto& e : a.timeline) {
      ordered_json x = {{"t", e.t}, {"kind", std::string(timeline_kind_name(e.kind))}, {"text", e.text}};
      if (e.end > e.t) x["end"] = e.end;
      entries.push_back(std::move(x));
    }
    j["timeline"] = std::move(entries);
    j["timeline_omitted"] = a.timeline_omitted;
  }
  return j;
}

}  // namespace c3d::journal
