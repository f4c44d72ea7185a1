#pragma once
// Times from a message's arrival to the update it caused being handed to the
// connections' writers (the load benchmark's p50 and p99), in microseconds.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace c3d::classroom {

class LatencyStats {
 public:
  /// Keeps at most this many measurements (the first ones; a minute of a full class fits).
  static constexpr std::size_t kMaxKept = 4'000'000;
  void add(uint32_t microseconds);
  std::size_t count() const { return kept_.size(); }
  /// The q-quantile (0..1) of the kept measurements; 0 if none.
  uint32_t quantile(double q) const;
  uint32_t max() const;
  void merge(const LatencyStats& other);

 private:
  std::vector<uint32_t> kept_;
};

/// A room's two latencies. `updates`: from the arrival of a message that
/// changed the construction to the first update it caused being handed to
/// the writers (the dragged point, the highlight: what the pen waits for).
/// `meshes`: from the arrival of the oldest change a throttled drawing (a
/// dragged surface's mesh) did not show yet to that drawing being handed on.
struct RoomLatency {
  LatencyStats updates, meshes;
  void merge(const RoomLatency& other) {
    updates.merge(other.updates);
    meshes.merge(other.meshes);
  }
};

}  // namespace c3d::classroom
