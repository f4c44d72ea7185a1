// Rooms without the network: what a student's messages do, what is
// journaled, what clients are sent, a restart after a clean stop or a kill,
// and the closed loop (a synthesized session's samples sent through a room
// give exactly the synthesized construction).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "c3d/classroom/class_error.h"
#include "c3d/classroom/room.h"
#include "c3d/core/interaction/desktop_rig.h"
#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "classroom_test_support.h"
#include "test_helpers.h"

namespace c3d::classroom {
namespace {

using nlohmann::json;
using test::CapturingClient;
using test::FakeClock;

RoomConfig config_in(const c3d::test::TempDir& dir, std::vector<nlohmann::ordered_json> given = {}) {
  RoomConfig c;
  c.room = "r";
  c.name = "Room";
  c.journal_path = (dir.path() / "r.sqlite").string();
  c.key = "class-key";
  c.given = std::move(given);
  return c;
}

SampleMessage pen(double t, Vec3 pos, int64_t buttons = 0) {
  SampleMessage s;
  s.t = t;
  s.device = interaction::DeviceType::Pen;
  s.pos = pos;
  s.buttons = buttons;
  return s;
}

std::vector<journal::Record> records_of(const std::string& path) {
  journal::SqliteJournalReader r(path);
  std::vector<journal::Record> out;
  r.for_each(0, [&](std::size_t, const journal::Record& rec) {
    out.push_back(rec);
    return true;
  });
  return out;
}

/// User 0 turns point mode on at the PIP and clicks in empty space: one `point` command.
void make_point_by_pen(Room& room, ConnectionClock& cc, RoomClient& client, FakeClock& clock) {
  test::press_widget(room, 0, cc, client, clock, "sys:point");
  for (int64_t buttons : {1, 0}) {
    clock.advance(0.1);
    room.handle(0, cc, pen(clock.t(), Vec3(0.05, 0.05, 0.05), buttons), client, clock.now());
  }
}

TEST(ClassroomRoom, JoinGetsWelcomeAndTheGivenObjects) {
  c3d::test::TempDir dir;
  FakeClock clock;
  Room room(config_in(dir, {{{"op", "point"}, {"id", "A"}, {"at", {0.1, 0.2, 0.3}}}}), {}, clock.fn());
  auto client = std::make_shared<CapturingClient>();
  EXPECT_EQ(room.join("ann", client), 0);
  EXPECT_EQ(room.join("bob", std::make_shared<CapturingClient>()), 1);
  EXPECT_EQ(room.join("ann", std::make_shared<CapturingClient>()), 0);  // the same name, the same user
  const auto welcome = client->first("welcome");
  EXPECT_EQ(welcome["user"], 0);
  EXPECT_EQ(welcome["room"], "r");
  const auto a = client->object("A");
  EXPECT_EQ(a["draw"]["point"], json::parse("[0.1,0.2,0.3]"));
  EXPECT_EQ(a["defined"], true);
  room.close();
  // The given command is the journal's first command, with its hash.
  const auto recs = records_of((dir.path() / "r.sqlite").string());
  const auto& c = std::get<journal::CommandRecord>(recs.at(0));
  EXPECT_EQ(c.seq, 1);
  EXPECT_EQ(c.command["id"], "A");
  EXPECT_TRUE(c.hash.has_value());
}

TEST(ClassroomRoom, KeysMoveThePenAndEveryoneSeesIt) {
  c3d::test::TempDir dir;
  FakeClock clock;
  Room room(config_in(dir), {}, clock.fn());
  auto ann = std::make_shared<CapturingClient>();
  auto teacher = std::make_shared<CapturingClient>();
  room.join("ann", ann);
  room.watch(teacher);
  ConnectionClock cc;
  clock.advance(0.5);
  room.handle(0, cc, KeyMessage{10.0, "right", true}, *ann, clock.now());
  clock.advance(0.1);
  room.handle(0, cc, KeyMessage{10.1, "right", true}, *ann, clock.now());
  room.flush();
  const Vec3 home = interaction::DesktopRig::home_pen().position;
  const auto u = teacher->last_user(0);
  ASSERT_FALSE(u["pen"].is_null());
  EXPECT_NEAR(u["pen"]["pos"][0].get<double>(), home.x() + 2 * interaction::DesktopRig::kStep, 1e-12);
  room.close();
  // The key is journaled before the samples it made, at session time.
  const auto recs = records_of((dir.path() / "r.sqlite").string());
  int keys = 0, samples = 0;
  double first_key_t = -1;
  for (const auto& r : recs) {
    if (const auto* e = std::get_if<journal::EventRecord>(&r); e && e->key == kKeyEventKey) {
      if (keys++ == 0) first_key_t = e->t;
    }
    if (std::holds_alternative<journal::Sample>(r)) ++samples;
  }
  EXPECT_EQ(keys, 2);
  EXPECT_GE(samples, 4);  // the home poses of pen, pip and hmd, then the pen's moves
  EXPECT_DOUBLE_EQ(first_key_t, 0.5);
}

TEST(ClassroomRoom, ClientTimeIsMappedOnceAndNeverAheadOfTheRoom) {
  c3d::test::TempDir dir;
  FakeClock clock;
  Room room(config_in(dir), {}, clock.fn());
  auto ann = std::make_shared<CapturingClient>();
  room.join("ann", ann);
  ConnectionClock cc;
  clock.advance(2.0);
  room.handle(0, cc, pen(1000.0, Vec3(0, 0, 0.1)), *ann, clock.now());
  clock.advance(0.5);
  room.handle(0, cc, pen(1000.25, Vec3(0, 0, 0.1)), *ann, clock.now());  // the client's own spacing
  room.handle(0, cc, pen(5000.0, Vec3(0, 0, 0.1)), *ann, clock.now());   // a clock far ahead: capped
  room.handle(0, cc, pen(0.0, Vec3(0, 0, 0.1)), *ann, clock.now());      // behind: not before the last
  room.close();
  std::vector<double> ts;
  for (const auto& r : records_of((dir.path() / "r.sqlite").string()))
    if (const auto* s = std::get_if<journal::Sample>(&r)) ts.push_back(s->t);
  ASSERT_EQ(ts.size(), 4u);
  EXPECT_DOUBLE_EQ(ts[0], 2.0);
  EXPECT_DOUBLE_EQ(ts[1], 2.25);
  EXPECT_DOUBLE_EQ(ts[2], 2.5);
  EXPECT_DOUBLE_EQ(ts[3], 2.5);
}

TEST(ClassroomRoom, RestartContinuesUsersIdsAndTheSignedJournal) {
  c3d::test::TempDir dir;
  FakeClock clock;
  {
    Room room(config_in(dir), {}, clock.fn());
    auto ann = std::make_shared<CapturingClient>();
    room.join("ann", ann);
    room.join("bob", std::make_shared<CapturingClient>());
    ConnectionClock cc;
    make_point_by_pen(room, cc, *ann, clock);
    ASSERT_EQ(room.command_count(), 1);
    room.close();
  }
  const std::string hash_before = [&] {
    Room again(config_in(dir), {}, clock.fn());
    const auto st = again.status();
    EXPECT_EQ(st.users.size(), 2u);
    EXPECT_EQ(st.users[1].name, "bob");
    EXPECT_EQ(st.commands, 1u);
    // bob is still user 1; a new name is user 2.
    EXPECT_EQ(again.join("bob", std::make_shared<CapturingClient>()), 1);
    EXPECT_EQ(again.join("cem", std::make_shared<CapturingClient>()), 2);
    again.close();
    return st.state_hash;
  }();
  EXPECT_FALSE(hash_before.empty());
  journal::SqliteJournalReader r((dir.path() / "r.sqlite").string());
  const auto rep = journal::verify_journal(r, journal::VerifyOptions{"class-key"});
  EXPECT_TRUE(rep.intact) << rep.message;
  EXPECT_TRUE(rep.closed);
  EXPECT_FALSE(journal::verify_journal(r, journal::VerifyOptions{"another key"}).intact);
}

TEST(ClassroomRoom, AKilledRoomReopensWithWhatWasCommitted) {
  c3d::test::TempDir dir;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    FakeClock clock;
    Room room(config_in(dir), {}, clock.fn());
    auto ann = std::make_shared<CapturingClient>();
    room.join("ann", ann);
    ConnectionClock cc;
    make_point_by_pen(room, cc, *ann, clock);
    room.flush_journal();
    _exit(room.command_count() == 1 ? 0 : 3);  // no destructor, no close: as if killed
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  FakeClock clock;
  Room again(config_in(dir), {}, clock.fn());
  EXPECT_EQ(again.status().commands, 1u);
  EXPECT_EQ(again.status().users.size(), 1u);
  auto ann = std::make_shared<CapturingClient>();
  again.join("ann", ann);
  again.flush();
  EXPECT_FALSE(ann->objects().empty());
  again.close();
  journal::SqliteJournalReader r((dir.path() / "r.sqlite").string());
  EXPECT_TRUE(journal::verify_journal(r, journal::VerifyOptions{"class-key"}).intact);
}

TEST(ClassroomRoom, APlacementIsJournaledShownAndKeptAcrossARestart) {
  c3d::test::TempDir dir;
  FakeClock clock;
  PlaceMessage place;
  place.t = 3.0;
  place.pos = Vec3(0.1, -0.2, 0.75);
  place.rot = {std::sqrt(0.5), 0, 0, std::sqrt(0.5)};
  {
    Room room(config_in(dir), {}, clock.fn());
    auto ann = std::make_shared<CapturingClient>();
    room.join("ann", ann);
    ConnectionClock cc;
    clock.advance(1.0);
    room.handle(0, cc, place, *ann, clock.now());
    room.handle(0, cc, pen(3.1, Vec3(0, 0, 0.1), 1), *ann, clock.now());
    clock.advance(1.0);
    room.flush();
    const auto u = ann->last_user(0);
    EXPECT_EQ(u["placement"]["pos"], json::parse("[0.1,-0.2,0.75]"));
    EXPECT_EQ(u["buttons"], 1);
    room.close();
  }
  int placements = 0;
  for (const auto& r : records_of((dir.path() / "r.sqlite").string()))
    if (const auto* e = std::get_if<journal::EventRecord>(&r); e && e->key == kPlacementEventKey) {
      ++placements;
      EXPECT_EQ(e->data["user"], 0);
      EXPECT_DOUBLE_EQ(e->data["rot"][3].get<double>(), std::sqrt(0.5));
    }
  EXPECT_EQ(placements, 1);
  Room again(config_in(dir), {}, clock.fn());
  auto ann = std::make_shared<CapturingClient>();
  again.join("ann", ann);
  EXPECT_EQ(ann->first("welcome")["placement"]["pos"], json::parse("[0.1,-0.2,0.75]"));
  again.close();
}

TEST(ClassroomRoom, ASynthesizedSessionSentThroughARoomGivesItsConstruction) {
  c3d::test::TempDir dir;
  const std::string source = std::string(C3D_SOURCE_DIR) + "/recordings/sessions/synth/curvature_circle_helix.sqlite";
  const auto recs = records_of(source);
  std::optional<std::string> last_hash;
  int64_t last_user = 0;
  for (const auto& r : recs) {
    if (const auto* c = std::get_if<journal::CommandRecord>(&r)) last_hash = c->hash;
    if (const auto* s = std::get_if<journal::Sample>(&r))
      if (const auto n = interaction::parse_device_name(s->device)) last_user = std::max(last_user, n->user);
  }
  ASSERT_TRUE(last_hash);
  FakeClock clock;
  Room room(config_in(dir), {}, clock.fn());
  std::vector<std::shared_ptr<CapturingClient>> clients;
  std::vector<ConnectionClock> clocks(static_cast<std::size_t>(last_user) + 1);
  for (int64_t u = 0; u <= last_user; ++u) {
    clients.push_back(std::make_shared<CapturingClient>());
    ASSERT_EQ(room.join("user" + std::to_string(u), clients.back()), u);
  }
  std::size_t fed = 0;
  for (const auto& r : recs) {
    const auto* s = std::get_if<journal::Sample>(&r);
    if (!s) continue;
    const auto n = interaction::parse_device_name(s->device);
    if (!n) continue;
    clock.set(s->t);  // the room's clock at the sample's time: the offset is 0
    SampleMessage m;
    m.t = s->t;
    m.device = n->type;
    m.pos = s->pos;
    m.rot = s->rot;
    m.buttons = s->buttons;
    auto& client = *clients[static_cast<std::size_t>(n->user)];
    room.handle(n->user, clocks[static_cast<std::size_t>(n->user)], m, client, clock.now());
    ++fed;
  }
  EXPECT_GT(fed, 100u);
  for (const auto& c : clients) EXPECT_EQ(c->errors(), 0u);
  EXPECT_EQ(room.status().state_hash, *last_hash);
  room.close();
}

}  // namespace
}  // namespace c3d::classroom
