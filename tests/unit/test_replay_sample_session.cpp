// The bundled sample session (recordings/sessions/elementary_session.jsonl):
// a short deterministic recording - pen samples, commands with their state
// hashes, a drag, undo and redo, a menu event, a checkpoint - made by the
// generator below.
// The test checks that the file is what the generator records today; after a
// deliberate change of the kernel's numbers or of the state hash, regenerate
// it with
//   C3D_UPDATE_SESSIONS=1 build/bin/c3d_unit_tests --gtest_filter='SampleSession.*'
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "c3d/core/journal/replay.h"
#include "replay_test_support.h"
#include "test_helpers.h"

namespace c3d {
namespace {

std::string generate_sample_session() {
  test::MemoryJournal journal;
  journal.session_header.fields["users"] = {{{"user", 0}, {"name", "demo"}}};
  journal.session_header.fields["devices"] = {"hmd0", "pen0", "pip0"};
  journal.session_header.fields["student"] = "demo";
  journal.session_header.fields["exercise"] = "elementary";
  journal.session_header.fields["program"] = "c3d sample-session generator (tests/unit/test_replay_sample_session.cpp)";
  test::SessionRecorder rec(journal, 0.25);
  auto pen = [&](double x, double y, double z, int64_t buttons) { rec.sample("pen0", Vec3(x, y, z), buttons); };
  auto command = [&](const std::string& text) { EXPECT_TRUE(rec.command(text)) << text; };

  pen(0, 0, 0, 1);
  command(R"({"op":"point","id":"A","at":[0,0,0]})");
  pen(1, 0, 0, 1);
  command(R"({"op":"point","id":"B","at":[1,0,0]})");
  pen(0, 1, 0, 1);
  command(R"({"op":"point","id":"C","at":[0,1,0]})");
  rec.event("menu", {{"user", 0}, {"item", "circle"}});
  command(R"({"op":"circle","id":"k","through":["A","B","C"]})");
  command(R"({"op":"midpoint","id":"M","of":["B","C"]})");
  command(R"({"op":"line","id":"AM","through":["A","M"]})");
  command(R"({"op":"plane","id":"E","through":["A","B","C"]})");
  command(R"({"op":"sphere","id":"S","center":"M","point":"A"})");
  // A drag of B: three moves, one undo step.
  for (double x : {1.25, 1.5, 1.75}) {
    pen(x, 0, 0, 1);
    command(R"({"op":"move","id":"B","to":[)" + std::to_string(x) + R"(,0,0],"drag":"drag1"})");
  }
  pen(1.75, 0, 0, 0);
  rec.checkpoint();  // after the drag: a seek to a later command starts here
  command(R"({"op":"set","id":"S","color":"#ff8000"})");
  command(R"({"op":"undo"})");
  command(R"({"op":"undo"})");
  command(R"({"op":"redo"})");
  command(R"({"op":"point","id":"D","at":[0,0,1]})");
  command(R"({"op":"delete","id":"AM"})");
  command(R"({"op":"undo"})");
  pen(0, 0, 1, 0);
  return test::to_jsonl(journal);
}

TEST(SampleSession, FileIsWhatItsGeneratorRecords) {
  const auto path = std::filesystem::path(C3D_SOURCE_DIR) / "recordings" / "sessions" /
                    "elementary_session.jsonl";
  const std::string generated = generate_sample_session();
  if (const char* update = std::getenv("C3D_UPDATE_SESSIONS"); update && std::string(update) == "1") {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << generated;
  }
  EXPECT_EQ(test::read_file(path), generated)
      << path << " is not what the generator records; if the kernel's output changed on purpose, "
      << "regenerate it: C3D_UPDATE_SESSIONS=1 build/bin/c3d_unit_tests --gtest_filter='SampleSession.*'";
}

}  // namespace
}  // namespace c3d
