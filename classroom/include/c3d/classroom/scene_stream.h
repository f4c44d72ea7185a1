#pragma once
// The construction as a stream of drawings (object_drawing.h): each call to
// update() gives the objects that are new or changed since the last call and
// the ids that are gone, so a client is sent only what changed. An object
// changed when its value did (curves, surfaces and solids by the identity of
// their immutable geometry, which the stream holds so identity cannot be
// reused; other values by their numbers), or its attributes, or whether it is
// defined.
//
// Remeshing is throttled by its cost: an object whose drawing took more than
// `throttle_above` is redrawn at most every max(min_interval, 10 x its cost)
// while it keeps changing (a surface dragged by a point), so that the pen's
// samples never wait for the mesher; update() then reports it as pending with
// the time it is due, and a call at that time draws its latest state.
//
// With `defer_costly`, update() does not draw such an object at all: it hands
// back a DrawJob (copies of the object's definition and evaluation, whose
// geometry is immutable) that the caller draws wherever it likes, outside
// its locks, and gives back to commit(). One job per object is in flight at
// a time; changes meanwhile wait for the next update() after the commit.
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "c3d/classroom/object_drawing.h"
#include "c3d/core/construction.h"

namespace c3d::classroom {

/// A costly drawing to be made outside the stream (defer_costly).
struct DrawJob {
  std::string id;
  uint64_t entry = 0;  // which entry of that id (an id deleted and made again is another)
  uint32_t rev = 0;
  int slot = 0;
  Definition definition;
  Evaluation evaluation;
  ObjectDrawing draw(const DrawingOptions& options) const;
};

struct SceneDiff {
  std::vector<ObjectDrawing> changed;  // in creation order
  std::vector<std::string> removed;
  bool pending = false;       // a change is neither drawn nor being drawn (throttled, or its object in flight)
  bool costly_drawn = false;  // an object whose drawing is throttled was drawn
  // When the earliest throttled object may be drawn; unset when nothing
  // waits for time (an in-flight job's commit is what an update waits for).
  std::optional<std::chrono::steady_clock::time_point> due;
  std::vector<DrawJob> jobs;  // defer_costly: drawings to make, then commit()
};

struct ThrottleOptions {
  std::chrono::microseconds throttle_above{2000};
  std::chrono::microseconds min_interval{50000};
  bool defer_costly = false;
};

class SceneStream {
 public:
  explicit SceneStream(DrawingOptions drawing = {}, ThrottleOptions throttle = {});

  /// What changed since the last call. `now` decides throttling only.
  SceneDiff update(const Construction& construction,
                   std::chrono::steady_clock::time_point now = std::chrono::steady_clock::now());
  /// Takes a deferred job's drawing back; false when it is stale (the object
  /// was deleted meanwhile): then nothing is to be sent.
  bool commit(const DrawJob& job, ObjectDrawing drawing, std::chrono::steady_clock::duration cost);
  /// Gives up a job whose drawing failed: the object is drawn again when it next changes.
  void abandon(const DrawJob& job);
  const DrawingOptions& drawing_options() const { return drawing_; }
  /// Every object as last drawn (for a client that just connected), in creation order.
  std::vector<ObjectDrawing> current() const;
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    uint64_t serial = 0;
    bool in_flight = false;
    int slot = 0;
    std::optional<Value> value;  // held: keeps curve/surface/solid identity
    Attributes attributes;
    bool defined = false;
    std::string reason;
    uint32_t rev = 0;
    ObjectDrawing drawing;
    std::chrono::steady_clock::duration cost{};
    std::chrono::steady_clock::time_point drawn_at{};
  };
  DrawingOptions drawing_;
  ThrottleOptions throttle_;
  std::map<std::string, Entry> entries_;
  uint64_t next_serial_ = 1;
};

/// Exactly the same value: the same geometry object for curves, surfaces and
/// solids, the same numbers otherwise.
bool same_value(const Value& a, const Value& b);

}  // namespace c3d::classroom
