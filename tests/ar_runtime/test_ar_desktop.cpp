// Desktop mode driven end to end: a key file (key_source.h) through
// `c3d-ar run --desktop --keys` builds two points and the line through them
// with the PIP's buttons, at the tip positions the key map predicts (1 cm grid
// steps from the pen's home pose); the journal replays with `c3d replay
// --verify` to the same hash and is the same bytes on every run; malformed
// key files fail naming the line. Under Xvfb, the real window driven by
// xdotool's key presses journals the commands the same keys predict.
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <variant>

#include <nlohmann/json.hpp>

#include "ar_tool_support.h"
#include "desktop_key_script.h"
#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/key_source.h"
#include "c3d/core/interaction/desktop_rig.h"
#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/core/journal/journal_open.h"
#include "test_helpers.h"

namespace c3d::ar {
namespace {

namespace fs = std::filesystem;
using interaction::DesktopRig;
using interaction::KeyEvent;
using test::KeyScript;
using test::kArTool;
using test::tip_at;
using test::run_tool;
using test::ToolRun;

const std::string kCamera640 = std::string(C3D_SOURCE_DIR) + "/recordings/ar/webcam_640x480_uncalibrated.yml";

// Two free points in front of the user (clear of the panel) and the line.
const std::array<int, 3> kCellA{-2, 0, 2}, kCellB{2, 3, 2};

/// Point mode on, a point at A and at B, point mode off, select A and B,
/// open the 2D menu, press its line button.
void two_points_and_a_line(KeyScript& s) {
  s.press_widget("sys:point");
  s.move_to(kCellA);
  s.click();
  s.move_to(kCellB);
  s.click();
  s.press_widget("sys:point");
  s.move_to(kCellA);
  s.click();
  s.move_to(kCellB);
  s.click();
  s.press_widget("tab:2D");
  s.press_widget("op:line");
}

std::vector<journal::CommandRecord> commands_of(const std::string& journal) {
  std::vector<journal::CommandRecord> out;
  const auto reader = journal::open_journal_reader(journal);
  reader->for_each(0, [&](std::size_t, const journal::Record& r) {
    if (const auto* c = std::get_if<journal::CommandRecord>(&r)) out.push_back(*c);
    return true;
  });
  return out;
}

Vec3 vec_of(const nlohmann::ordered_json& j) { return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); }

std::string hash_line(const std::string& out) {
  const auto at = out.find("hash ");
  return at == std::string::npos ? "" : out.substr(at + 5, out.find('\n', at) - at - 5);
}

TEST(ArDesktop, KeyFileBuildsTwoPointsAndTheLineAtTheKeyMapsPositionsAndReplaysToTheSameHash) {
  ASSERT_TRUE(fs::exists(kArTool)) << "build the c3d-ar target";
  KeyScript script;
  two_points_and_a_line(script);
  ASSERT_EQ(script.probe().command_count(), 3);  // the probe agrees the script does what it says
  c3d::test::TempDir dir;
  const std::string keys = dir.write("keys.jsonl", script.jsonl());
  const std::string journal = (dir.path() / "a.sqlite").string();
  const ToolRun r = run_tool(kArTool + " run --desktop --keys " + keys + " --record " + journal);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("commands 3"), std::string::npos) << r.out;
  // Headless and no output: nothing drawn, but every frame span was walked.
  const double last = script.events().back().t;
  int64_t span = 0;
  while (!(last < static_cast<double>(span + 1) / 30.0)) ++span;
  EXPECT_NE(r.out.find("frames " + std::to_string(span + 2) + " "), std::string::npos) << r.out;

  const auto commands = commands_of(journal);
  ASSERT_EQ(commands.size(), 3u);
  EXPECT_EQ(commands[0].command["op"], "point");
  EXPECT_EQ(commands[1].command["op"], "point");
  EXPECT_LT((vec_of(commands[0].command["at"]) - tip_at(kCellA)).norm(), 1e-12) << commands[0].command.dump();
  EXPECT_LT((vec_of(commands[1].command["at"]) - tip_at(kCellB)).norm(), 1e-12) << commands[1].command.dump();
  // Closed form: A = home + 0.01 * (-2, 0, 2), B = home + 0.01 * (2, 3, 2).
  EXPECT_LT((tip_at(kCellA) - Vec3(-0.02, -0.40, 0.32)).norm(), 1e-15);
  EXPECT_LT((tip_at(kCellB) - Vec3(0.02, -0.37, 0.32)).norm(), 1e-15);
  EXPECT_EQ(commands[2].command["op"], "line");
  EXPECT_EQ(commands[2].command["through"], nlohmann::ordered_json::parse(R"(["obj1", "obj2"])"))
      << commands[2].command.dump();
  // The line runs from A to B.
  Construction c;
  for (const auto& cmd : commands) c.apply(cmd.command);
  EXPECT_LT((c3d::test::to_vec(c3d::test::object_json(c, "obj1")["point"]) - tip_at(kCellA)).norm(), 1e-12);
  EXPECT_LT((c3d::test::to_vec(c3d::test::object_json(c, "obj2")["point"]) - tip_at(kCellB)).norm(), 1e-12);
  EXPECT_EQ(c3d::test::object_json(c, "obj3")["kind"], "line");
  // Key times are the file's: the line was pressed at the last key-down.
  EXPECT_DOUBLE_EQ(commands[2].t, script.events()[script.events().size() - 2].t);

  // `c3d replay --verify` reproduces every hash and ends at the run's.
  const auto replay = c3d::test::run_c3d("replay --verify --hash " + journal, dir);
  ASSERT_EQ(replay.exit_code, 0) << replay.out << replay.err;
  ASSERT_FALSE(hash_line(r.out).empty()) << r.out;
  EXPECT_NE(replay.out.find(hash_line(r.out)), std::string::npos) << replay.out << " vs " << r.out;
}

TEST(ArDesktop, TwoRunsOfAKeyFileJournalTheSameBytesAndDrawingDoesNotChangeThem) {
  ASSERT_TRUE(fs::exists(kArTool)) << "build the c3d-ar target";
  KeyScript script;
  two_points_and_a_line(script);
  c3d::test::TempDir dir;
  const std::string keys = dir.write("keys.jsonl", script.jsonl());
  const std::string a = (dir.path() / "a.sqlite").string(), b = (dir.path() / "b.sqlite").string();
  ASSERT_EQ(run_tool(kArTool + " run --desktop --keys " + keys + " --record " + a).code, 0);
  // The second run draws every frame (at 2 frames a second) into PNG files.
  const std::string frames = (dir.path() / "frames").string();
  const ToolRun r = run_tool(kArTool + " run --desktop --keys " + keys + " --record " + b + " --fps 2 --out " + frames);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(c3d::test::read_file(a), c3d::test::read_file(b));
  EXPECT_GT(fs::file_size(a), 0u);
  const double last = script.events().back().t;
  int64_t span = 0;
  while (!(last < static_cast<double>(span + 1) / 2.0)) ++span;
  const auto frame = [&](int64_t i) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%06lld.png", static_cast<long long>(i));
    return frames + name;
  };
  EXPECT_TRUE(fs::exists(frame(span + 1)));  // the last frame shows the last keys' effect
  EXPECT_FALSE(fs::exists(frame(span + 2)));
  EXPECT_NE(r.out.find("frames " + std::to_string(span + 2) + " "), std::string::npos) << r.out;
  // The first frame (the empty scene from home) and the last (two points and a line) differ.
  EXPECT_NE(c3d::test::read_file(frame(0)), c3d::test::read_file(frame(span + 1)));
}

TEST(ArDesktop, KeyFileErrorsNameTheLine) {
  const auto error_of = [](const std::string& text) {
    std::istringstream in(text);
    try {
      parse_key_script(in, "k.jsonl");
    } catch (const ArError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string ok = "{\"t\": 0, \"key\": \"left\"}\n";
  EXPECT_NE(error_of(ok + "\n# a comment\n{\"t\": 0.1, \"key\": \"right\"\n").find("k.jsonl:4: not JSON"),
            std::string::npos);
  EXPECT_NE(error_of(ok + "[1, 2]\n").find("k.jsonl:2: a key event is a JSON object"), std::string::npos);
  EXPECT_NE(error_of(ok + "{\"key\": \"left\"}\n").find("k.jsonl:2: \"t\""), std::string::npos);
  EXPECT_NE(error_of(ok + "{\"t\": \"1\", \"key\": \"left\"}\n").find("k.jsonl:2: \"t\""), std::string::npos);
  EXPECT_NE(error_of("{\"t\": -1, \"key\": \"left\"}\n").find("k.jsonl:1: t -1 is not a time"), std::string::npos);
  EXPECT_NE(error_of("{\"t\": 0.5, \"key\": \"left\"}\n{\"t\": 0.25, \"key\": \"left\"}\n")
                .find("k.jsonl:2: t 0.25 is before the previous key's 0.5"),
            std::string::npos);
  EXPECT_NE(error_of(ok + "{\"t\": 1}\n").find("k.jsonl:2: \"key\""), std::string::npos);
  EXPECT_NE(error_of(ok + "{\"t\": 1, \"key\": \"space\", \"down\": 1}\n").find("k.jsonl:2: \"down\""),
            std::string::npos);
  EXPECT_NE(error_of(ok + "{\"t\": 1, \"key\": \"left\", \"user\": 1}\n").find("k.jsonl:2: unknown field \"user\""),
            std::string::npos);
  EXPECT_NE(error_of("\n# nothing\n").find("k.jsonl: no keys"), std::string::npos);
  // A time beyond a day (milliseconds, say) would have the loop walk 3e10 frames.
  EXPECT_NE(error_of(ok + "{\"t\": 1e9, \"key\": \"left\"}\n").find("k.jsonl:2: t 1e+09 is more than a day (86400 s"),
            std::string::npos)
      << error_of(ok + "{\"t\": 1e9, \"key\": \"left\"}\n");
  EXPECT_EQ(error_of(ok + "{\"t\": 86400, \"key\": \"left\"}\n"), "no error");
  // Times may repeat (two keys in one instant), and down defaults to true.
  std::istringstream in(ok + "{\"t\": 0, \"key\": \"space\", \"down\": false}\n{\"t\": 0, \"key\": \"space\"}\n");
  const auto keys = parse_key_script(in, "k.jsonl");
  ASSERT_EQ(keys.size(), 3u);
  EXPECT_FALSE(keys[1].down);
  EXPECT_TRUE(keys[2].down);
  EXPECT_EQ(keys[0].user, 0);
}

TEST(ArDesktop, UnknownKeyNamesAreRefused) {
  for (const char* name : {"x", "Left", "pageup", "q", "escape", "", "space "}) {
    std::istringstream in(std::string("{\"t\": 0, \"key\": \"") + name + "\"}\n");
    try {
      parse_key_script(in, "k.jsonl");
      ADD_FAILURE() << "accepted \"" << name << "\"";
    } catch (const ArError& e) {
      EXPECT_NE(std::string(e.what()).find("k.jsonl:1: unknown key \"" + std::string(name) + "\""), std::string::npos)
          << e.what();
    }
  }
  // Every name of the key map is accepted.
  for (const char* name : {"left", "right", "up", "down", "page_up", "page_down", "home", "end", "space", "0", "1", "w",
                           "e", "d", "g", "t", "r", "f"}) {
    std::istringstream in(std::string("{\"t\": 0, \"key\": \"") + name + "\"}\n");
    EXPECT_EQ(parse_key_script(in, "k.jsonl").at(0).key, name);
  }
}

TEST(ArDesktop, TheCommandLineRefusesABadKeyFileWithExit1AndTheLine) {
  ASSERT_TRUE(fs::exists(kArTool)) << "build the c3d-ar target";
  c3d::test::TempDir dir;
  const std::string bad = dir.write("bad.jsonl", "{\"t\": 0, \"key\": \"left\"}\n{\"t\": 0.1, \"key\": \"jump\"}\n");
  const std::string journal = (dir.path() / "s.sqlite").string();
  const ToolRun r = run_tool(kArTool + " run --desktop --keys " + bad + " --record " + journal);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find(bad + ":2: unknown key \"jump\""), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(journal));  // checked before anything is recorded
  const std::string broken = dir.write("broken.jsonl", "{\"t\": 0, \"key\": \"left\"}\n{\"t\": 0.1,\n");
  const ToolRun b = run_tool(kArTool + " run --desktop --keys " + broken);
  EXPECT_EQ(b.code, 1);
  EXPECT_NE(b.out.find(broken + ":2: not JSON"), std::string::npos) << b.out;
  const ToolRun missing = run_tool(kArTool + " run --desktop --keys " + (dir.path() / "none.jsonl").string());
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.out.find("none.jsonl: cannot be read"), std::string::npos) << missing.out;
  // --keys belongs to desktop mode (a usage error); desktop mode needs a window or a key file.
  EXPECT_EQ(run_tool(kArTool + " run --keys " + bad).code, 2);
  const ToolRun neither = run_tool(kArTool + " run --desktop");
  EXPECT_EQ(neither.code, 1);
  EXPECT_NE(neither.out.find("--keys"), std::string::npos) << neither.out;
}

TEST(ArDesktop, AScriptHandsOutItsKeysByFrameSpanAndQuitsWhenDone) {
  const auto source = make_script_key_source({{0.0, 0, "left", true}, {0.05, 0, "left", true}, {0.1, 0, "up", true}});
  auto p = source->poll(0.05);  // [0, 0.05)
  ASSERT_EQ(p.keys.size(), 1u);
  EXPECT_FALSE(p.quit);
  p = source->poll(0.075);
  ASSERT_EQ(p.keys.size(), 1u);
  EXPECT_DOUBLE_EQ(p.keys[0].t, 0.05);
  EXPECT_FALSE(p.quit);
  p = source->poll(0.1);  // 0.1 is the next span's
  EXPECT_TRUE(p.keys.empty());
  EXPECT_FALSE(p.quit);
  p = source->poll(0.2);
  ASSERT_EQ(p.keys.size(), 1u);
  EXPECT_EQ(p.keys[0].key, "up");
  EXPECT_TRUE(p.quit);
  EXPECT_THROW(make_script_key_source({{0.1, 0, "left", true}, {0.0, 0, "left", true}}), ArError);
}

/// xdotool's names of the key map's keys (X keysyms).
std::string keysym(const std::string& key) {
  if (key == "left") return "Left";
  if (key == "right") return "Right";
  if (key == "up") return "Up";
  if (key == "down") return "Down";
  if (key == "page_up") return "Prior";
  if (key == "page_down") return "Next";
  if (key == "home") return "Home";
  if (key == "end") return "End";
  return key;
}

TEST(ArDesktop, TheRealWindowDrivenByKeyPressesUnderXvfbJournalsThePredictedPoint) {
  ASSERT_TRUE(fs::exists(kArTool)) << "build the c3d-ar target";
  if (!test::has_program("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
  if (!test::has_program("xdotool")) GTEST_SKIP() << "xdotool is not installed (apt-get install xdotool)";
  // Point mode on, then a point 5 cm beyond the Point button (off the panel, away from the user).
  KeyScript script;
  script.press_widget("sys:point");
  const std::array<int, 3> at_button = script.cell_of("sys:point");
  const std::array<int, 3> cell{at_button[0], at_button[1] + 5, at_button[2]};
  script.move_to(cell);
  script.click();
  ASSERT_EQ(script.probe().command_count(), 1);
  // The window sees presses only: each space press toggles the button, so
  // the script's key-ups are presses too.
  std::string presses;
  for (const auto& k : script.events()) presses += " " + keysym(k.key);
  c3d::test::TempDir dir;
  const std::string journal = (dir.path() / "s.sqlite").string();
  const std::string log = (dir.path() / "run.txt").string();
  // The window keeps one key per frame: presses 0.2 s apart, far longer than a
  // 640x480 frame. Bounded: q ends it, else timeout and --max-frames do.
  const std::string sh = "timeout 120 " + kArTool + " run --desktop --show --calib " + kCamera640 +
                         " --max-frames 4000 --record " + journal + " > " + log + " 2>&1 & pid=$!; " +
                         "win=$(timeout 30 xdotool search --sync --name '^c3d-ar$' | head -1); " +
                         "if [ -n \"$win\" ]; then xdotool windowfocus --sync $win; sleep 0.5; " +
                         "xdotool key --delay 200" + presses + " q; else kill $pid; fi; " +
                         "wait $pid; echo exit $?; cat " + log;
  std::ofstream(dir.path() / "drive.sh") << sh << "\n";
  const ToolRun r = run_tool(test::under_xvfb("sh " + (dir.path() / "drive.sh").string()));
  ASSERT_NE(r.out.find("exit 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("commands 1"), std::string::npos) << r.out;
  const auto commands = commands_of(journal);
  ASSERT_EQ(commands.size(), 1u) << r.out;
  EXPECT_EQ(commands[0].command["op"], "point");
  EXPECT_LT((vec_of(commands[0].command["at"]) - tip_at(cell)).norm(), 1e-12) << commands[0].command.dump();
  // Closed form: the cell nearest the Point button's centre is (-13, -5, 2)
  // (docs/interaction.md's example takes its neighbour (-12, -5, 2)); then 5 cm off the panel, away from the user.
  EXPECT_EQ(at_button, (std::array<int, 3>{-13, -5, 2}));
  EXPECT_LT((tip_at(cell) - Vec3(-0.13, -0.40, 0.32)).norm(), 1e-15);
  // The journal of a person's keys replays like a scripted one.
  const auto replay = c3d::test::run_c3d("replay --verify --hash " + journal, dir);
  EXPECT_EQ(replay.exit_code, 0) << replay.out << replay.err;
  EXPECT_NE(replay.out.find(hash_line(r.out)), std::string::npos) << replay.out;
}

TEST(ArDesktop, EscapeInTheRealWindowQuits) {
  // The window backend's own Escape code (Qt's 0x01000000 or 27, GTK's 27
  // with modifier bits) ends the run: else only the timeout would.
  ASSERT_TRUE(fs::exists(kArTool)) << "build the c3d-ar target";
  if (!test::has_program("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
  if (!test::has_program("xdotool")) GTEST_SKIP() << "xdotool is not installed (apt-get install xdotool)";
  c3d::test::TempDir dir;
  const std::string log = (dir.path() / "run.txt").string();
  const std::string sh = "timeout 60 " + kArTool + " run --desktop --show --calib " + kCamera640 +
                         " --max-frames 100000 --record " + (dir.path() / "s.sqlite").string() + " > " + log +
                         " 2>&1 & pid=$!; win=$(timeout 30 xdotool search --sync --name '^c3d-ar$' | head -1); " +
                         "if [ -n \"$win\" ]; then xdotool windowfocus --sync $win; sleep 0.5; xdotool key Escape; " +
                         "else kill $pid; fi; wait $pid; echo exit $?; cat " + log;
  std::ofstream(dir.path() / "drive.sh") << sh << "\n";
  const ToolRun r = run_tool(test::under_xvfb("sh " + (dir.path() / "drive.sh").string()));
  EXPECT_NE(r.out.find("exit 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("commands 0"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace c3d::ar
