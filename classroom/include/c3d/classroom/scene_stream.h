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
// samples never wait for the mesher; update() then reports it as pending and
// a later call draws its final state.
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "c3d/classroom/object_drawing.h"
#include "c3d/core/construction.h"

namespace c3d::classroom {

struct SceneDiff {
  std::vector<ObjectDrawing> changed;  // in creation order
  std::vector<std::string> removed;
  bool pending = false;  // throttled objects wait for a later update()
};

struct ThrottleOptions {
  std::chrono::microseconds throttle_above{2000};
  std::chrono::microseconds min_interval{50000};
};

class SceneStream {
 public:
  explicit SceneStream(DrawingOptions drawing = {}, ThrottleOptions throttle = {});

  /// What changed since the last call. `now` decides throttling only.
  SceneDiff update(const Construction& construction,
                   std::chrono::steady_clock::time_point now = std::chrono::steady_clock::now());
  /// Every object as last drawn (for a client that just connected), in creation order.
  std::vector<ObjectDrawing> current() const;
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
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
};

/// Exactly the same value: the same geometry object for curves, surfaces and
/// solids, the same numbers otherwise.
bool same_value(const Value& a, const Value& b);

}  // namespace c3d::classroom
