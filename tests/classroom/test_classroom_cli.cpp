// `c3d-class serve` as a process: what it prints, SIGTERM closing every
// journal with exit 0, SIGKILL in the middle of a class and a restart with
// the same data directory losing nothing that was committed, start-up errors.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <regex>

#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/key_file.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "server_test_support.h"

namespace c3d::classroom::test {
namespace {

using nlohmann::json;

/// The server binary started with arguments; stdout read line by line.
class ServerProcess {
 public:
  explicit ServerProcess(const std::vector<std::string>& args) {
    int out[2];
    EXPECT_EQ(pipe(out), 0);
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], 1);
      close(out[0]);
      std::vector<char*> argv;
      static std::string binary = C3D_CLASS_BINARY;
      argv.push_back(binary.data());
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(binary.c_str(), argv.data());
      _exit(127);
    }
    close(out[1]);
    out_ = fdopen(out[0], "r");
  }
  ~ServerProcess() {
    if (pid_ > 0 && !waited_) {
      kill(pid_, SIGKILL);
      wait_exit();
    }
    if (out_) fclose(out_);
  }
  /// The next line of stdout ("" at its end).
  std::string line() {
    char buf[4096];
    if (!fgets(buf, sizeof buf, out_)) return "";
    std::string s(buf);
    if (!s.empty() && s.back() == '\n') s.pop_back();
    return s;
  }
  /// Reads the two start-up lines: the port and the token.
  bool started() {
    const std::regex listening(R"(listening on http://127\.0\.0\.1:(\d+)/)");
    std::smatch m;
    const std::string l1 = line();
    if (!std::regex_match(l1, m, listening)) return false;
    port_ = static_cast<uint16_t>(std::stoi(m[1]));
    const std::string l2 = line();
    if (l2.rfind("teacher token: ", 0) != 0) return false;
    token_ = l2.substr(15);
    return true;
  }
  void signal(int sig) { kill(pid_, sig); }
  int wait_exit() {
    int status = 0;
    waitpid(pid_, &status, 0);
    waited_ = true;
    return status;
  }
  uint16_t port() const { return port_; }
  const std::string& token() const { return token_; }

 private:
  pid_t pid_ = -1;
  FILE* out_ = nullptr;
  bool waited_ = false;
  uint16_t port_ = 0;
  std::string token_;
};

std::vector<std::string> serve_args(const std::filesystem::path& data, const std::string& token = "") {
  std::vector<std::string> a{"serve", "--data", data.string(), "--port", "0", "--exercise", two_cylinders_exercise()};
  if (!token.empty()) a.insert(a.end(), {"--teacher-token", token});
  return a;
}

json room_via(const ServerProcess& p, const std::string& name) {
  const auto r = http_request(p.port(), http::verb::post, "/api/rooms", p.token(), json{{"name", name}}.dump());
  EXPECT_EQ(r.status, 200) << r.body;
  return r.json();
}

TEST(ClassroomCli, PrintsWhereItListensAndSigtermClosesEveryJournal) {
  c3d::test::TempDir data;
  ServerProcess p(serve_args(data.path(), "a-token-of-the-teacher"));
  ASSERT_TRUE(p.started());
  EXPECT_EQ(p.token(), "a-token-of-the-teacher");
  const auto r = room_via(p, "r");
  {
    WsClient ann(p.port(), ws_target(r["code"], "ann"));
    ASSERT_TRUE(ann.open());
    ann.send_json({{"t", 1}, {"key", "left"}, {"down", true}});
    ann.send_json({{"ping", 1}});
    ASSERT_TRUE(ann.read_until([](const json& m) { return m.value("type", "") == "pong"; }));
    p.signal(SIGTERM);
    EXPECT_FALSE(ann.read_until([](const json&) { return false; }));  // the server goes away
  }
  const int status = p.wait_exit();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  journal::SqliteJournalReader reader((data.path() / "rooms" / "r.sqlite").string());
  const auto rep = journal::verify_journal(reader, journal::VerifyOptions{journal::read_key_file((data.path() / "class.key").string())});
  EXPECT_TRUE(rep.intact) << rep.message;
  EXPECT_TRUE(rep.closed) << rep.message;
  EXPECT_FALSE(std::filesystem::exists(data.path() / "rooms" / "r.sqlite-wal"));
}

TEST(ClassroomCli, SigkillLosesNothingCommittedAndTheClassCarriesOn) {
  c3d::test::TempDir data;
  std::string code;
  uint64_t samples_before = 0;
  {
    ServerProcess p(serve_args(data.path()));
    ASSERT_TRUE(p.started());
    code = room_via(p, "r")["code"];
    WsClient ann(p.port(), ws_target(code, "ann"));
    ASSERT_TRUE(ann.open());
    for (int i = 0; i < 200; ++i)
      ann.send_json({{"t", i * 0.011}, {"sample", {{"device", "hmd"}, {"pos", {0, -0.5, 0.4 + 1e-4 * i}}, {"rot", {1, 0, 0, 0}}}}});
    ann.send_json({{"ping", 1}});
    ASSERT_TRUE(ann.read_until([](const json& m) { return m.value("type", "") == "pong"; }));
    // The recorder commits every 20 ms: wait for two batches.
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    samples_before = 200;
    p.signal(SIGKILL);
    p.wait_exit();
  }
  EXPECT_TRUE(std::filesystem::exists(data.path() / "rooms" / "r.sqlite-wal"));
  ServerProcess again(serve_args(data.path()));
  ASSERT_TRUE(again.started());
  const auto rooms = http_request(again.port(), http::verb::get, "/api/rooms", again.token()).json();
  ASSERT_EQ(rooms.size(), 1u);
  EXPECT_EQ(rooms[0]["samples"], samples_before);
  WsClient ann(again.port(), ws_target(code, "ann"));
  ASSERT_TRUE(ann.open());
  const auto welcome = ann.read_until([](const json& m) { return m.value("type", "") == "welcome"; });
  EXPECT_EQ((*welcome)["user"], 0);
  ann.send_json({{"t", 100}, {"sample", {{"device", "hmd"}, {"pos", {0, -0.5, 0.5}}, {"rot", {1, 0, 0, 0}}}}});
  ann.send_json({{"ping", 2}});
  ASSERT_TRUE(ann.read_until([](const json& m) { return m.value("type", "") == "pong"; }));
  again.signal(SIGTERM);
  EXPECT_EQ(WEXITSTATUS(again.wait_exit()), 0);
  journal::SqliteJournalReader reader((data.path() / "rooms" / "r.sqlite").string());
  const auto rep = journal::verify_journal(reader, journal::VerifyOptions{journal::read_key_file((data.path() / "class.key").string())});
  EXPECT_TRUE(rep.intact && rep.closed) << rep.message;
}

TEST(ClassroomCli, StartUpErrorsNameTheProblem) {
  c3d::test::TempDir data;
  {
    ServerProcess bad({"serve", "--data", data.path().string(), "--host", "not-an-address"});
    EXPECT_EQ(bad.line(), "");
    const int status = bad.wait_exit();
    EXPECT_EQ(WEXITSTATUS(status), 1);
  }
  {
    ServerProcess bad({"serve", "--data", data.path().string(), "--tls-cert", "/nonexistent.pem", "--tls-key", "/nonexistent.pem"});
    EXPECT_EQ(WEXITSTATUS(bad.wait_exit()), 1);
  }
  std::ofstream(data.path() / "rooms.json") << "{not json";
  ServerProcess damaged(serve_args(data.path()));
  EXPECT_EQ(WEXITSTATUS(damaged.wait_exit()), 1);
}

}  // namespace
}  // namespace c3d::classroom::test
