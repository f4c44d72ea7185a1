#pragma once
// The class behind the server, without the network: the data directory
// (class key, list of rooms, journals), the exercises offered, the rooms and
// the live grader that keeps every exercise room's task statuses current.
// The server (class_server.h) speaks HTTP and WebSocket and calls this.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/classroom/room.h"
#include "c3d/classroom/room_directory.h"
#include "c3d/classroom/serve_options.h"
#include "c3d/grader/grading.h"

namespace c3d::classroom {

/// Arranges for room->flush() after a delay (zero: soon), on some thread.
using RoomFlushScheduler = std::function<void(const std::shared_ptr<Room>&, std::chrono::steady_clock::duration)>;

struct CreatedRoom {
  std::string room, code;
};

class Classroom {
 public:
  /// Opens (or makes) the data directory: the class key (made at first
  /// start, mode 0600), the rooms of its list, each resumed from its journal;
  /// loads and prepares the exercises. Throws ClassError.
  Classroom(const ServeOptions& options, RoomFlushScheduler schedule_flush);
  ~Classroom();
  Classroom(const Classroom&) = delete;
  Classroom& operator=(const Classroom&) = delete;

  /// A new room (or class, per_student) with a fresh join code. Throws
  /// ClassError for an unknown exercise, a bad name, too many rooms.
  CreatedRoom create_room(const std::string& name, const std::string& exercise, bool per_student);
  /// The room a join code and a student's name lead to: the code's room, or
  /// in a class the student's own room (made at their first join). nullptr
  /// for a code that opens nothing.
  std::shared_ptr<Room> room_for_join(const std::string& code, const std::string& name);
  std::shared_ptr<Room> find(const std::string& room) const;

  /// GET /api/rooms.
  nlohmann::ordered_json rooms_json() const;
  /// GET /api/exercises.
  nlohmann::ordered_json exercises_json() const;
  /// GET /api/journals: what can be replayed (the rooms' journals and --journal files).
  nlohmann::ordered_json journals_json() const;
  /// The file of a replayable journal by its name (a room id or a --journal file's name).
  std::optional<std::string> journal_path(const std::string& name) const;
  /// Every room's latency measurements, merged (the load benchmark).
  RoomLatency latency() const;

  const std::string& key() const { return key_; }
  const std::string& key_path() const { return key_path_; }
  bool key_created() const { return key_created_; }

  /// Stops the grader and closes every room's journal. Idempotent.
  void close();

 private:
  std::shared_ptr<Room> open_room(const RoomEntry& entry);
  /// DIR/rooms/ROOM.sqlite.
  std::string room_journal(const std::string& room) const;
  void grade_loop();

  ServeOptions options_;
  RoomFlushScheduler schedule_flush_;
  std::string key_, key_path_;
  bool key_created_ = false;
  std::map<std::string, std::shared_ptr<const grader::PreparedExercise>> exercises_;  // by id
  std::map<std::string, std::string> exercise_files_;                                 // id -> path
  std::map<std::string, std::string> journals_;                                       // --journal name -> path
  mutable std::mutex mu_;
  std::unique_ptr<RoomDirectory> directory_;
  std::map<std::string, std::shared_ptr<Room>> rooms_;
  std::map<std::string, int64_t> graded_commands_;  // room -> command count at its last grading
  std::thread grader_;
  std::mutex grade_mu_;
  std::condition_variable grade_cv_;
  bool stop_ = false;
  // A room's user asked for a self-check: the grading thread wakes early. Set
  // without grade_mu_ (rooms call it under their own lock, which the grading
  // thread takes while holding grade_mu_); a lost wake-up waits one pause.
  std::atomic<bool> check_wanted_{false};
  bool closed_ = false;
};

}  // namespace c3d::classroom
