#include "c3d/classroom/classroom.h"

#include <filesystem>
#include <iostream>

#include "c3d/classroom/class_error.h"
#include "c3d/classroom/secrets.h"
#include "c3d/core/journal/key_file.h"
#include "task_messages.h"

namespace c3d::classroom {

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

/// A student's or room's name: 1 to 64 bytes of UTF-8 without control characters.
void check_name(const std::string& name, const char* what) {
  if (name.empty() || name.size() > 64) throw ClassError(std::string(what) + " must be 1 to 64 characters");
  for (unsigned char c : name)
    if (c < 0x20 || c == 0x7f) throw ClassError(std::string(what) + " must not hold control characters");
  if (!nlohmann::json::accept("\"" + name + "\"")) throw ClassError(std::string(what) + " must be UTF-8 text");
}

}  // namespace

Classroom::Classroom(const ServeOptions& options, RoomFlushScheduler schedule_flush)
    : options_(options), schedule_flush_(std::move(schedule_flush)) {
  if (options_.data_dir.empty()) throw ClassError("--data: a data directory is needed");
  std::error_code ec;
  fs::create_directories(fs::path(options_.data_dir) / "rooms", ec);
  if (ec) throw ClassError(options_.data_dir + ": cannot make the data directory: " + ec.message());
  key_path_ = (fs::path(options_.data_dir) / "class.key").string();
  try {
    key_ = journal::read_or_create_key_file(key_path_, &key_created_);
  } catch (const Error& e) {
    throw ClassError(e.what());
  }
  for (const auto& path : options_.exercises) {
    grader::Exercise ex;
    try {
      ex = grader::load_exercise(path);
    } catch (const Error& e) {
      throw ClassError(path + ": " + e.what());
    }
    if (exercises_.count(ex.id)) throw ClassError(path + ": exercise \"" + ex.id + "\" is given twice");
    exercise_files_[ex.id] = path;
    const std::string id = ex.id;
    exercises_[id] = std::make_shared<const grader::PreparedExercise>(grader::prepare_exercise(std::move(ex)));
  }
  for (const auto& path : options_.journals) {
    if (!fs::is_regular_file(path)) throw ClassError(path + ": no such journal");
    std::string name = slug(fs::path(path).stem().string());
    for (int k = 2; journals_.count(name); ++k) name = slug(fs::path(path).stem().string()) + "-" + std::to_string(k);
    journals_[name] = fs::absolute(path).string();
  }
  directory_ = std::make_unique<RoomDirectory>(options_.data_dir);
  // A class (per_student) has no construction of its own; its students' rooms do.
  for (const auto& e : directory_->entries()) rooms_[e.room] = e.per_student ? nullptr : open_room(e);
  grader_ = std::thread([this] { grade_loop(); });
}

Classroom::~Classroom() { close(); }

std::string Classroom::room_journal(const std::string& room) const {
  return (fs::path(options_.data_dir) / "rooms" / (room + ".sqlite")).string();
}

std::shared_ptr<Room> Classroom::open_room(const RoomEntry& e) {
  RoomConfig c;
  c.room = e.room;
  c.name = e.name;
  c.exercise = e.exercise;
  c.student = e.student;
  c.journal_path = room_journal(e.room);
  c.key = key_;
  c.max_users = options_.limits.max_users_per_room;
  if (!e.exercise.empty()) {
    const auto it = exercises_.find(e.exercise);
    if (it == exercises_.end())
      throw ClassError("room \"" + e.room + "\" is for exercise \"" + e.exercise +
                       "\", which was not given (--exercise)");
    for (const auto& g : it->second->exercise.given) c.given.push_back(ordered_json(g));
    c.self_check = it->second->exercise.self_check.allowed;
    c.max_checks = it->second->exercise.self_check.max_checks;
    c.forbidden = it->second->exercise.forbidden_ops;
    c.check_requested = [this] {
      check_wanted_ = true;
      grade_cv_.notify_all();
    };
  }
  // The room exists before its flush callback can name it.
  auto holder = std::make_shared<std::weak_ptr<Room>>();
  auto schedule = schedule_flush_;
  auto room = std::make_shared<Room>(std::move(c), [holder, schedule](std::chrono::steady_clock::duration delay) {
    if (auto r = holder->lock(); r && schedule) schedule(r, delay);
  });
  *holder = room;
  return room;
}

CreatedRoom Classroom::create_room(const std::string& name, const std::string& exercise, bool per_student) {
  check_name(name, "the room's name");
  if (!exercise.empty() && !exercises_.count(exercise))
    throw ClassError("unknown exercise \"" + exercise + "\" (the server offers: " +
                     [&] {
                       std::string s;
                       for (const auto& [id, e] : exercises_) s += (s.empty() ? "" : ", ") + id;
                       return s.empty() ? std::string("none") : s;
                     }() +
                     ")");
  std::lock_guard lock(mu_);
  if (closed_) throw ClassError("the server is stopping");
  if (rooms_.size() >= options_.limits.max_rooms) throw ClassError("too many rooms");
  RoomEntry e;
  e.room = directory_->fresh_id(name);
  e.name = name;
  e.exercise = exercise;
  e.code = make_join_code();
  e.per_student = per_student;
  auto room = per_student ? nullptr : open_room(e);
  directory_->add(e);
  rooms_[e.room] = room;
  return {e.room, e.code};
}

std::shared_ptr<Room> Classroom::room_for_join(const std::string& typed_code, const std::string& name) {
  const std::string code = normalized_join_code(typed_code);
  check_name(name, "the student's name");
  std::lock_guard lock(mu_);
  if (closed_) return nullptr;
  const RoomEntry* entry = nullptr;
  for (const auto& e : directory_->entries())
    if (!e.code.empty() && same_secret(e.code, code)) entry = &e;
  if (!entry) return nullptr;
  if (!entry->per_student) return rooms_[entry->room];
  for (const auto& e : directory_->entries())
    if (e.parent == entry->room && e.student == name) return rooms_[e.room];
  if (rooms_.size() >= options_.limits.max_rooms) throw ClassError("too many rooms");
  RoomEntry own;
  own.room = directory_->fresh_id(entry->room + "-" + name);
  own.name = entry->name + ": " + name;
  own.exercise = entry->exercise;
  own.parent = entry->room;
  own.student = name;
  auto room = open_room(own);
  directory_->add(own);
  rooms_[own.room] = room;
  return room;
}

std::shared_ptr<Room> Classroom::find(const std::string& room) const {
  std::lock_guard lock(mu_);
  const auto it = rooms_.find(room);
  return it == rooms_.end() ? nullptr : it->second;
}

ordered_json Classroom::rooms_json() const {
  std::vector<std::pair<RoomEntry, std::shared_ptr<Room>>> list;
  {
    std::lock_guard lock(mu_);
    for (const auto& e : directory_->entries()) list.emplace_back(e, rooms_.at(e.room));
  }
  ordered_json out = ordered_json::array();
  for (const auto& [e, room] : list) {
    ordered_json r{{"room", e.room}, {"name", e.name}, {"exercise", e.exercise}, {"code", e.code},
                   {"per_student", e.per_student}, {"class", e.parent}, {"student", e.student}};
    r["users"] = ordered_json::array();
    r["samples"] = 0;
    r["commands"] = 0;
    r["tasks"] = nullptr;
    if (room) {
      const RoomStatus s = room->status();
      for (const auto& u : s.users)
        r["users"].push_back({{"user", u.user}, {"name", u.name}, {"connected", u.connections > 0}});
      r["samples"] = s.samples;
      r["commands"] = s.commands;
      r["rejected"] = s.rejected;
      r["session_time"] = s.session_time;
      r["state_hash"] = s.state_hash;
      if (s.grade) r["tasks"] = tasks_json(*s.grade);
    }
    out.push_back(std::move(r));
  }
  return out;
}

ordered_json Classroom::exercises_json() const {
  ordered_json out = ordered_json::array();
  for (const auto& [id, e] : exercises_) {
    ordered_json tasks = ordered_json::array();
    for (const auto& t : e->exercise.tasks) tasks.push_back(t.name);
    out.push_back({{"exercise", id}, {"title", e->exercise.title}, {"tasks", std::move(tasks)}});
  }
  return out;
}

ordered_json Classroom::journals_json() const {
  ordered_json out = ordered_json::array();
  {
    std::lock_guard lock(mu_);
    for (const auto& e : directory_->entries())
      if (!e.per_student) out.push_back({{"name", e.room}, {"room", e.room}, {"title", e.name}});
  }
  for (const auto& [name, path] : journals_)
    out.push_back({{"name", name}, {"room", nullptr}, {"title", fs::path(path).filename().string()}});
  return out;
}

std::optional<std::string> Classroom::journal_path(const std::string& name) const {
  if (const auto it = journals_.find(name); it != journals_.end()) return it->second;
  std::lock_guard lock(mu_);
  const RoomEntry* e = directory_->find(name);
  if (!e || e->per_student) return std::nullopt;
  return room_journal(e->room);
}

RoomLatency Classroom::latency() const {
  RoomLatency all;
  std::lock_guard lock(mu_);
  for (const auto& [id, room] : rooms_)
    if (room) all.merge(room->latency());
  return all;
}

void Classroom::grade_loop() {
  // Grading replays the room's journal with the exercise's trials (its cost
  // grows with the session), so it runs here, off the network threads, for
  // rooms whose commands changed, and never takes more than a fifth of the
  // time: after a grading that took d, the next waits max(1 s, 4 d).
  std::unique_lock lock(grade_mu_);
  auto pause = std::chrono::steady_clock::duration(std::chrono::seconds(1));
  while (!stop_) {
    grade_cv_.wait_for(lock, pause, [&] { return stop_ || check_wanted_.load(); });
    if (stop_) break;
    check_wanted_ = false;
    std::vector<std::shared_ptr<Room>> due;
    {
      std::lock_guard rooms_lock(mu_);
      for (const auto& [id, room] : rooms_) {
        if (!room || room->config().exercise.empty()) continue;
        const int64_t n = room->command_count();
        const auto it = graded_commands_.find(id);
        if (it != graded_commands_.end() && it->second == n && !room->wants_check()) continue;
        graded_commands_[id] = n;
        due.push_back(room);
      }
    }
    lock.unlock();
    const auto start = std::chrono::steady_clock::now();
    for (const auto& room : due) {
      const auto& ex = exercises_.at(room->config().exercise);
      // Requests taken before the journal is flushed: the grading sees the construction they asked about.
      const auto checks = room->take_check_requests();
      room->flush_journal();
      auto grade = grader::grade_session(*ex, room->config().journal_path);
      if (!checks.empty()) room->answer_checks(grade, checks);
      room->set_grade(std::move(grade));
    }
    pause = std::max<std::chrono::steady_clock::duration>(std::chrono::seconds(1),
                                                          4 * (std::chrono::steady_clock::now() - start));
    lock.lock();
  }
}

void Classroom::close() {
  {
    std::lock_guard lock(grade_mu_);
    stop_ = true;
  }
  grade_cv_.notify_all();
  if (grader_.joinable()) grader_.join();
  std::map<std::string, std::shared_ptr<Room>> rooms;
  {
    std::lock_guard lock(mu_);
    if (closed_) return;
    closed_ = true;
    rooms = rooms_;
  }
  for (auto& [id, room] : rooms) {
    if (!room) continue;
    try {
      room->close();
    } catch (const std::exception& e) {
      std::cerr << "c3d-class: room " << id << ": " << e.what() << "\n";
    }
  }
}

}  // namespace c3d::classroom
