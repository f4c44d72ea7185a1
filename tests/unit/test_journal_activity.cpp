// Process metrics from a session's records (journal/activity.h): counts,
// times and the dragged points' path against hand-made records with closed
// forms; a session of samples only is counted through the interaction layer;
// `c3d journal info --metrics` prints the same figures.
#include <gtest/gtest.h>

#include <filesystem>

#include "c3d/core/interaction/session_activity.h"
#include "c3d/core/journal/activity.h"
#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/session_jsonl.h"
#include "test_helpers.h"

namespace c3d {
namespace {

using journal::ActivityCounter;
using journal::CommandRecord;
using journal::EventRecord;
using journal::TimelineEntry;
using nlohmann::ordered_json;

CommandRecord command(double t, int64_t user, const char* text) {
  CommandRecord c;
  c.t = t;
  c.user = user;
  c.command = ordered_json::parse(text);
  return c;
}

EventRecord event(double t, const char* key, ordered_json data) { return {t, key, std::move(data)}; }

TEST(JournalActivity, CountsTimesAndTheDragPathOfHandMadeRecords) {
  ActivityCounter counter({.idle_after = 10, .max_timeline = 100});
  counter.add(command(1, 0, R"({"op":"point","id":"A","at":[0,0,0]})"));
  counter.add(event(2, "menu", {{"user", 0}, {"open", "2D"}}));
  counter.add(event(2.5, "menu", {{"user", 0}, {"open", "2D"}}));  // already open: not a visit
  counter.add(event(3, "menu", {{"user", 0}, {"open", "3D"}}));
  counter.add(event(3.5, "status", {{"user", 0}, {"text", "select two points first"}, {"error", true}}));
  counter.add(event(3.6, "status", {{"user", 0}, {"text", "made obj2"}, {"error", false}}));
  counter.add(event(3.7, "gaze", {{"user", 0}}));  // not an activity
  // A drag of A: 3-4-5 steps, 5 m then 5 m.
  counter.add(command(4, 0, R"({"op":"move","id":"A","to":[3,4,0],"drag":"pen0:1"})"));
  counter.add(command(4.1, 0, R"({"op":"move","id":"A","to":[6,8,0],"drag":"pen0:1"})"));
  // 25.9 s with nothing: idle.
  counter.add(command(30, 0, R"({"op":"undo"})"));
  // After the undo A's place is unknown: this step is not counted.
  counter.add(command(31, 0, R"({"op":"move","id":"A","to":[0,0,1],"drag":"pen0:2"})"));
  counter.add(command(32, 0, R"({"op":"move","id":"A","to":[0,0,3],"drag":"pen0:2"})"));
  counter.add(command(33, 0, R"({"op":"redo"})"));
  counter.add(command(34, 0, R"({"op":"set","id":"A","color":"#ff0000"})"));
  counter.add(command(35, 1, R"({"op":"point","id":"B","at":[1,0,0]})"));
  const auto users = counter.users();
  ASSERT_EQ(users.size(), 2u);
  const auto& a = users[0];
  EXPECT_EQ(a.user, 0);
  EXPECT_EQ(a.first_t, 1);
  EXPECT_EQ(a.last_t, 34);
  EXPECT_EQ(a.time_on_task, 33);
  EXPECT_EQ(a.commands, 8u);
  EXPECT_EQ(a.creating, 1u);
  EXPECT_EQ(a.edits, 1u);
  EXPECT_EQ(a.undos, 1u);
  EXPECT_EQ(a.redos, 1u);
  EXPECT_EQ(a.moves, 4u);
  EXPECT_EQ(a.drags, 2u);
  EXPECT_DOUBLE_EQ(a.drag_path, 5 + 5 + 2);
  EXPECT_EQ(a.pip_errors, 1u);
  EXPECT_EQ(a.menu_opens, 2u);
  EXPECT_EQ(a.menus, (std::vector<std::string>{"2D", "3D"}));
  EXPECT_EQ(a.idle_periods, 1u);
  EXPECT_NEAR(a.idle_time, 30 - 4.1, 1e-12);
  // The timeline: made, two menus, the error, the first drag from 4 to 4.1, ...
  ASSERT_EQ(a.timeline.size(), 9u);
  EXPECT_EQ(a.timeline[0].kind, TimelineEntry::Kind::Create);
  EXPECT_EQ(a.timeline[3].kind, TimelineEntry::Kind::Error);
  EXPECT_EQ(a.timeline[3].text, "select two points first");
  EXPECT_EQ(a.timeline[4].kind, TimelineEntry::Kind::Drag);
  EXPECT_EQ(a.timeline[4].t, 4);
  EXPECT_EQ(a.timeline[4].end, 4.1);
  EXPECT_EQ(a.timeline[5].kind, TimelineEntry::Kind::Undo);
  EXPECT_EQ(users[1].user, 1);
  EXPECT_EQ(users[1].commands, 1u);
  EXPECT_EQ(users[1].time_on_task, 0);
  const auto j = journal::activity_to_json(a, true);
  EXPECT_EQ(j["drag_path"], 12.0);
  EXPECT_EQ(j["timeline"].size(), 9u);
  EXPECT_EQ(j["timeline"][4]["end"], 4.1);
}

TEST(JournalActivity, TheTimelineIsCappedAndTheRestCounted) {
  ActivityCounter counter({.idle_after = 10, .max_timeline = 3});
  for (int i = 0; i < 5; ++i) counter.add(command(i, 0, R"({"op":"undo"})"));
  const auto a = counter.users().at(0);
  EXPECT_EQ(a.timeline.size(), 3u);
  EXPECT_EQ(a.timeline_omitted, 2u);
  EXPECT_EQ(a.undos, 5u);
}

TEST(JournalActivity, ASessionOfSamplesOnlyIsCountedThroughTheLayer) {
  const auto path = std::filesystem::path(C3D_SOURCE_DIR) / "recordings" / "sessions" / "synth" / "frenet_frame.sqlite";
  auto reader = journal::open_journal_reader(path.string());
  const auto recorded = interaction::session_activity(*reader);
  ASSERT_EQ(recorded.size(), 1u);
  EXPECT_GT(recorded[0].commands, 0u);
  EXPECT_GT(recorded[0].menu_opens, 0u);
  // The same session cut to its samples gives the same figures.
  journal::SessionHeader header = reader->header();
  std::string text = journal::session_header_line(header) + "\n";
  reader->for_each(0, [&](std::size_t, const journal::Record& r) {
    if (std::holds_alternative<journal::Sample>(r)) text += journal::session_record_line(r) + "\n";
    return true;
  });
  test::TempDir dir;
  const std::string cut = dir.write("samples.jsonl", text);
  const auto derived = interaction::session_activity(*journal::open_journal_reader(cut));
  ASSERT_EQ(derived.size(), 1u);
  EXPECT_EQ(journal::activity_to_json(derived[0], true), journal::activity_to_json(recorded[0], true));

  const test::ProcessResult r = test::run_c3d("journal info --metrics " + test::shell_quote(cut), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto& a = derived[0];
  EXPECT_NE(r.out.find("process metrics"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("commands " + std::to_string(a.commands) + ": creating " + std::to_string(a.creating)),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("menus opened " + std::to_string(a.menu_opens)), std::string::npos) << r.out;
}

}  // namespace
}  // namespace c3d
