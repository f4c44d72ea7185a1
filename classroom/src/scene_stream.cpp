#include "c3d/classroom/scene_stream.h"

#include <algorithm>
#include <set>

namespace c3d::classroom {

namespace {

bool eq(const Vec3& a, const Vec3& b) { return a == b; }

struct SameValue {
  const Value& other;
  bool operator()(const PointValue& a) const { return eq(a.point, std::get<PointValue>(other).point); }
  bool operator()(const LineValue& a) const {
    const auto& b = std::get<LineValue>(other);
    return eq(a.point, b.point) && eq(a.direction, b.direction) && a.segment.has_value() == b.segment.has_value() &&
           (!a.segment || (eq(a.segment->first, b.segment->first) && eq(a.segment->second, b.segment->second)));
  }
  bool operator()(const PlaneValue& a) const {
    const auto& b = std::get<PlaneValue>(other);
    return eq(a.point, b.point) && eq(a.normal, b.normal);
  }
  bool operator()(const CircleValue& a) const {
    const auto& b = std::get<CircleValue>(other);
    return eq(a.center, b.center) && eq(a.normal, b.normal) && eq(a.x_axis, b.x_axis) && a.radius == b.radius;
  }
  bool operator()(const EllipseValue& a) const {
    const auto& b = std::get<EllipseValue>(other);
    return eq(a.center, b.center) && eq(a.normal, b.normal) && eq(a.major_direction, b.major_direction) &&
           a.major_radius == b.major_radius && a.minor_radius == b.minor_radius;
  }
  bool operator()(const SphereValue& a) const {
    const auto& b = std::get<SphereValue>(other);
    return eq(a.center, b.center) && a.radius == b.radius;
  }
  bool operator()(const FrameValue& a) const {
    const auto& b = std::get<FrameValue>(other);
    return eq(a.origin, b.origin) && eq(a.tangent, b.tangent) && eq(a.normal, b.normal) &&
           eq(a.binormal, b.binormal) && a.curvature == b.curvature && a.torsion == b.torsion;
  }
  bool operator()(const CurvaturesValue& a) const {
    const auto& b = std::get<CurvaturesValue>(other);
    return eq(a.point, b.point) && a.k1 == b.k1 && a.k2 == b.k2 && eq(a.dir1, b.dir1) && eq(a.dir2, b.dir2) &&
           eq(a.normal, b.normal);
  }
  bool operator()(const ScalarValue& a) const { return a.value == std::get<ScalarValue>(other).value; }
  bool operator()(const CurveValue& a) const { return a.curve == std::get<CurveValue>(other).curve; }
  bool operator()(const SurfaceValue& a) const { return a.surface == std::get<SurfaceValue>(other).surface; }
  bool operator()(const SolidValue& a) const { return a.solid == std::get<SolidValue>(other).solid; }
};

}  // namespace

bool same_value(const Value& a, const Value& b) {
  if (a.index() != b.index()) return false;
  return std::visit(SameValue{b}, a);
}

SceneStream::SceneStream(DrawingOptions drawing, ThrottleOptions throttle)
    : drawing_(drawing), throttle_(throttle) {}

ObjectDrawing DrawJob::draw(const DrawingOptions& options) const {
  return draw_object(ObjectView{slot, definition, evaluation}, rev, options);
}

SceneDiff SceneStream::update(const Construction& construction, std::chrono::steady_clock::time_point now) {
  SceneDiff diff;
  const auto wait_until = [&](std::chrono::steady_clock::time_point t) {
    diff.pending = true;
    if (!diff.due || t < *diff.due) diff.due = t;
  };
  std::set<std::string> live;
  for (const ObjectView& o : construction.objects()) {
    const std::string& id = o.definition.id;
    live.insert(id);
    const Evaluation& ev = o.evaluation;
    auto it = entries_.find(id);
    const bool is_new = it == entries_.end();
    bool costly = false;
    if (!is_new) {
      const Entry& e = it->second;
      const bool same = e.slot == o.slot && e.attributes == o.definition.attributes && e.defined == ev.defined() &&
                        (ev.defined() ? (e.value && same_value(*e.value, *ev.value)) : e.reason == ev.reason);
      if (same) continue;
      if (e.in_flight) {
        diff.pending = true;
        continue;
      }
      costly = e.cost > throttle_.throttle_above;
      const auto interval = std::max<std::chrono::steady_clock::duration>(throttle_.min_interval, 10 * e.cost);
      if (costly && now - e.drawn_at < interval) {
        wait_until(e.drawn_at + interval);
        continue;
      }
    }
    Entry& e = is_new ? entries_[id] : it->second;
    if (is_new) e.serial = next_serial_++;
    e.slot = o.slot;
    e.value = ev.value;
    e.attributes = o.definition.attributes;
    e.defined = ev.defined();
    e.reason = ev.reason;
    ++e.rev;
    e.drawn_at = now;
    if (costly && throttle_.defer_costly) {
      e.in_flight = true;
      diff.jobs.push_back(DrawJob{id, e.serial, e.rev, o.slot, o.definition, ev});
      continue;
    }
    const auto start = std::chrono::steady_clock::now();
    e.drawing = draw_object(o, e.rev, drawing_);
    e.cost = std::chrono::steady_clock::now() - start;
    if (e.cost > throttle_.throttle_above) diff.costly_drawn = true;
    diff.changed.push_back(e.drawing);
  }
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (live.count(it->first)) {
      ++it;
      continue;
    }
    diff.removed.push_back(it->first);
    it = entries_.erase(it);
  }
  return diff;
}

bool SceneStream::commit(const DrawJob& job, ObjectDrawing drawing, std::chrono::steady_clock::duration cost) {
  const auto it = entries_.find(job.id);
  if (it == entries_.end() || it->second.serial != job.entry || it->second.rev != job.rev) return false;
  Entry& e = it->second;
  e.in_flight = false;
  e.drawing = std::move(drawing);
  e.cost = cost;
  return true;
}

void SceneStream::abandon(const DrawJob& job) {
  const auto it = entries_.find(job.id);
  if (it != entries_.end() && it->second.serial == job.entry) it->second.in_flight = false;
}

std::vector<ObjectDrawing> SceneStream::current() const {
  std::vector<const Entry*> order;
  for (const auto& [id, e] : entries_) order.push_back(&e);
  std::sort(order.begin(), order.end(), [](const Entry* a, const Entry* b) { return a->slot < b->slot; });
  std::vector<ObjectDrawing> out;
  for (const Entry* e : order) out.push_back(e->drawing);
  return out;
}

}  // namespace c3d::classroom
