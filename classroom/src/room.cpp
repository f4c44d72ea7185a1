#include "c3d/classroom/room.h"

#include <filesystem>
#include <iostream>
#include <utility>

#include "c3d/classroom/class_error.h"
#include "c3d/classroom/view_messages.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "c3d/core/state_hash.h"
#include "c3d/core/journal/record_validation.h"
#include "room_header.h"
#include "self_check.h"
#include "task_messages.h"

namespace c3d::classroom {

namespace {

using nlohmann::ordered_json;
using journal::CommandRecord;
using journal::EventRecord;
using journal::Sample;

interaction::InteractionOptions layer_options(const RoomConfig& c) {
  interaction::InteractionOptions o;
  o.first_seq = static_cast<int64_t>(c.given.size()) + 1;
  o.self_check = c.self_check;
  o.max_checks = c.max_checks;
  o.forbidden = c.forbidden;
  // A drag's moves carry no state hash (the whole construction's hash costs
  // milliseconds per pen sample, docs/benchmarks.md "Interaction"); the next
  // other command's hash verifies the state after the drag.
  o.hash_drag_moves = false;
  return o;
}

std::string text(const ordered_json& j) { return j.dump(); }

/// A sample the layer has seen must be in the journal, or a replay would not
/// give the same commands: a full queue makes the room wait, never drop.
journal::RecorderOptions recorder_options() {
  journal::RecorderOptions o;
  o.samples_when_full = journal::FullPolicy::Block;
  return o;
}

}  // namespace

struct Room::Impl {
  RoomConfig& config;
  FlushScheduler schedule_flush;
  SteadyClock clock;
  mutable std::mutex mu;
  Construction construction;
  interaction::InteractionLayer layer;
  std::unique_ptr<journal::Recorder> recorder;
  SceneStream stream{DrawingOptions{}, ThrottleOptions{.defer_costly = true}};
  std::map<std::string, RoomUser> users;  // by name
  std::map<const RoomClient*, std::weak_ptr<RoomClient>> clients;
  std::map<int64_t, std::string> sent_users, sent_pips;  // what clients have, as text
  std::map<int64_t, ordered_json> previews;              // latest preview event per user, unsent
  std::map<int64_t, int64_t> pen_buttons;                // per user, from the latest pen sample
  std::map<int64_t, ordered_json> placements;            // per user: {pos, rot}
  std::optional<grader::SessionResult> grade;
  bool grade_unsent = false;
  std::vector<CheckRequest> check_requests;  // waiting for the grader
  bool flush_scheduled = false, later_scheduled = false;
  std::chrono::steady_clock::time_point views_sent{};
  // Arrival of the first message whose commands are not sent yet, and of the
  // oldest change a throttled drawing does not show yet (latency.h).
  std::optional<std::chrono::steady_clock::time_point> first_unflushed, mesh_wait_since;
  std::optional<std::chrono::steady_clock::time_point> retry_at;  // a flush is scheduled for a throttled drawing
  RoomLatency latency;
  double base_t = 0;  // session time at `opened`
  std::chrono::steady_clock::time_point opened;
  double last_t = 0;  // time of the last record journaled
  uint64_t samples = 0, rejected = 0;
  int64_t commands = 0;
  bool closed = false;

  Impl(RoomConfig& c, FlushScheduler schedule, SteadyClock clk)
      : config(c),
        schedule_flush(std::move(schedule)),
        clock(clk ? std::move(clk) : SteadyClock([] { return std::chrono::steady_clock::now(); })),
        layer(construction, layer_options(c)) {}

  double now() const {
    return base_t + std::chrono::duration<double>(clock() - opened).count();
  }

  void record(const journal::Record& r) {
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, Sample>) {
            recorder->record_sample(x);
            note_sample(x);
            ++samples;
          } else if constexpr (std::is_same_v<T, CommandRecord>) {
            recorder->record_command(x);
            ++commands;
          } else {
            recorder->record_event(x);
          }
        },
        r);
    last_t = std::max(last_t, journal::time_of(r));
  }

  void journal_output(const interaction::LayerOutput& o) {
    for (const auto& c : o.commands) record(c);
    for (const auto& e : o.events) {
      record(e);
      if (e.key == "preview" && e.data.contains("user") && e.data["user"].is_number_integer())
        previews[e.data["user"].get<int64_t>()] = e.data;
      if (e.key == "check_request") note_check_request(e);
    }
  }

  /// Something to send: now if the construction changed, else when the
  /// users' views are due.
  void want_flush(bool construction_changed, std::chrono::steady_clock::time_point arrived) {
    if (construction_changed && !first_unflushed) first_unflushed = arrived;
    if (!schedule_flush) return;
    const auto wait = views_sent + kViewInterval - clock();
    if (construction_changed || wait <= std::chrono::steady_clock::duration::zero()) {
      flush_soon();
    } else if (!later_scheduled) {
      later_scheduled = true;
      schedule_flush(wait);
    }
  }

  /// A flush at once (once, however often asked before it runs).
  void flush_soon() {
    if (flush_scheduled || !schedule_flush) return;
    flush_scheduled = true;
    schedule_flush(std::chrono::steady_clock::duration::zero());
  }
  /// The users' views, panels and previews that changed.
  void send_views();
  void note_check_request(const EventRecord& e);
  void start_new();
  void resume();
  void apply_given();
  std::vector<std::string> state_messages(std::vector<std::string>& binaries) const;
  void send_all(const std::string& message, bool binary);
  std::string users_message(bool all);
  /// The "welcome" message's common part, for a user or (nullopt) a watcher.
  ordered_json welcome(std::optional<int64_t> user) const {
    return {{"type", "welcome"}, {"protocol", 1},         {"room", config.room},
            {"room_name", config.name}, {"exercise", config.exercise},
            {"user", user ? ordered_json(*user) : ordered_json(nullptr)}, {"t", now()}};
  }
  /// The whole state to one client: every object, every user and panel, the tasks.
  void send_state(RoomClient& client, const ordered_json& welcome);
  int64_t user_of(const std::string& name) const;
  ordered_json user_json(const RoomUser& u) const {
    const auto b = pen_buttons.find(u.user);
    const auto p = placements.find(u.user);
    return user_view_json(layer.view(u.user),
                          UserExtras{u.name, u.connections > 0, b == pen_buttons.end() ? 0 : b->second,
                                     p == placements.end() ? ordered_json(nullptr) : p->second});
  }
  /// Keeps what the users message tells beside the layer's view.
  void note_sample(const Sample& s) {
    const auto n = interaction::parse_device_name(s.device);
    if (n && n->type == interaction::DeviceType::Pen) pen_buttons[n->user] = s.buttons;
  }
};

void Room::Impl::apply_given() {
  int64_t seq = 1;
  for (const auto& command : config.given) {
    try {
      construction.apply(nlohmann::json(command));
    } catch (const Error& e) {
      throw ClassError("given command " + std::to_string(seq) + " " + command.dump() + ": " + e.what());
    }
    CommandRecord r;
    r.seq = seq++;
    r.command = command;
    r.hash = state_hash(construction);
    record(r);
  }
}

void Room::Impl::start_new() {
  journal::SqliteJournalOptions o;
  o.key = config.key;
  auto writer = std::make_unique<journal::SqliteJournalWriter>(config.journal_path, o);
  recorder = std::make_unique<journal::Recorder>(std::move(writer), room_header(config), recorder_options());
  apply_given();
}

void Room::Impl::resume() {
  journal::SqliteJournalOptions o;
  o.key = config.key;
  auto writer = journal::SqliteJournalWriter::resume(config.journal_path, o);
  const journal::ResumePoint from = writer->resumed_from();
  // The state is rebuilt as a replay of the samples would build it: the
  // given commands applied, every sample (and every key, with the samples it
  // made) fed to the layer, whose commands are then the journal's own.
  std::vector<CommandRecord> prior;
  std::optional<std::string> last_hash;
  std::size_t skip_samples = 0;
  std::size_t given_seen = 0;
  const journal::SqliteJournalReader reader(config.journal_path);
  reader.for_each(0, [&](std::size_t, const journal::Record& rec) {
    if (const auto* c = std::get_if<CommandRecord>(&rec)) {
      prior.push_back(*c);
      last_hash = c->hash;
      if (given_seen < config.given.size()) {
        construction.apply(nlohmann::json(c->command));
        ++given_seen;
      }
    } else if (const auto* s = std::get_if<Sample>(&rec)) {
      ++samples;
      note_sample(*s);
      if (skip_samples > 0) {
        --skip_samples;
      } else {
        layer.feed(*s);
      }
    } else if (const auto* e = std::get_if<EventRecord>(&rec)) {
      if (e->key == kUserEventKey) {
        const auto name = e->data.value("name", std::string());
        const auto user = e->data.value("user", int64_t{-1});
        if (!name.empty() && user >= 0) users[name] = RoomUser{user, name, 0};
      } else if (e->key == kPlacementEventKey && e->data.contains("user") && e->data["user"].is_number_integer()) {
        placements[e->data["user"].get<int64_t>()] = {{"pos", e->data.value("pos", ordered_json())},
                                                      {"rot", e->data.value("rot", ordered_json())}};
      } else if (e->key == kKeyEventKey) {
        interaction::KeyEvent k;
        k.t = e->t;
        k.user = e->data.value("user", int64_t{0});
        k.key = e->data.value("key", std::string());
        k.down = e->data.value("down", true);
        skip_samples += layer.feed_key(k).samples.size();
      }
    }
    last_t = std::max(last_t, journal::time_of(rec));
    return true;
  });
  commands = static_cast<int64_t>(prior.size());
  if (layer.command_count() + static_cast<int64_t>(given_seen) != commands ||
      (last_hash && *last_hash != state_hash(construction)))
    std::cerr << "c3d-class: room " << config.room << ": replaying its journal gave "
              << layer.command_count() + static_cast<int64_t>(given_seen) << " commands of " << commands
              << (last_hash && *last_hash != state_hash(construction) ? " and another state" : "")
              << "; the room continues from the replayed state\n";
  base_t = from.last_t;
  recorder = std::make_unique<journal::Recorder>(std::move(writer), from, prior, recorder_options());
}

int64_t Room::Impl::user_of(const std::string& name) const {
  const auto it = users.find(name);
  return it == users.end() ? -1 : it->second.user;
}

std::string Room::Impl::users_message(bool all) {
  // The message is the list of changed users' texts as they are: the same
  // bytes as dumping it whole, without parsing them again.
  std::string list;
  for (const auto& [name, u] : users) {
    std::string t = text(user_json(u));
    auto& sent = sent_users[u.user];
    if (!all && sent == t) continue;
    if (!list.empty()) list += ',';
    list += t;
    sent = std::move(t);
  }
  if (list.empty()) return "";
  return R"({"type":"users","users":[)" + list + "]}";
}

void Room::Impl::send_views() {
  if (const std::string u = users_message(false); !u.empty()) send_all(u, false);
  for (const auto& [name, u] : users) {
    std::string p = text(pip_json(u.user, layer.widgets(u.user), layer.view(u.user)));
    auto& last = sent_pips[u.user];
    if (p != last) {
      send_all(p, false);
      last = std::move(p);
    }
  }
  for (auto& [user, data] : previews) {
    ordered_json msg = data;
    msg["type"] = "preview";
    msg["user"] = user;
    send_all(text(msg), false);
  }
  previews.clear();
}

std::vector<std::string> Room::Impl::state_messages(std::vector<std::string>& binaries) const {
  std::vector<std::string> out;
  for (const auto& d : stream.current()) {
    out.push_back(text(d.meta));
    binaries.push_back(d.geometry ? *d.geometry : std::string());
  }
  return out;
}

void Room::Impl::send_all(const std::string& message, bool binary) {
  for (auto it = clients.begin(); it != clients.end();) {
    if (auto c = it->second.lock()) {
      binary ? c->send_binary(message) : c->send_text(message);
      ++it;
    } else {
      it = clients.erase(it);
    }
  }
}

Room::Room(RoomConfig config, FlushScheduler schedule_flush, SteadyClock clock)
    : config_(std::move(config)), impl_(std::make_unique<Impl>(config_, std::move(schedule_flush), std::move(clock))) {
  auto& m = *impl_;
  m.opened = m.clock();
  if (std::filesystem::exists(config_.journal_path)) m.resume();
  else m.start_new();
  m.stream.update(m.construction);
}

Room::~Room() {
  try {
    close();
  } catch (const std::exception& e) {
    std::cerr << "c3d-class: room " << config_.room << ": closing its journal: " << e.what() << "\n";
  }
}

double Room::session_time() const {
  std::lock_guard lock(impl_->mu);
  return impl_->now();
}

int64_t Room::join(const std::string& name, const std::shared_ptr<RoomClient>& client) {
  auto& m = *impl_;
  std::lock_guard lock(m.mu);
  if (m.closed) throw ClassError("the room is closed");
  int64_t user = m.user_of(name);
  if (user < 0) {
    if (m.users.size() >= config_.max_users)
      throw ClassError("the room is full (" + std::to_string(config_.max_users) + " users)");
    user = static_cast<int64_t>(m.users.size());
    m.users[name] = RoomUser{user, name, 0};
    m.record(EventRecord{std::max(m.last_t, m.now()), kUserEventKey, {{"user", user}, {"name", name}}});
  }
  ++m.users[name].connections;
  m.clients[client.get()] = client;
  ordered_json welcome = m.welcome(user);
  welcome["name"] = name;
  welcome["color"] = m.layer.view(user).color;
  welcome["placement"] = m.placements.count(user) ? m.placements[user] : ordered_json(nullptr);
  welcome["panel"] = {{"half_width", interaction::PanelGeometry::kHalfWidth},
                      {"half_height", interaction::PanelGeometry::kHalfHeight},
                      {"below", interaction::PanelGeometry::kBelow},
                      {"above", interaction::PanelGeometry::kAbove}};
  m.send_state(*client, welcome);
  m.want_flush(false, m.clock());  // the others see the user come
  return user;
}

void Room::watch(const std::shared_ptr<RoomClient>& client) {
  auto& m = *impl_;
  std::lock_guard lock(m.mu);
  m.clients[client.get()] = client;
  m.send_state(*client, m.welcome(std::nullopt));
}

void Room::Impl::send_state(RoomClient& client, const ordered_json& welcome) {
  Impl& m = *this;
  client.send_text(welcome.dump());
  std::vector<std::string> binaries;
  const auto objects = m.state_messages(binaries);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    client.send_text(objects[i]);
    if (!binaries[i].empty()) client.send_binary(binaries[i]);
  }
  ordered_json users = ordered_json::array();
  for (const auto& [name, u] : m.users) {
    users.push_back(m.user_json(u));
    client.send_text(pip_json(u.user, m.layer.widgets(u.user), m.layer.view(u.user)).dump());
  }
  client.send_text(ordered_json{{"type", "users"}, {"users", std::move(users)}}.dump());
  if (m.grade) client.send_text(tasks_message(*m.grade).dump());
}

void Room::leave(const RoomClient* client, std::optional<int64_t> user, const ConnectionClock& clock) {
  auto& m = *impl_;
  std::lock_guard lock(m.mu);
  m.clients.erase(client);
  if (!user) return;
  for (auto& [name, u] : m.users) {
    if (u.user != *user) continue;
    u.connections = std::max(0, u.connections - 1);
    if (!m.closed)
      m.record(EventRecord{std::max(m.last_t, m.now()), kConnectionEventKey,
                           {{"user", u.user}, {"connected", false}, {"clock_offset", clock.offset().value_or(0.0)}}});
  }
  m.want_flush(false, m.clock());
}

void Room::handle(int64_t user, ConnectionClock& clock, const ClientMessage& message, RoomClient& reply,
                  std::chrono::steady_clock::time_point arrived) {
  auto& m = *impl_;
  std::lock_guard lock(m.mu);
  if (m.closed) {
    reply.send_text(ordered_json{{"error", "the room is closed"}}.dump());
    return;
  }
  if (const auto* ping = std::get_if<PingMessage>(&message)) {
    reply.send_text(ordered_json{{"type", "pong"}, {"n", ping->n}, {"t", m.now()}}.dump());
    return;
  }
  const bool first = !clock.offset();
  const int64_t commands_before = m.commands;
  const double t_client = std::visit([](const auto& x) -> double {
    if constexpr (std::is_same_v<std::decay_t<decltype(x)>, PingMessage>) return 0.0;
    else return x.t;
  }, message);
  const double t = clock.session_time(t_client, m.now(), m.last_t);
  if (first)
    m.record(EventRecord{t, kConnectionEventKey, {{"user", user}, {"connected", true}, {"clock_offset", *clock.offset()}}});
  try {
    if (const auto* s = std::get_if<SampleMessage>(&message)) {
      Sample sample;
      sample.t = t;
      sample.device = interaction::device_name(s->device, user);
      sample.pos = s->pos;
      sample.rot = s->rot;
      sample.buttons = s->buttons;
      journal::validate_sample(sample, "the sample");
      m.record(sample);
      m.journal_output(m.layer.feed(sample));
    } else if (const auto* p = std::get_if<PlaceMessage>(&message)) {
      const ordered_json pose{{"pos", {p->pos.x(), p->pos.y(), p->pos.z()}},
                              {"rot", {p->rot[0], p->rot[1], p->rot[2], p->rot[3]}}};
      ordered_json data{{"user", user}};
      data.update(pose);
      m.record(EventRecord{t, kPlacementEventKey, std::move(data)});
      m.placements[user] = pose;
    } else if (const auto* k = std::get_if<KeyMessage>(&message)) {
      interaction::KeyEvent key{t, user, k->key, k->down};
      m.record(EventRecord{t, kKeyEventKey, {{"user", user}, {"key", k->key}, {"down", k->down}}});
      auto out = m.layer.feed_key(key);
      for (const auto& s : out.samples) m.record(s);
      m.journal_output(out);
    }
  } catch (const Error& e) {
    ++m.rejected;
    reply.send_text(ordered_json{{"error", e.what()}}.dump());
    return;
  }
  m.want_flush(m.commands != commands_before, arrived);
}

void Room::flush() {
  auto& m = *impl_;
  std::unique_lock lock(m.mu);
  m.flush_scheduled = false;
  const auto now = m.clock();
  if (m.retry_at && now >= *m.retry_at) m.retry_at.reset();
  SceneDiff diff = m.stream.update(m.construction, now);
  bool objects_sent = false;
  for (const auto& d : diff.changed) {
    m.send_all(text(d.meta), false);
    if (d.geometry) m.send_all(*d.geometry, true);
    objects_sent = true;
  }
  if (!diff.removed.empty()) {
    m.send_all(text({{"type", "removed"}, {"ids", diff.removed}}), false);
    objects_sent = true;
  }
  const auto micros = [](std::chrono::steady_clock::time_point since, std::chrono::steady_clock::time_point at) {
    const auto us = std::chrono::duration_cast<std::chrono::microseconds>(at - since).count();
    return static_cast<uint32_t>(std::max<int64_t>(0, us));
  };
  const auto sent_at = m.clock();
  if (objects_sent && m.first_unflushed) m.latency.updates.add(micros(*m.first_unflushed, sent_at));
  // The oldest change a costly drawing made now (or by the jobs) shows.
  const auto costly_since = m.mesh_wait_since ? m.mesh_wait_since : m.first_unflushed;
  if (diff.costly_drawn || !diff.jobs.empty()) m.mesh_wait_since.reset();
  if (diff.costly_drawn && costly_since) m.latency.meshes.add(micros(*costly_since, sent_at));
  if (diff.pending && !m.mesh_wait_since) m.mesh_wait_since = m.first_unflushed ? *m.first_unflushed : now;
  if (objects_sent || !diff.pending) m.first_unflushed.reset();
  if (now - m.views_sent >= kViewInterval) {
    m.later_scheduled = false;
    m.views_sent = now;
    m.send_views();
  } else {
    m.want_flush(false, now);  // the views when they are due
  }
  if (m.grade_unsent && m.grade) {
    m.send_all(text(tasks_message(*m.grade)), false);
    m.grade_unsent = false;
  }
  // A throttled drawing is made by the flush at its due time.
  if (diff.due && (!m.retry_at || *diff.due < *m.retry_at) && m.schedule_flush) {
    m.retry_at = diff.due;
    m.schedule_flush(*diff.due - now);
  }
  if (diff.jobs.empty()) return;
  // Costly drawings (a dragged surface's mesh) are made without the room's
  // lock, so the samples of every user go on meanwhile.
  lock.unlock();
  struct Made {
    std::optional<ObjectDrawing> drawing;
    std::chrono::steady_clock::duration cost;
  };
  std::vector<Made> made;
  for (const DrawJob& job : diff.jobs) {
    const auto start = std::chrono::steady_clock::now();
    Made x;
    try {
      x.drawing = job.draw(m.stream.drawing_options());
    } catch (const std::exception& e) {
      std::cerr << "c3d-class: room " << config_.room << ": drawing " << job.id << ": " << e.what() << "\n";
    }
    x.cost = std::chrono::steady_clock::now() - start;
    made.push_back(std::move(x));
  }
  lock.lock();
  bool committed = false;
  for (std::size_t i = 0; i < diff.jobs.size(); ++i) {
    if (!made[i].drawing) {
      m.stream.abandon(diff.jobs[i]);
      continue;
    }
    const ObjectDrawing& d = *made[i].drawing;
    if (!m.stream.commit(diff.jobs[i], d, made[i].cost)) continue;
    m.send_all(text(d.meta), false);
    if (d.geometry) m.send_all(*d.geometry, true);
    committed = true;
  }
  if (committed && costly_since) m.latency.meshes.add(micros(*costly_since, m.clock()));
  // What changed while they were drawn is drawn by the next flush.
  m.flush_soon();
}

void Room::flush_journal() {
  std::lock_guard lock(impl_->mu);
  if (impl_->recorder && !impl_->closed) impl_->recorder->flush();
}

void Room::close() {
  auto& m = *impl_;
  std::lock_guard lock(m.mu);
  if (m.closed) return;
  m.closed = true;
  if (m.recorder) m.recorder->close();
}

RoomStatus Room::status() const {
  const auto& m = *impl_;
  std::lock_guard lock(m.mu);
  RoomStatus s;
  s.room = config_.room;
  s.name = config_.name;
  s.exercise = config_.exercise;
  s.student = config_.student;
  for (const auto& [name, u] : m.users) s.users.push_back(u);
  std::sort(s.users.begin(), s.users.end(), [](const RoomUser& a, const RoomUser& b) { return a.user < b.user; });
  s.samples = m.samples;
  s.commands = static_cast<uint64_t>(m.commands);
  s.rejected = m.rejected;
  s.session_time = m.now();
  s.state_hash = state_hash(m.construction);
  s.grade = m.grade;
  return s;
}

int64_t Room::command_count() const {
  std::lock_guard lock(impl_->mu);
  return impl_->commands;
}

void Room::set_grade(grader::SessionResult grade) {
  auto& m = *impl_;
  std::lock_guard lock(m.mu);
  m.grade = std::move(grade);
  m.grade_unsent = true;
  m.want_flush(false, m.clock());
}

RoomLatency Room::latency() const {
  std::lock_guard lock(impl_->mu);
  return impl_->latency;
}

}  // namespace c3d::classroom

namespace c3d::classroom {

void Room::Impl::note_check_request(const EventRecord& e) {
  if (!e.data.contains("user") || !e.data["user"].is_number_integer()) return;
  check_requests.push_back({e.data["user"].get<int64_t>(), e.data.value("n", int64_t{0})});
  if (config.check_requested) config.check_requested();
}

bool Room::wants_check() const {
  std::lock_guard lock(impl_->mu);
  return !impl_->check_requests.empty();
}

std::vector<CheckRequest> Room::take_check_requests() {
  std::lock_guard lock(impl_->mu);
  return std::exchange(impl_->check_requests, {});
}

void Room::answer_checks(const grader::SessionResult& grade, const std::vector<CheckRequest>& requests) {
  auto& m = *impl_;
  std::lock_guard lock(m.mu);
  if (m.closed) return;
  for (const CheckRequest& r : requests) {
    const double t = std::max(m.last_t, m.now());
    const auto out = m.layer.answer_check(r.user, t, check_answer(grade, r.n));
    m.journal_output(out);
    for (const auto& e : out.events)
      if (e.key == "check") {
        ordered_json msg = e.data;
        msg["type"] = "check";
        m.send_all(text(msg), false);
      }
  }
  m.want_flush(false, m.clock());
}

}  // namespace c3d::classroom
