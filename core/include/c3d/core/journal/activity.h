#pragma once
// How a session went, per user, from its records alone (no grading): time on
// task, commands, undos and redos, drags and the path of the dragged points,
// PIP errors (status lines marked as errors), menus opened, idle time, and a
// short timeline of what happened when. Commands count for the user of their
// record; UI events for their "user" field (docs/interaction.md "UI events").
// Records are added in session order; the same records give the same figures.
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/journal/records.h"
#include "c3d/core/vec.h"

namespace c3d::journal {

struct ActivityOptions {
  /// A gap longer than this between two activities (commands and UI events
  /// other than gaze) is idle time (seconds).
  double idle_after = 10;
  /// At most this many timeline entries a user; later ones are counted in
  /// UserActivity::timeline_omitted.
  std::size_t max_timeline = 500;
};

/// One thing on a user's timeline.
struct TimelineEntry {
  enum class Kind : uint8_t {
    Create,  // a creating command (text: the operation)
    Edit,    // set or delete (text: the operation)
    Undo,
    Redo,
    Drag,    // the moves of one drag, from t to end (text: the point)
    Error,   // a status line marked as an error (text: the message)
    Menu,    // a menu opened (text: its name)
  };
  Kind kind = Kind::Create;
  double t = 0, end = 0;  // session seconds; end > t only for drags
  std::string text;
};
std::string_view timeline_kind_name(TimelineEntry::Kind k);

/// One self-check's answer ("check" event): the user's n-th check, when, and
/// how many of the exercise's tasks it found done.
struct CheckAnswer {
  int64_t n = 0;
  double t = 0;
  bool graded = false;  // false: the grader could not grade the construction
  int64_t done = 0, total = 0;
};

struct UserActivity {
  int64_t user = 0;
  double first_t = 0, last_t = 0;  // first and last activity (session seconds)
  double time_on_task = 0;         // last_t - first_t
  std::size_t commands = 0;        // every command of the user
  std::size_t creating = 0, edits = 0, undos = 0, redos = 0;
  std::size_t drags = 0;           // drags (moves with one drag token; a move without one is a drag of its own)
  std::size_t moves = 0;           // move commands
  /// Metres the dragged points travelled: the steps between consecutive
  /// positions of a point (made with `at`, moved with `to`); a step from an
  /// unknown position (a glued point's first move, the first move after an
  /// undo or redo) is not counted.
  double drag_path = 0;
  std::size_t pip_errors = 0;      // "status" events with error true
  std::size_t checks = 0;          // self-checks answered ("check" events)
  std::vector<CheckAnswer> check_answers;  // each of them, in order
  std::size_t animations = 0;      // animation runs ("animation" events of phase start)
  std::size_t menu_opens = 0;      // "menu" events that open a menu other than the one open
  std::vector<std::string> menus;  // the menus opened, each once, in the order first opened
  double idle_time = 0;            // the sum of the gaps longer than idle_after
  std::size_t idle_periods = 0;
  std::vector<TimelineEntry> timeline;
  std::size_t timeline_omitted = 0;
};

/// Adds up the records of one session.
class ActivityCounter {
 public:
  explicit ActivityCounter(ActivityOptions options = {});
  ~ActivityCounter();
  ActivityCounter(ActivityCounter&&) noexcept;
  ActivityCounter& operator=(ActivityCounter&&) noexcept;

  void add(const Record& record);
  void add_command(const CommandRecord& command);
  void add_event(const EventRecord& event);

  /// The users seen so far, ascending by user.
  std::vector<UserActivity> users() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A user's figures as JSON (the timeline too when `timeline`): the shape of
/// `c3d journal info --metrics` and of c3d-grade's "process" (docs/grader.md).
nlohmann::ordered_json activity_to_json(const UserActivity& a, bool timeline);

}  // namespace c3d::journal
