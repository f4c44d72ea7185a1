#include "c3d/core/interaction/picking.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <unordered_map>

#include "interaction/pick_proxy.h"

namespace c3d::interaction {

namespace {

/// Objects whose inflated box covers more cells than this are tested on every
/// query instead of being entered into the grid.
constexpr int64_t kMaxCellsPerObject = 4096;
constexpr int64_t kCellRange = int64_t(1) << 20;  // cell coordinates in (-2^20, 2^20)

uint64_t cell_key(int64_t ix, int64_t iy, int64_t iz) {
  return (uint64_t(ix + kCellRange) << 42) | (uint64_t(iy + kCellRange) << 21) |
         uint64_t(iz + kCellRange);
}

}  // namespace

struct PickIndex::Impl {
  struct Entry {
    bool live = false;
    uint32_t seen = 0;
    bool defined = false;
    std::optional<Value> value;  // a copy: keeps the geometry alive, so identity is exact
    bool visible = true;
    int64_t layer = 0;
    Kind kind = Kind::Point;
    std::string id;
    std::optional<detail::PickProxy> proxy;
    bool large = false;
    std::array<int64_t, 6> cells{};  // ix0, iy0, iz0, ix1, iy1, iz1 when in the grid
  };

  double radius, cell;
  std::vector<Entry> entries;  // by slot
  std::unordered_map<uint64_t, std::vector<int>> grid;  // looked up only, never iterated
  std::vector<int> large;                               // ascending slots
  uint32_t epoch = 0;
  std::size_t rebuilt = 0;

  void remove(int slot) {
    Entry& e = entries[slot];
    if (!e.proxy) return;
    if (e.large) {
      large.erase(std::find(large.begin(), large.end(), slot));
    } else {
      for (int64_t ix = e.cells[0]; ix <= e.cells[3]; ++ix)
        for (int64_t iy = e.cells[1]; iy <= e.cells[4]; ++iy)
          for (int64_t iz = e.cells[2]; iz <= e.cells[5]; ++iz) {
            auto it = grid.find(cell_key(ix, iy, iz));
            auto& v = it->second;
            v.erase(std::find(v.begin(), v.end(), slot));
            if (v.empty()) grid.erase(it);
          }
    }
    e.proxy.reset();
    e.large = false;
  }

  void insert(int slot) {
    Entry& e = entries[slot];
    if (!e.proxy) return;
    const Vec3 lo = e.proxy->box.min - Vec3::Constant(radius);
    const Vec3 hi = e.proxy->box.max + Vec3::Constant(radius);
    std::array<int64_t, 6> c{};
    int64_t count = 1;
    bool in_range = true;
    for (int k = 0; k < 3; ++k) {
      const double a = std::floor(lo[k] / cell), b = std::floor(hi[k] / cell);
      if (!(a > -double(kCellRange) && b < double(kCellRange))) {
        in_range = false;
        break;
      }
      c[k] = static_cast<int64_t>(a);
      c[k + 3] = static_cast<int64_t>(b);
      count *= c[k + 3] - c[k] + 1;
      if (count > kMaxCellsPerObject) break;
    }
    if (!in_range || count > kMaxCellsPerObject) {
      e.large = true;
      large.insert(std::lower_bound(large.begin(), large.end(), slot), slot);
      return;
    }
    e.cells = c;
    for (int64_t ix = c[0]; ix <= c[3]; ++ix)
      for (int64_t iy = c[1]; iy <= c[4]; ++iy)
        for (int64_t iz = c[2]; iz <= c[5]; ++iz) grid[cell_key(ix, iy, iz)].push_back(slot);
  }

  bool passes(int slot, const PickFilter& f) const {
    const Entry& e = entries[slot];
    if (!f.kinds.contains(e.kind)) return false;
    if (std::find(f.hidden_layers.begin(), f.hidden_layers.end(), e.layer) != f.hidden_layers.end())
      return false;
    if (f.only_slots &&
        std::find(f.only_slots->begin(), f.only_slots->end(), slot) == f.only_slots->end())
      return false;
    return true;
  }

  /// Calls visit(slot) for every candidate of q (each once).
  template <class F>
  void candidates(const Vec3& q, F&& visit) const {
    for (int s : large) visit(s);
    if (!q.allFinite()) return;
    int64_t k[3];
    for (int i = 0; i < 3; ++i) {
      const double a = std::floor(q[i] / cell);
      if (!(a > -double(kCellRange) && a < double(kCellRange))) return;
      k[i] = static_cast<int64_t>(a);
    }
    auto it = grid.find(cell_key(k[0], k[1], k[2]));
    if (it == grid.end()) return;
    for (int s : it->second) visit(s);
  }

  std::vector<PickHit> hits(const Vec3& q, const PickFilter& f, bool all) const {
    const double r2 = radius * radius;
    std::vector<PickHit> out;
    std::tuple<int, double, int> best{3, 0.0, -1};
    candidates(q, [&](int slot) {
      if (!passes(slot, f)) return;
      const Entry& e = entries[slot];
      const double d2 = e.proxy->squared_distance(q, r2);
      if (!(d2 <= r2)) return;
      const double d = std::sqrt(d2);
      const int cls = e.proxy->pick_class;
      if (all) {
        out.push_back({slot, e.id, e.kind, d});
      } else if (std::tuple<int, double, int>{cls, d, slot} < best || std::get<2>(best) < 0) {
        best = {cls, d, slot};
      }
    });
    if (all) {
      std::sort(out.begin(), out.end(), [&](const PickHit& a, const PickHit& b) {
        const int ca = entries[a.slot].proxy->pick_class;
        const int cb = entries[b.slot].proxy->pick_class;
        return std::tie(ca, a.distance, a.slot) < std::tie(cb, b.distance, b.slot);
      });
    } else if (std::get<2>(best) >= 0) {
      const int slot = std::get<2>(best);
      out.push_back({slot, entries[slot].id, entries[slot].kind, std::get<1>(best)});
    }
    return out;
  }
};

PickIndex::PickIndex(double radius, double cell)
    : impl_(std::make_unique<Impl>()), radius_(radius) {
  impl_->radius = radius;
  impl_->cell = cell;
}
PickIndex::~PickIndex() = default;
PickIndex::PickIndex(PickIndex&&) noexcept = default;
PickIndex& PickIndex::operator=(PickIndex&&) noexcept = default;

std::size_t PickIndex::sync(const Construction& c) {
  Impl& m = *impl_;
  const uint32_t epoch = ++m.epoch;
  std::size_t rebuilt = 0;
  for (const ObjectView& o : c.objects()) {
    if (static_cast<std::size_t>(o.slot) >= m.entries.size()) m.entries.resize(o.slot + 1);
    Impl::Entry& e = m.entries[o.slot];
    e.seen = epoch;
    const bool defined = o.evaluation.defined();
    const Attributes& a = o.definition.attributes;
    const bool same = e.live && e.defined == defined && e.visible == a.visible &&
                      e.layer == a.layer &&
                      (!defined || detail::same_value(*e.value, *o.evaluation.value));
    if (same) continue;
    m.remove(o.slot);
    e.live = true;
    e.defined = defined;
    e.visible = a.visible;
    e.layer = a.layer;
    e.kind = o.evaluation.kind;
    if (e.id.empty()) e.id = o.definition.id;
    e.value = o.evaluation.value;
    if (defined && a.visible) e.proxy = detail::make_proxy(*e.value);
    ++rebuilt;
    m.insert(o.slot);
  }
  for (std::size_t s = 0; s < m.entries.size(); ++s) {
    Impl::Entry& e = m.entries[s];
    if (e.live && e.seen != epoch) {
      m.remove(static_cast<int>(s));
      e = Impl::Entry{};
    }
  }
  m.rebuilt += rebuilt;
  return rebuilt;
}

std::optional<PickHit> PickIndex::nearest(const Vec3& q, const PickFilter& filter) const {
  auto h = impl_->hits(q, filter, false);
  if (h.empty()) return std::nullopt;
  return h.front();
}

std::vector<PickHit> PickIndex::within(const Vec3& q, const PickFilter& filter) const {
  return impl_->hits(q, filter, true);
}

std::optional<double> PickIndex::distance(int slot, const Vec3& q) const {
  if (slot < 0 || static_cast<std::size_t>(slot) >= impl_->entries.size()) return std::nullopt;
  const auto& e = impl_->entries[slot];
  if (!e.proxy) return std::nullopt;
  return std::sqrt(e.proxy->squared_distance(q, std::numeric_limits<double>::infinity()));
}

PickIndex::Stats PickIndex::stats() const {
  Stats s;
  for (const auto& e : impl_->entries) s.objects += e.proxy ? 1 : 0;
  s.cells = impl_->grid.size();
  s.large = impl_->large.size();
  s.rebuilt = impl_->rebuilt;
  return s;
}

}  // namespace c3d::interaction
