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

}  // namespace c3d::classroom
