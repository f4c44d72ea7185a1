// The server spoken to over loopback: the teacher's API and its token, join
// codes, origins, hostile messages and clients, the pages' root, journals
// downloaded and verified, the teacher's live view and replay.
#include <gtest/gtest.h>

#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/key_file.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "server_test_support.h"

namespace c3d::classroom::test {
namespace {

using nlohmann::json;

json pen_sample(double t, double x, double y, double z, int buttons = 0) {
  return {{"t", t}, {"sample", {{"device", "pen"}, {"pos", {x, y, z}}, {"rot", {1, 0, 0, 0}}, {"buttons", buttons}}}};
}

TEST(ClassroomServer, EveryApiCallNeedsTheTeachersToken) {
  c3d::test::TempDir data;
  RunningServer s(data.path());
  for (const char* target : {"/api/rooms", "/api/exercises", "/api/journals", "/api/stats", "/api/rooms/x/journal"}) {
    const auto r = http_request(s.port(), http::verb::get, target);
    EXPECT_EQ(r.status, 401) << target;
    EXPECT_EQ(r.body, "") << target;
    EXPECT_EQ(http_request(s.port(), http::verb::get, target, "wrong-token-123").status, 401);
  }
  EXPECT_EQ(http_request(s.port(), http::verb::post, "/api/rooms", "", R"({"name":"x"})").status, 401);
  const auto list = http_request(s.port(), http::verb::get, "/api/rooms", s.token());
  EXPECT_EQ(list.status, 200);
  EXPECT_EQ(list.json(), json::array());
  const auto ex = http_request(s.port(), http::verb::get, "/api/exercises", s.token()).json();
  ASSERT_EQ(ex.size(), 1u);
  EXPECT_EQ(ex[0]["exercise"], "two-cylinders");
}

TEST(ClassroomServer, RoomsJoinCodesAndTheWelcome) {
  c3d::test::TempDir data;
  RunningServer s(data.path());
  const auto r = make_room(s, "Geometry 7b", "two-cylinders");
  EXPECT_EQ(r["room"], "geometry-7b");
  const std::string code = r["code"];
  EXPECT_EQ(code.size(), 14u);
  EXPECT_EQ(make_room(s, "Geometry 7b")["room"], "geometry-7b-2");
  EXPECT_EQ(http_request(s.port(), http::verb::post, "/api/rooms", s.token(), R"({"name":"x","exercise":"nope"})").status, 400);
  EXPECT_EQ(http_request(s.port(), http::verb::post, "/api/rooms", s.token(), "not json").status, 400);

  WsClient wrong(s.port(), ws_target("AAAA-BBBB-CCCC", "ann"));
  EXPECT_FALSE(wrong.open());
  EXPECT_EQ(wrong.status(), 403);

  std::string lower = code;
  for (auto& c : lower) c = static_cast<char>(std::tolower(c));
  WsClient ann(s.port(), ws_target(lower, "ann"));  // typed in lower case
  ASSERT_TRUE(ann.open());
  const auto welcome = ann.read_until([](const json& m) { return m.value("type", "") == "welcome"; });
  ASSERT_TRUE(welcome);
  EXPECT_EQ((*welcome)["user"], 0);
  EXPECT_EQ((*welcome)["exercise"], "two-cylinders");
  // The given objects come: the intersection curve as a binary polyline.
  const auto curve = ann.read_until([](const json& m) { return m.value("id", "") == "i"; });
  ASSERT_TRUE(curve);
  EXPECT_EQ((*curve)["draw"]["binary"], true);
  const auto bin = ann.read();
  ASSERT_TRUE(bin && bin->contains("binary"));
  EXPECT_GT((*bin)["binary"].get<std::size_t>(), 100u);

  const auto rooms = http_request(s.port(), http::verb::get, "/api/rooms", s.token()).json();
  ASSERT_EQ(rooms.size(), 2u);
  EXPECT_EQ(rooms[0]["users"][0]["name"], "ann");
  EXPECT_EQ(rooms[0]["users"][0]["connected"], true);
  EXPECT_EQ(rooms[0]["commands"], 10);  // the exercise's given commands
}

TEST(ClassroomServer, ForeignOriginsAndFailedJoinFloodsAreRefused) {
  c3d::test::TempDir data;
  ServeOptions o;
  o.limits.failed_joins_per_minute = 5;
  RunningServer s(data.path(), o);
  const std::string code = make_room(s, "r")["code"];
  WsClient evil(s.port(), ws_target(code, "ann"), "http://evil.example");
  EXPECT_FALSE(evil.open());
  EXPECT_EQ(evil.status(), 403);
  WsClient same(s.port(), ws_target(code, "ann"), "http://127.0.0.1:" + std::to_string(s.port()));
  EXPECT_TRUE(same.open());
  for (int i = 0; i < 5; ++i) EXPECT_EQ(WsClient(s.port(), ws_target("WRONG-CODE-" + std::to_string(i), "x")).status(), 403);
  // Now even the right code waits: guessing is throttled per address.
  EXPECT_EQ(WsClient(s.port(), ws_target(code, "bob")).status(), 429);
}

TEST(ClassroomServer, HostileMessagesGetErrorsAndChangeNothing) {
  c3d::test::TempDir data;
  RunningServer s(data.path());
  const auto r = make_room(s, "r");
  WsClient ann(s.port(), ws_target(r["code"], "ann"));
  ASSERT_TRUE(ann.open());
  const std::vector<std::string> bad = {
      "not json",
      "[1,2,3]",
      R"({"t": 1})",
      R"({"t": 1, "sample": {"device": "pen", "pos": [0, 0, "x"], "rot": [1, 0, 0, 0]}})",
      R"({"t": 1, "sample": {"device": "pen", "pos": [0, 0, 0], "rot": [2, 0, 0, 0]}})",
      R"({"t": 1, "sample": {"device": "pen", "pos": [0, 0, 1e6], "rot": [1, 0, 0, 0]}})",
      R"({"t": 1, "sample": {"device": "pen7", "pos": [0, 0, 0], "rot": [1, 0, 0, 0]}})",
      R"({"t": 1, "sample": {"device": "pen", "pos": [0, 0, 0], "rot": [1, 0, 0, 0], "buttons": -1}})",
      R"({"t": 1e300, "sample": {"device": "pen", "pos": [0, 0, 0], "rot": [1, 0, 0, 0]}})",
      R"({"t": 1, "key": "escape", "down": true})",
      R"({"t": 1, "key": "left", "down": "yes"})",
      R"({"t": "now", "key": "left", "down": true})",
  };
  int errors = 0;
  for (const auto& m : bad) {
    ann.send(m);
    const auto reply = ann.read_until([](const json& x) { return x.contains("error"); }, 1000);
    ASSERT_TRUE(reply) << m;
    ++errors;
  }
  ann.send_binary("\x01\x02");
  EXPECT_TRUE(ann.read_until([](const json& x) { return x.contains("error"); }, 1000));
  EXPECT_EQ(errors, static_cast<int>(bad.size()));
  // A good sample after all that is taken.
  ann.send_json(pen_sample(2, 0.1, 0.1, 0.1));
  ann.send_json({{"ping", 7}});
  const auto pong = ann.read_until([](const json& x) { return x.value("type", "") == "pong"; });
  ASSERT_TRUE(pong);
  EXPECT_EQ((*pong)["n"], 7);
  const auto rooms = http_request(s.port(), http::verb::get, "/api/rooms", s.token()).json();
  EXPECT_EQ(rooms[0]["samples"], 1);  // nothing of the bad ones was journaled
  EXPECT_EQ(rooms[0]["commands"], 0);
}

TEST(ClassroomServer, OversizedMessagesAndFloodsCloseTheConnection) {
  c3d::test::TempDir data;
  ServeOptions o;
  o.limits.messages_per_second = 200;
  o.limits.message_burst = 300;
  RunningServer s(data.path(), o);
  const auto r = make_room(s, "r");
  {
    WsClient big(s.port(), ws_target(r["code"], "ann"));
    ASSERT_TRUE(big.open());
    big.send(std::string(65 * 1024, ' '));
    EXPECT_FALSE(big.read_until([](const json&) { return false; }));
    EXPECT_EQ(big.close_code(), 1009);
  }
  {
    WsClient flood(s.port(), ws_target(r["code"], "bob"));
    ASSERT_TRUE(flood.open());
    beast::error_code ec;
    for (int i = 0; i < 2000; ++i) flood.send(json({{"ping", i}}).dump());
    EXPECT_FALSE(flood.read_until([](const json&) { return false; }));
    EXPECT_EQ(flood.close_code(), 1008);
    EXPECT_NE(flood.close_reason().find("flood"), std::string::npos);
  }
  // The server is fine, and another student joins.
  WsClient cem(s.port(), ws_target(r["code"], "cem"));
  EXPECT_TRUE(cem.open());
  const auto stats = http_request(s.port(), http::verb::get, "/api/stats", s.token()).json();
  EXPECT_EQ(stats["refused"]["oversized"], 1);
  EXPECT_EQ(stats["refused"]["floods"], 1);
}

TEST(ClassroomServer, ATeacherAtAThousandMessagesASecondIsNoFlood) {
  c3d::test::TempDir data;
  RunningServer s(data.path());
  const auto r = make_room(s, "r");
  WsClient ann(s.port(), ws_target(r["code"], "ann"));
  ASSERT_TRUE(ann.open());
  // 3000 samples sent as fast as the socket takes them (more than 1000/s).
  for (int i = 0; i < 3000; ++i) ann.send_json(pen_sample(i * 0.001, 0.3, 0.3, 0.3 + 1e-5 * i));
  ann.send_json({{"ping", 1}});
  EXPECT_TRUE(ann.read_until([](const json& x) { return x.value("type", "") == "pong"; }));
  const auto rooms = http_request(s.port(), http::verb::get, "/api/rooms", s.token()).json();
  EXPECT_EQ(rooms[0]["samples"], 3000);
}

TEST(ClassroomServer, NothingOutsideTheWebRootIsServed) {
  c3d::test::TempDir data, outside;
  std::ofstream(outside.path() / "secret.txt") << "secret\n";
  RunningServer s(data.path());
  std::filesystem::create_symlink(outside.path() / "secret.txt", s.web_root() / "link.txt");
  std::filesystem::create_directory(s.web_root() / "sub");
  std::ofstream(s.web_root() / "sub" / "ok.js") << "ok\n";
  EXPECT_EQ(http_request(s.port(), http::verb::get, "/").status, 200);
  EXPECT_NE(http_request(s.port(), http::verb::get, "/teacher").body.find("teacher page"), std::string::npos);
  EXPECT_EQ(http_request(s.port(), http::verb::get, "/sub/ok.js").body, "ok\n");
  for (const char* t : {"/../secret.txt", "/..%2fsecret.txt", "/%2e%2e/secret.txt", "/sub/../../secret.txt",
                        "/link.txt", "/%00index.html", "/.hidden", "/sub/%2e%2e%2f%2e%2e%2fsecret.txt", "/%zz",
                        "/sub\\..\\..\\secret.txt"}) {
    const auto r = http_request(s.port(), http::verb::get, t);
    EXPECT_EQ(r.status, 404) << t;
    EXPECT_EQ(r.body.find("secret"), std::string::npos) << t;
  }
  // The data directory (class key, journals) is not under the web root.
  EXPECT_EQ(http_request(s.port(), http::verb::get, "/class.key").status, 404);
}

TEST(ClassroomServer, TheJournalDownloadsVerifiesUnderTheClassKeyAndTheTeacherWatches) {
  c3d::test::TempDir data, out;
  RunningServer s(data.path());
  const auto r = make_room(s, "r", "two-cylinders");
  WsClient teacher(s.port(), "/ws/teacher?token=" + s.token() + "&watch=r");
  ASSERT_TRUE(teacher.open());
  EXPECT_EQ(WsClient(s.port(), "/ws/teacher?token=nope&watch=r").status(), 401);
  WsClient ann(s.port(), ws_target(r["code"], "ann"));
  ASSERT_TRUE(ann.open());
  // Desktop keys: the pen moves right twice; the teacher sees ann's pen.
  ann.send_json({{"t", 1.0}, {"key", "right"}, {"down", true}});
  ann.send_json({{"t", 1.1}, {"key", "right"}, {"down", true}});
  const auto seen = teacher.read_until([](const json& m) {
    if (m.value("type", "") != "users") return false;
    for (const auto& u : m["users"])
      if (u["name"] == "ann" && !u["pen"].is_null()) return true;
    return false;
  });
  ASSERT_TRUE(seen);
  const auto dl = http_request(s.port(), http::verb::get, "/api/rooms/r/journal", s.token());
  ASSERT_EQ(dl.status, 200);
  const std::string path = (out.path() / "r.sqlite").string();
  std::ofstream(path, std::ios::binary) << dl.body;
  journal::SqliteJournalReader reader(path);
  EXPECT_EQ(reader.header().fields["room"], "r");
  EXPECT_EQ(reader.header().fields["exercise"], "two-cylinders");
  const std::string key = journal::read_key_file((data.path() / "class.key").string());
  const auto rep = journal::verify_journal(reader, journal::VerifyOptions{key});
  EXPECT_TRUE(rep.intact && rep.closed) << rep.message;  // the export of a room in class is closed
  EXPECT_GE(rep.records, 14u);  // 10 given commands, the user, the keys and their samples
  // ... so the grader with the class key takes it, while the room goes on.
  c3d::test::TempDir graded;
  const std::string result = (graded.path() / "grade.json").string();
  const std::string cmd = std::string(C3D_GRADE_BINARY) + " " + two_cylinders_exercise() + " " + path +
                          " --key-file " + (data.path() / "class.key").string() + " --require-signed --json " +
                          result + " > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(json::parse(c3d::test::read_file(result))["sessions"][0]["verification"]["status"], "verified");
  ann.send_json({{"t", 1.2}, {"key", "right"}, {"down", true}});
  ann.send_json({{"ping", 2}});
  EXPECT_TRUE(ann.read_until([](const json& x) { return x.value("type", "") == "pong"; }));
  EXPECT_EQ(http_request(s.port(), http::verb::get, "/api/rooms", s.token()).json()[0]["commands"], 10);
  EXPECT_EQ(std::filesystem::status(data.path() / "class.key").permissions() & std::filesystem::perms::all,
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
}

TEST(ClassroomServer, AStoppedServerClosesItsJournalsAndARestartReopensTheRooms) {
  c3d::test::TempDir data;
  std::string code;
  {
    RunningServer s(data.path());
    code = make_room(s, "r")["code"];
    WsClient ann(s.port(), ws_target(code, "ann"));
    ASSERT_TRUE(ann.open());
    ann.send_json(pen_sample(1, 0.2, 0.2, 0.2));
    ann.send_json({{"ping", 1}});
    ASSERT_TRUE(ann.read_until([](const json& x) { return x.value("type", "") == "pong"; }));
    s.stop();
  }
  {
    journal::SqliteJournalReader reader((data.path() / "rooms" / "r.sqlite").string());
    const std::string key = journal::read_key_file((data.path() / "class.key").string());
    const auto rep = journal::verify_journal(reader, journal::VerifyOptions{key});
    EXPECT_TRUE(rep.intact && rep.closed) << rep.message;
  }
  {
    // The grader holding the class key takes the room's journal as recorded by the server.
    c3d::test::TempDir outdir;
    const std::string out = (outdir.path() / "grade.json").string();
    const std::string cmd = std::string(C3D_GRADE_BINARY) + " " + two_cylinders_exercise() + " " +
                            (data.path() / "rooms" / "r.sqlite").string() + " --key-file " +
                            (data.path() / "class.key").string() + " --require-signed --json " + out + " > /dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    const auto text = c3d::test::read_file(out);
    const auto j = json::parse(text);
    EXPECT_EQ(j["sessions"][0]["verification"]["status"], "verified") << text;
    EXPECT_EQ(j["sessions"][0]["verification"]["recorder"].get<std::string>().rfind("c3d-class serve", 0), 0u);
    EXPECT_EQ(j["sessions"][0]["verification"]["place"], "r");
  }
  RunningServer again(data.path());
  const auto rooms = http_request(again.port(), http::verb::get, "/api/rooms", again.token()).json();
  ASSERT_EQ(rooms.size(), 1u);
  EXPECT_EQ(rooms[0]["samples"], 1);
  EXPECT_EQ(rooms[0]["users"][0]["name"], "ann");
  WsClient ann(again.port(), ws_target(code, "ann"));  // the same code still opens it
  ASSERT_TRUE(ann.open());
  const auto welcome = ann.read_until([](const json& m) { return m.value("type", "") == "welcome"; });
  EXPECT_EQ((*welcome)["user"], 0);
}

TEST(ClassroomServer, PerStudentClassesGiveEveryStudentTheirOwnRoom) {
  c3d::test::TempDir data;
  RunningServer s(data.path());
  const auto r = make_room(s, "7b", "two-cylinders", true);
  WsClient ann(s.port(), ws_target(r["code"], "Ann"));
  WsClient bob(s.port(), ws_target(r["code"], "Bob"));
  ASSERT_TRUE(ann.open() && bob.open());
  const auto wa = ann.read_until([](const json& m) { return m.value("type", "") == "welcome"; });
  const auto wb = bob.read_until([](const json& m) { return m.value("type", "") == "welcome"; });
  EXPECT_EQ((*wa)["room"], "7b-ann");
  EXPECT_EQ((*wb)["room"], "7b-bob");
  EXPECT_EQ((*wa)["user"], 0);
  EXPECT_EQ((*wb)["user"], 0);
  const auto rooms = http_request(s.port(), http::verb::get, "/api/rooms", s.token()).json();
  ASSERT_EQ(rooms.size(), 3u);
  EXPECT_EQ(rooms[1]["student"], "Ann");
  EXPECT_EQ(rooms[1]["class"], "7b");
}

TEST(ClassroomServer, ASynthesizedSessionSentOverTheWebSocketGivesItsConstruction) {
  c3d::test::TempDir data;
  ServeOptions o;
  o.limits.messages_per_second = 1e6;  // the whole session at once
  o.limits.message_burst = 1e6;
  RunningServer s(data.path(), o);
  const auto r = make_room(s, "loop");
  journal::SqliteJournalReader reader(std::string(C3D_SOURCE_DIR) + "/recordings/sessions/synth/frenet_frame.sqlite");
  std::vector<journal::Sample> samples;
  std::optional<std::string> last_hash;
  reader.for_each(0, [&](std::size_t, const journal::Record& rec) {
    if (const auto* x = std::get_if<journal::Sample>(&rec)) samples.push_back(*x);
    if (const auto* c = std::get_if<journal::CommandRecord>(&rec)) last_hash = c->hash;
    return true;
  });
  ASSERT_TRUE(last_hash);
  WsClient student(s.port(), ws_target(r["code"], "synth"));
  ASSERT_TRUE(student.open());
  std::size_t sent = 0;
  for (const auto& x : samples) {
    if (x.device.back() != '0') continue;  // user 0's devices
    const std::string type = x.device.substr(0, x.device.size() - 1);
    student.send_json({{"t", x.t},
                       {"sample",
                        {{"device", type}, {"pos", {x.pos.x(), x.pos.y(), x.pos.z()}},
                         {"rot", {x.rot[0], x.rot[1], x.rot[2], x.rot[3]}}, {"buttons", x.buttons}}}});
    ++sent;
  }
  student.send_json({{"ping", 1}});
  ASSERT_TRUE(student.read_until([](const json& m) { return m.value("type", "") == "pong"; }));
  const auto rooms = http_request(s.port(), http::verb::get, "/api/rooms", s.token()).json();
  EXPECT_EQ(rooms[0]["samples"], sent);
  EXPECT_EQ(rooms[0]["state_hash"], *last_hash);
  EXPECT_EQ(rooms[0]["rejected"], 0);
}

}  // namespace
}  // namespace c3d::classroom::test
