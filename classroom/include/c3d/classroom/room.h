#pragma once
// A room of the classroom (shared/spec/classroom.md "Rooms"): one
// construction, one interaction layer, one journal, and the clients that
// draw it. Every message of a student goes the way every front end's input
// goes: the interaction layer turns samples and keys into commands, the
// kernel evaluates, the recorder journals (signed with the class key). So a
// room's journal is replayed, rendered and graded like any session.
//
// A room opened on an existing journal resumes it
// (SqliteJournalWriter::resume) and rebuilds its state by feeding the
// journal's records through a fresh interaction layer: the same samples give
// the same commands, so ids, users, selections and drags continue.
//
// Thread safety: every public function may be called from any thread; the
// room serializes them with its own lock. Clients are written to through
// RoomClient, which must not block.
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/classroom/client_message.h"
#include "c3d/classroom/connection_clock.h"
#include "c3d/classroom/latency_stats.h"
#include "c3d/classroom/scene_stream.h"
#include "c3d/core/construction.h"
#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/core/journal/journal_recorder.h"
#include "c3d/grader/grade_result.h"

namespace c3d::classroom {

/// The sending side of one connection (a student's or the teacher's).
class RoomClient {
 public:
  virtual ~RoomClient() = default;
  virtual void send_text(std::string text) = 0;
  virtual void send_binary(std::string bytes) = 0;
};

struct RoomConfig {
  std::string room;  // its id: the journal's file name
  std::string name;  // what the teacher called it
  std::string exercise;                       // exercise id, "" for none
  std::vector<nlohmann::ordered_json> given;  // the exercise's given commands
  std::string student;                        // a per-student room's student, else ""
  std::string journal_path;
  std::optional<std::string> key;  // the class key (HMAC of the chain)
  std::size_t max_users = 64;
  /// The exercise's self-check (grader::SelfCheck): Check on the PIP asks,
  /// the classroom's grading thread answers (answer_checks).
  bool self_check = false;
  int64_t max_checks = 0;  // per user, 0: no limit
  /// The exercise's forbidden operations and tools: not on the PIP.
  std::vector<std::string> forbidden;
  /// Called (with the room's lock held: it must not block or call the room)
  /// when a user asks for a check.
  std::function<void()> check_requested;
};

/// A user's press of Check, waiting for the grader.
struct CheckRequest {
  int64_t user = 0;
  int64_t n = 0;  // the user's checks so far, this one included
};

using SteadyClock = std::function<std::chrono::steady_clock::time_point()>;
/// Asks for Room::flush() to be called after a delay (zero: as soon as possible).
using FlushScheduler = std::function<void(std::chrono::steady_clock::duration)>;

/// Users' poses, panels and previews are sent at most this often (the
/// construction's changes at once): a class of 30 at 90 Hz would otherwise
/// send each client 8,100 pose updates a second.
inline constexpr std::chrono::milliseconds kViewInterval{33};

/// Journal records the classroom adds (docs/classroom.md).
inline constexpr const char* kUserEventKey = "class_user";
inline constexpr const char* kConnectionEventKey = "class_connection";
inline constexpr const char* kKeyEventKey = "class_key";
inline constexpr const char* kPlacementEventKey = "class_placement";

struct RoomUser {
  int64_t user = 0;
  std::string name;
  int connections = 0;
};

struct RoomStatus {
  std::string room, name, exercise, student;
  std::vector<RoomUser> users;
  uint64_t samples = 0, commands = 0, rejected = 0;
  double session_time = 0;
  std::string state_hash;  // of the construction now
  std::optional<grader::SessionResult> grade;  // the latest live grading
};

class Room {
 public:
  /// Opens the room: a new journal (header, then the given commands), or the
  /// existing one resumed and replayed. `schedule_flush` is called when
  /// there is something to send (at most once for now and once for later
  /// until the next flush()); the server then calls flush() on one of its
  /// threads. Throws ClassError or JournalError.
  Room(RoomConfig config, FlushScheduler schedule_flush, SteadyClock clock = {});
  ~Room();
  Room(const Room&) = delete;
  Room& operator=(const Room&) = delete;

  /// A student joins under `name` (the same name is the same user) and gets
  /// the room's whole state. Throws ClassError when the room is full.
  int64_t join(const std::string& name, const std::shared_ptr<RoomClient>& client);
  /// A watcher (the teacher) gets the state and every update, as no user.
  void watch(const std::shared_ptr<RoomClient>& client);
  /// The connection is gone (joined as `user`, or a watcher: nullopt).
  void leave(const RoomClient* client, std::optional<int64_t> user, const ConnectionClock& clock);

  /// One message of user `user`'s connection. A rejected message (a
  /// ClassError from parsing, a sample the journal refuses) gets its error
  /// sent back to `reply` and changes nothing.
  void handle(int64_t user, ConnectionClock& clock, const ClientMessage& message, RoomClient& reply,
              std::chrono::steady_clock::time_point arrived);

  /// Sends what changed since the last flush to every client: the
  /// construction's changes always, the users' views once kViewInterval has
  /// passed since they were last sent (else a later flush is scheduled).
  void flush();

  /// Commits everything journaled so far (the live grader reads the file).
  void flush_journal();
  /// Closes the journal (the room takes no more messages). Idempotent.
  void close();

  RoomStatus status() const;
  /// Commands journaled so far (the live grader grades again when they change).
  int64_t command_count() const;
  void set_grade(grader::SessionResult grade);
  /// Whether users wait for a check, and the requests (taken: the next call gives the newer ones).
  bool wants_check() const;
  std::vector<CheckRequest> take_check_requests();
  /// Answers the requests with a grading of the journal made after they came:
  /// per task done / not yet and the diagnosis note, shown on each asking
  /// user's PIP, journaled as "check" events and sent to every client as a
  /// "check" message (docs/classroom.md "Self-check").
  void answer_checks(const grader::SessionResult& grade, const std::vector<CheckRequest>& requests);
  const RoomConfig& config() const { return config_; }
  /// Session time now (seconds since the journal's start, continued across restarts).
  double session_time() const;
  RoomLatency latency() const;

 private:
  struct Impl;
  RoomConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace c3d::classroom
