// A room's journal header records what shapes its PIP and its commands (the
// "interaction" options: first_seq after the given commands, the exercise's
// self_check and limit, its forbidden operations), so that a replay of the
// room's samples alone lays out the same panel: the Check press asks the
// grader instead of showing a PIP error, the forbidden button is not there,
// and the samples derive the room's commands.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "c3d/classroom/classroom.h"
#include "c3d/classroom/room.h"
#include "c3d/core/interaction/sample_replay.h"
#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "classroom_test_support.h"
#include "test_helpers.h"

namespace c3d::classroom {
namespace {

using nlohmann::json;
using test::CapturingClient;
using test::FakeClock;
using test::click_at;

constexpr const char* kExercise = R"({
  "exercise": "mid", "title": "Midpoint, no symmetry plane",
  "given": [{"op":"point","id":"A","at":[0,0,0.3]}, {"op":"point","id":"B","at":[0.2,0,0.3]}],
  "tasks": [{"name": "midpoint of A and B", "expect": {"op":"midpoint","of":["A","B"]}}],
  "self_check": {"max_checks": 2},
  "forbid": ["symmetry_plane"]
})";

/// Where the full panel (nothing forbidden) has a widget, Construct open.
Vec3 full_panel_tip(const std::string& name) {
  const interaction::PipLayout layout;
  for (const auto& w : layout.widgets(0, Menu::Construct))
    if (w.name == name) {
      const Vec2 c = w.rect.center();
      return test::kPipAt + Vec3(c.x(), c.y(), 0.005);
    }
  throw std::runtime_error("no widget " + name);
}

std::size_t checks_received(const CapturingClient& c) {
  std::size_t n = 0;
  for (const auto& m : c.texts()) n += m.value("type", "") == "check";
  return n;
}

struct Derived {
  std::string commands;
  std::vector<journal::EventRecord> events;
};

/// The room's samples alone, with the room's header or none of its options,
/// replayed over the given commands.
Derived replay_room_samples(const std::string& journal_path, bool keep_options, const c3d::test::TempDir& dir) {
  auto reader = journal::open_journal_reader(journal_path);
  journal::SessionHeader header = reader->header();
  if (!keep_options) header.fields.erase("interaction");
  std::string text = journal::session_header_line(header) + "\n";
  reader->for_each(0, [&](std::size_t, const journal::Record& r) {
    if (std::holds_alternative<journal::Sample>(r)) text += journal::session_record_line(r) + "\n";
    return true;
  });
  const std::string cut = dir.write(keep_options ? "room.samples.jsonl" : "room.old.jsonl", text);
  auto samples = journal::open_journal_reader(cut);
  Construction c;
  for (const auto& g : header.fields["given"]) c.apply(nlohmann::json(g));
  interaction::SampleReplayOptions o;
  o.interaction = interaction::recorded_interaction_options(samples->header());
  o.interaction.record_hashes = false;
  Derived d;
  interaction::SampleReplaySinks sinks;
  sinks.command = [&](const interaction::DerivedCommand& dc) {
    d.commands += std::to_string(dc.record.seq) + " " + dc.record.command.dump() + "\n";
  };
  sinks.event = [&](const journal::EventRecord& e) { d.events.push_back(e); };
  interaction::replay_samples(*samples, c, o, sinks);
  return d;
}

bool has_status(const Derived& d, const std::string& text) {
  for (const auto& e : d.events)
    if (e.key == "status" && e.data.value("text", "") == text) return true;
  return false;
}

TEST(ClassroomRecordedOptions, ARoomsSamplesReplayWithItsSelfCheckAndForbiddenButtons) {
  c3d::test::TempDir dir;
  const std::string exercise = (dir.path() / "mid.json").string();
  std::ofstream(exercise) << kExercise;
  ServeOptions so;
  so.data_dir = (dir.path() / "data").string();
  so.exercises = {exercise};
  Classroom classroom(so, {});
  const CreatedRoom created = classroom.create_room("Room", "mid", false);
  const auto room = classroom.room_for_join(created.code, "ann");
  ASSERT_TRUE(room);
  auto client = std::make_shared<CapturingClient>();
  ASSERT_EQ(room->join("ann", client), 0);
  ConnectionClock cc;
  FakeClock clock;

  test::press_widget(*room, 0, cc, *client, clock, "sys:check");
  for (int i = 0; i < 3000 && checks_received(*client) < 1; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(checks_received(*client), 1u);
  click_at(*room, cc, *client, clock, Vec3(0, 0, 0.3));    // select A
  click_at(*room, cc, *client, clock, Vec3(0.2, 0, 0.3));  // and B
  test::press_widget(*room, 0, cc, *client, clock, "tab:Construct");
  // Where the full panel has symmetry plane: this room's panel has the next button there.
  click_at(*room, cc, *client, clock, full_panel_tip("op:symmetry_plane"));
  EXPECT_EQ(room->status().commands, 2u) << "the forbidden symmetry plane was made";
  click_at(*room, cc, *client, clock, full_panel_tip("op:midpoint"));
  ASSERT_EQ(room->status().commands, 3u) << "the midpoint by pen";
  classroom.close();
  const std::string path = *classroom.journal_path(created.room);

  // The header: the options a replay of the samples needs.
  journal::SqliteJournalReader reader(path);
  const auto io = reader.header().fields["interaction"];
  EXPECT_EQ(io, nlohmann::ordered_json::parse(
                    R"({"first_seq":3,"hash_drag_moves":false,"self_check":true,"max_checks":2,"forbid":["symmetry_plane"]})"));
  std::string recorded;
  reader.for_each(0, [&](std::size_t, const journal::Record& r) {
    if (const auto* c = std::get_if<journal::CommandRecord>(&r); c && c->seq >= 3)
      recorded += std::to_string(c->seq) + " " + c->command.dump() + "\n";
    return true;
  });
  ASSERT_NE(recorded.find("\"midpoint\""), std::string::npos) << recorded;

  // The samples alone give the room's commands, and Check asks (no PIP error).
  const Derived with = replay_room_samples(path, true, dir);
  EXPECT_EQ(with.commands, recorded);
  std::size_t requests = 0;
  for (const auto& e : with.events) requests += e.key == "check_request";
  EXPECT_EQ(requests, 1u);
  EXPECT_FALSE(has_status(with, "Check: this session's exercise offers no self-check"));
  EXPECT_TRUE(has_status(with, "Check 1: asking the grader"));

  // Without the header's options (a room journal of before): the PIP error, and the symmetry plane.
  const Derived without = replay_room_samples(path, false, dir);
  EXPECT_TRUE(has_status(without, "Check: this session's exercise offers no self-check"));
  EXPECT_NE(without.commands.find("symmetry_plane"), std::string::npos) << without.commands;
}

}  // namespace
}  // namespace c3d::classroom
