// The construction as a stream of drawings: only what changed, costly
// drawings throttled by their cost with the time they are due, and (for the
// classroom's rooms) handed out as jobs drawn outside the stream.
#include <gtest/gtest.h>

#include "c3d/classroom/scene_stream.h"
#include "c3d/core/construction.h"

namespace c3d::classroom {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

/// A sphere about a free point: a surface that every move of the point changes.
void make_sphere_on_point(Construction& c) {
  c.apply(nlohmann::json{{"op", "point"}, {"id", "C"}, {"at", {0, 0, 0}}});
  c.apply(nlohmann::json{{"op", "sphere"}, {"id", "S"}, {"center", "C"}, {"radius", 0.1}});
}

void move_center(Construction& c, double x) { c.apply(nlohmann::json{{"op", "move"}, {"id", "C"}, {"to", {x, 0, 0}}}); }

std::vector<std::string> ids(const SceneDiff& d) {
  std::vector<std::string> out;
  for (const auto& o : d.changed) out.push_back(o.meta.at("id").get<std::string>());
  return out;
}

/// Every drawing counts as costly, so throttling is exercised whatever the machine's speed.
ThrottleOptions always_costly(bool defer) { return ThrottleOptions{0us, 50ms, defer}; }

TEST(SceneStream, SendsOnlyWhatChangedAndWhatWasRemoved) {
  Construction c;
  make_sphere_on_point(c);
  SceneStream stream(DrawingOptions{}, ThrottleOptions{});
  const Clock::time_point t0{};
  EXPECT_EQ(ids(stream.update(c, t0)), (std::vector<std::string>{"C", "S"}));
  EXPECT_TRUE(stream.update(c, t0 + 1s).changed.empty());
  c.apply(nlohmann::json{{"op", "delete"}, {"id", "S"}});
  const SceneDiff d = stream.update(c, t0 + 2s);
  EXPECT_TRUE(d.changed.empty());
  EXPECT_EQ(d.removed, (std::vector<std::string>{"S"}));
}

TEST(SceneStream, ThrottledDrawingIsDueAtItsIntervalNotRetriedAtOnce) {
  Construction c;
  make_sphere_on_point(c);
  SceneStream stream(DrawingOptions{}, always_costly(false));
  const Clock::time_point t0{};
  stream.update(c, t0);
  move_center(c, 0.01);
  const SceneDiff d = stream.update(c, t0 + 10ms);
  EXPECT_TRUE(d.changed.empty());
  EXPECT_TRUE(d.pending);
  ASSERT_TRUE(d.due.has_value());
  // Drawn at t0, both are due at t0 + max(50 ms, 10 x their cost).
  EXPECT_GE(*d.due, t0 + 50ms);
  const SceneDiff early = stream.update(c, *d.due - 1ms);
  EXPECT_TRUE(early.changed.empty());
  EXPECT_EQ(early.due, d.due);
  const SceneDiff later = stream.update(c, t0 + 1h);
  EXPECT_EQ(ids(later), (std::vector<std::string>{"C", "S"}));
  EXPECT_FALSE(later.pending);
  EXPECT_FALSE(later.due.has_value());
  EXPECT_TRUE(later.costly_drawn);
}

TEST(SceneStream, DeferredJobIsDrawnOutsideAndCommittedOnce) {
  Construction c;
  make_sphere_on_point(c);
  SceneStream stream(DrawingOptions{}, always_costly(true));
  const Clock::time_point t0{};
  stream.update(c, t0);  // first drawings are made in place: their cost is not known yet
  move_center(c, 0.01);
  SceneDiff d = stream.update(c, t0 + 1s);
  EXPECT_TRUE(d.changed.empty());
  ASSERT_EQ(d.jobs.size(), 2u);
  EXPECT_FALSE(d.pending);
  const DrawJob job = d.jobs[1];
  EXPECT_EQ(job.id, "S");
  // While the job is out, a further change waits (pending, with no time: the commit is awaited).
  move_center(c, 0.02);
  const SceneDiff meanwhile = stream.update(c, t0 + 3s);
  EXPECT_TRUE(meanwhile.jobs.empty());
  EXPECT_TRUE(meanwhile.pending);
  EXPECT_FALSE(meanwhile.due.has_value());
  const ObjectDrawing drawing = job.draw(stream.drawing_options());
  EXPECT_EQ(drawing.meta.at("rev").get<uint32_t>(), job.rev);
  EXPECT_TRUE(stream.commit(job, drawing, 1ms));
  // The committed drawing is what a new client gets; the later change makes the next job.
  EXPECT_EQ(stream.current()[1].meta.at("rev").get<uint32_t>(), job.rev);
  stream.commit(d.jobs[0], d.jobs[0].draw(stream.drawing_options()), 1ms);
  const SceneDiff next = stream.update(c, t0 + 5s);
  ASSERT_EQ(next.jobs.size(), 2u);
  EXPECT_EQ(next.jobs[1].rev, job.rev + 1);
}

/// Both objects drawn once in place (at t0), then the centre moved: the
/// update at t0 + 1 s hands out both drawings as jobs.
struct OutstandingJobs {
  Construction c;
  SceneStream stream{DrawingOptions{}, always_costly(true)};
  const Clock::time_point t0{};
  SceneDiff d;
  OutstandingJobs() {
    make_sphere_on_point(c);
    stream.update(c, t0);
    move_center(c, 0.01);
    d = stream.update(c, t0 + 1s);
  }
};

TEST(SceneStream, JobOfADeletedObjectIsStale) {
  OutstandingJobs x;
  auto& [c, stream, t0, d] = x;
  ASSERT_EQ(d.jobs.size(), 2u);
  c.apply(nlohmann::json{{"op", "delete"}, {"id", "S"}});
  EXPECT_EQ(stream.update(c, t0 + 2s).removed, (std::vector<std::string>{"S"}));
  c.apply(nlohmann::json{{"op", "sphere"}, {"id", "S"}, {"center", "C"}, {"radius", 0.2}});
  EXPECT_EQ(ids(stream.update(c, t0 + 3s)), (std::vector<std::string>{"S"}));  // another object of that id
  EXPECT_FALSE(stream.commit(d.jobs[1], d.jobs[1].draw(stream.drawing_options()), 1ms));
}

TEST(SceneStream, AbandonedJobIsDrawnAgainOnTheNextChange) {
  OutstandingJobs x;
  auto& [c, stream, t0, d] = x;
  ASSERT_EQ(d.jobs.size(), 2u);
  for (const auto& j : d.jobs) stream.abandon(j);
  move_center(c, 0.02);
  EXPECT_EQ(stream.update(c, t0 + 2s).jobs.size(), 2u);
}

}  // namespace
}  // namespace c3d::classroom
