// The self-check in a real room of a real classroom: Check on the PIP asks,
// the classroom's grading thread answers per task done / not yet with the
// diagnosis note, the answer is on the student's PIP, journaled as a "check"
// event and sent to every client; the exercise's limit holds; the grader's
// process metrics count the checks.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "c3d/classroom/classroom.h"
#include "c3d/classroom/room.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "c3d/grader/grading.h"
#include "classroom_test_support.h"
#include "test_helpers.h"

namespace c3d::classroom {
namespace {

using nlohmann::json;
using test::CapturingClient;
using test::FakeClock;
using test::click_at;
using test::pen_at;

constexpr const char* kExercise = R"({
  "exercise": "mid", "title": "Midpoint",
  "given": [{"op":"point","id":"A","at":[0,0,0.3]}, {"op":"point","id":"B","at":[0.2,0,0.3]}],
  "tasks": [{"name": "midpoint of A and B", "expect": {"op":"midpoint","of":["A","B"]}}],
  "vary": [{"id": "A", "within": 0.05}], "trials": 3,
  "self_check": {"max_checks": 2}
})";

/// Presses a widget of the panel with `open` as the open menu.
void press_open(Room& room, ConnectionClock& cc, RoomClient& reply, FakeClock& clock, Menu open,
                const std::string& name) {
  const interaction::PipLayout layout;
  for (const auto& w : layout.widgets(0, open))
    if (w.name == name) {
      const Vec2 c = w.rect.center();
      for (int64_t b : {0, 1, 0})
        room.handle(0, cc, pen_at(test::kPipAt + Vec3(c.x(), c.y(), 0.005), b, clock), reply, clock.now());
      return;
    }
  ADD_FAILURE() << "no widget " << name;
}

/// The "check" messages the client got so far.
std::vector<json> checks_of(const CapturingClient& c) {
  std::vector<json> out;
  for (const auto& m : c.texts())
    if (m.value("type", "") == "check") out.push_back(m);
  return out;
}

/// Waits (at most 30 s) for the grading thread's answer number n.
bool wait_for_check(const CapturingClient& c, std::size_t n) {
  for (int i = 0; i < 3000; ++i) {
    if (checks_of(c).size() >= n) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

/// A classroom offering one exercise, a room of it, and the student "ann" in it as user 0.
struct Class {
  Classroom classroom;
  CreatedRoom created;
  std::shared_ptr<Room> room;
  std::shared_ptr<CapturingClient> client = std::make_shared<CapturingClient>();
  ConnectionClock cc;
  FakeClock clock;
  Class(const c3d::test::TempDir& dir, const std::string& exercise)
      : classroom(options_for(dir, exercise), {}), created(classroom.create_room("Room", "mid", false)),
        room(classroom.room_for_join(created.code, "ann")) {
    if (!room) throw std::runtime_error("no room for the join code");
    if (room->join("ann", client) != 0) throw std::runtime_error("ann is not user 0");
  }
  static ServeOptions options_for(const c3d::test::TempDir& dir, const std::string& exercise) {
    ServeOptions o;
    o.data_dir = (dir.path() / "data").string();
    o.exercises = {exercise};
    return o;
  }
};

TEST(ClassroomSelfCheck, CheckAnswersPerTaskWithHintsWithinTheExercisesLimit) {
  c3d::test::TempDir dir;
  const std::string exercise = (dir.path() / "mid.json").string();
  std::ofstream(exercise) << kExercise;
  Class k(dir, exercise);
  Classroom& classroom = k.classroom;
  const CreatedRoom& created = k.created;
  const auto& room = k.room;
  const auto& client = k.client;
  ConnectionClock& cc = k.cc;
  FakeClock& clock = k.clock;

  // First check: nothing built yet.
  test::press_widget(*room, 0, cc, *client, clock, "sys:check");
  ASSERT_TRUE(wait_for_check(*client, 1));
  const json first = checks_of(*client)[0];
  EXPECT_EQ(first["user"], 0);
  EXPECT_EQ(first["n"], 1);
  EXPECT_EQ(first["graded"], true);
  EXPECT_EQ(first["done"], 0);
  EXPECT_EQ(first["total"], 1);
  EXPECT_EQ(first["left"], 1);
  ASSERT_EQ(first["tasks"].size(), 1u);
  EXPECT_EQ(first["tasks"][0]["name"], "midpoint of A and B");
  EXPECT_EQ(first["tasks"][0]["done"], false);
  EXPECT_FALSE(first["tasks"][0]["note"].get<std::string>().empty());
  room->flush();
  const json u1 = client->last_user(0);
  EXPECT_EQ(u1["status"], "Check 1: 0 of 1 tasks done (1 checks left)");
  EXPECT_NE(u1["help"].get<std::string>().find("midpoint of A and B: not yet"), std::string::npos) << u1["help"];

  // Build the midpoint with pen and PIP, then check again: done.
  click_at(*room, cc, *client, clock, Vec3(0, 0, 0.3));
  click_at(*room, cc, *client, clock, Vec3(0.2, 0, 0.3));
  test::press_widget(*room, 0, cc, *client, clock, "tab:Construct");
  press_open(*room, cc, *client, clock, Menu::Construct, "op:midpoint");
  ASSERT_EQ(room->status().commands, 3u) << "the midpoint by pen";
  press_open(*room, cc, *client, clock, Menu::Construct, "sys:check");
  ASSERT_TRUE(wait_for_check(*client, 2));
  const json second = checks_of(*client)[1];
  EXPECT_EQ(second["n"], 2);
  EXPECT_EQ(second["done"], 1);
  EXPECT_EQ(second["tasks"][0]["done"], true);
  EXPECT_EQ(second["left"], 0);

  // The limit: a third press asks nothing and says so.
  press_open(*room, cc, *client, clock, Menu::Construct, "sys:check");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(checks_of(*client).size(), 2u);
  room->flush();
  EXPECT_EQ(client->last_user(0)["status"], "Check: no checks left (2 of 2 used)");

  // The journal holds both requests and both answers; the grader counts the checks.
  classroom.close();
  std::size_t requests = 0, answers = 0;
  journal::SqliteJournalReader reader(*classroom.journal_path(created.room));
  reader.for_each(0, [&](std::size_t, const journal::Record& r) {
    if (const auto* e = std::get_if<journal::EventRecord>(&r)) {
      requests += e->key == "check_request";
      answers += e->key == "check";
    }
    return true;
  });
  EXPECT_EQ(requests, 2u);
  EXPECT_EQ(answers, 2u);
  const auto prepared = grader::prepare_exercise(grader::load_exercise(exercise));
  const auto graded = grader::grade_session(prepared, *classroom.journal_path(created.room));
  ASSERT_TRUE(graded.graded) << graded.error;
  ASSERT_EQ(graded.process.users.size(), 1u);
  EXPECT_EQ(graded.process.users[0].checks, 2u);
  EXPECT_EQ(grader::process_to_json(graded.process)["users"][0]["checks"], 2);
}

TEST(ClassroomSelfCheck, AnExerciseWithoutSelfCheckOffersNone) {
  c3d::test::TempDir dir;
  const std::string exercise = (dir.path() / "mid.json").string();
  json doc = json::parse(kExercise);
  doc.erase("self_check");
  std::ofstream(exercise) << doc.dump();
  Class k(dir, exercise);
  Room& room = *k.room;
  CapturingClient& client = *k.client;
  test::press_widget(room, 0, k.cc, client, k.clock, "sys:check");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_TRUE(checks_of(client).empty());
  EXPECT_FALSE(room.wants_check());
  room.flush();
  EXPECT_EQ(client.last_user(0)["status"], "Check: this session's exercise offers no self-check");
  EXPECT_EQ(client.last_user(0)["status_error"], true);
  k.classroom.close();
}

}  // namespace
}  // namespace c3d::classroom
