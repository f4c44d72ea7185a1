#include "c3d/classroom/latency_stats.h"

#include <algorithm>
#include <cmath>

namespace c3d::classroom {

void LatencyStats::add(uint32_t us) {
  if (kept_.size() < kMaxKept) kept_.push_back(us);
}

uint32_t LatencyStats::quantile(double q) const {
  if (kept_.empty()) return 0;
  std::vector<uint32_t> v = kept_;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1) + 0.5)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

uint32_t LatencyStats::max() const { return kept_.empty() ? 0 : *std::max_element(kept_.begin(), kept_.end()); }

void LatencyStats::merge(const LatencyStats& other) {
  for (uint32_t v : other.kept_) add(v);
}

}  // namespace c3d::classroom
