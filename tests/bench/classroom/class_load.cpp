// The classroom's load benchmark (docs/benchmarks.md "Classroom"): starts
// `c3d-class serve`, makes a room of an exercise (the saddle by default), and
// connects N students that each send head, pen and PIP samples at H Hz for S
// seconds in continuous motion, while student 0 presses on the point at
// --drag (the saddle's middle control point S11) and drags it up and down by
// 5 cm, so that a surface and the point glued on it change all along. Reports the samples the room journaled against those
// sent, the server's CPU time, the server's own p50/p99 time from a
// message's arrival to the construction update it caused being handed to the
// writers, and the bytes each client received per second.
//
//   c3d_class_load [--server BIN] [--students 30] [--hz 90] [--seconds 60]
//                  [--exercise FILE] [--drag X,Y,Z]
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <thread>

#include <boost/asio.hpp>
#include <boost/beast.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using nlohmann::json;

namespace {

struct Options {
  std::string server = C3D_CLASS_BINARY;
  std::string exercise = std::string(C3D_SOURCE_DIR) + "/recordings/exercises/saddle/exercise.json";
  double drag[3] = {0, 0, 0};  // the point student 0 drags (along z)
  int students = 30;
  double hz = 90;
  double seconds = 60;
};

json http_json(uint16_t port, http::verb verb, const std::string& target, const std::string& token,
               const std::string& body = "") {
  net::io_context ioc;
  beast::tcp_stream s(ioc);
  s.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  http::request<http::string_body> req{verb, target, 11};
  req.set(http::field::host, "127.0.0.1");
  req.set(http::field::authorization, "Bearer " + token);
  req.body() = body;
  req.prepare_payload();
  http::write(s, req);
  beast::flat_buffer buf;
  http::response<http::string_body> res;
  http::read(s, buf, res);
  return json::parse(res.body());
}

double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream fields(s.substr(s.rfind(')') + 2));
  std::string f;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {
    if (i == 14) utime = std::stoull(f);
    if (i == 15) stime = std::stoull(f);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

/// One student: a timer sends its three devices' samples, a read loop counts
/// what the server sends.
class Student : public std::enable_shared_from_this<Student> {
 public:
  Student(net::io_context& ioc, int index, const Options& o)
      : ws_(ioc), timer_(ioc), index_(index), o_(o) {}

  void connect(uint16_t port, const std::string& code) {
    beast::get_lowest_layer(ws_).connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
    ws_.read_message_max(512 * 1024 * 1024);
    ws_.handshake("127.0.0.1", "/ws?code=" + code + "&name=s" + std::to_string(index_));
  }
  void start(std::chrono::steady_clock::time_point t0) {
    t0_ = t0;
    next_ = t0;
    read();
    tick();
  }
  uint64_t sent() const { return sent_; }
  uint64_t received_bytes() const { return received_; }
  bool failed() const { return failed_; }

 private:
  void read() {
    ws_.async_read(buf_, [self = shared_from_this()](beast::error_code ec, std::size_t n) {
      if (ec) {
        if (!self->done_) self->failed_ = true;
        return;
      }
      self->received_ += n;
      self->buf_.consume(n);
      self->read();
    });
  }
  void tick() {
    const double t = std::chrono::duration<double>(next_ - t0_).count();
    if (t >= o_.seconds) {
      done_ = true;
      return;
    }
    const double phase = 0.37 * index_;
    const double w = 2 * M_PI * 0.5;
    // Heads sway, PIPs drift, pens trace circles: every device keeps moving.
    push({{"t", t}, {"sample", {{"device", "hmd"}, {"pos", {0.05 * std::sin(w * t + phase), -0.6, 0.45}},
                               {"rot", {1, 0, 0, 0}}}}});
    push({{"t", t}, {"sample", {{"device", "pip"}, {"pos", {-0.35, -0.2 + 0.02 * std::sin(w * t), 0.1}},
                               {"rot", {1, 0, 0, 0}}}}});
    if (index_ == 0) {
      // Press on the point and drag it up and down.
      const double z = o_.drag[2] + 0.05 * std::sin(w * t);
      push({{"t", t}, {"sample", {{"device", "pen"}, {"pos", {o_.drag[0], o_.drag[1], z}}, {"rot", {1, 0, 0, 0}}, {"buttons", 1}}}});
    } else {
      push({{"t", t}, {"sample", {{"device", "pen"}, {"pos", {0.3 + 0.1 * std::cos(w * t + phase), 0.6, 0.3 + 0.1 * std::sin(w * t + phase)}},
                                 {"rot", {1, 0, 0, 0}}}}});
    }
    next_ += std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / o_.hz));
    timer_.expires_at(next_);
    timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
      if (!ec) self->tick();
    });
  }
  void push(const json& m) {
    out_.push_back(m.dump());
    ++sent_;
    if (out_.size() == 1) write();
  }
  void write() {
    ws_.async_write(net::buffer(out_.front()), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) {
        self->failed_ = true;
        return;
      }
      self->out_.pop_front();
      if (!self->out_.empty()) self->write();
    });
  }

  websocket::stream<beast::tcp_stream> ws_;
  net::steady_timer timer_;
  int index_;
  const Options& o_;
  beast::flat_buffer buf_;
  std::deque<std::string> out_;
  std::chrono::steady_clock::time_point t0_, next_;
  uint64_t sent_ = 0, received_ = 0;
  bool failed_ = false, done_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; i += 2) {
    if (i + 1 >= argc) {
      std::cerr << "usage: c3d_class_load [--server BIN] [--students N] [--hz H] [--seconds S] [--exercise FILE]"
                   " [--drag X,Y,Z]\n";
      return 2;
    }
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--server") o.server = v;
    else if (a == "--students") o.students = std::stoi(v);
    else if (a == "--hz") o.hz = std::stod(v);
    else if (a == "--seconds") o.seconds = std::stod(v);
    else if (a == "--exercise") o.exercise = v;
    else if (a == "--drag" && std::sscanf(v.c_str(), "%lf,%lf,%lf", &o.drag[0], &o.drag[1], &o.drag[2]) == 3) continue;
    else {
      std::cerr << "unknown option " << a << "\n";
      return 2;
    }
  }
  const auto data = std::filesystem::temp_directory_path() / ("c3d-class-load-" + std::to_string(getpid()));
  std::filesystem::create_directories(data);
  int out[2];
  if (pipe(out) != 0) return 1;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out[1], 1);
    close(out[0]);
    execl(o.server.c_str(), o.server.c_str(), "serve", "--data", data.c_str(), "--port", "0", "--exercise",
          o.exercise.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  FILE* f = fdopen(out[0], "r");
  char line[512];
  uint16_t port = 0;
  std::string token;
  std::smatch m;
  const std::regex listening(R"(listening on http://127\.0\.0\.1:(\d+)/\n?)");
  while (fgets(line, sizeof line, f)) {
    std::string s(line);
    if (std::regex_match(s, m, listening)) port = static_cast<uint16_t>(std::stoi(m[1]));
    if (s.rfind("teacher token: ", 0) == 0) {
      token = s.substr(15);
      token.erase(token.find_last_not_of("\n") + 1);
      break;
    }
  }
  if (!port || token.empty()) {
    std::cerr << "the server did not start\n";
    return 1;
  }
  const std::string exercise_id = json::parse(std::ifstream(o.exercise))["exercise"];
  const json room = http_json(port, http::verb::post, "/api/rooms", token,
                              json{{"name", "load"}, {"exercise", exercise_id}}.dump());
  net::io_context ioc;
  std::vector<std::shared_ptr<Student>> students;
  for (int i = 0; i < o.students; ++i) {
    students.push_back(std::make_shared<Student>(ioc, i, o));
    students.back()->connect(port, room["code"]);
  }
  const double cpu0 = cpu_seconds(pid);
  const auto t0 = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
  for (auto& s : students) s->start(t0);
  std::thread runner([&] {
    ioc.run_for(std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::duration<double>(o.seconds + 2.0)));
  });
  runner.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpu_seconds(pid) - cpu0;
  const json stats = http_json(port, http::verb::get, "/api/stats", token);
  const json rooms = http_json(port, http::verb::get, "/api/rooms", token);
  uint64_t sent = 0, failed = 0;
  double min_rate = 1e300, max_rate = 0, sum_rate = 0;
  for (const auto& s : students) {
    sent += s->sent();
    failed += s->failed();
    const double rate = static_cast<double>(s->received_bytes()) / o.seconds;
    min_rate = std::min(min_rate, rate);
    max_rate = std::max(max_rate, rate);
    sum_rate += rate;
  }
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  std::filesystem::remove_all(data);
  const uint64_t journaled = rooms[0]["samples"].get<uint64_t>();
  const json report{
      {"exercise", exercise_id},
      {"students", o.students},
      {"hz", o.hz},
      {"seconds", o.seconds},
      {"samples_sent", sent},
      {"samples_journaled", journaled},
      {"samples_lost", static_cast<int64_t>(sent) - static_cast<int64_t>(journaled)},
      {"clients_failed", failed},
      {"commands", rooms[0]["commands"]},
      {"server_cpu_percent_of_one_core", 100.0 * cpu / wall},
      {"update_latency_us", stats["latency_us"]},
      {"mesh_latency_us", stats["mesh_latency_us"]},
      {"bytes_per_second_per_client", {{"min", min_rate}, {"mean", sum_rate / o.students}, {"max", max_rate}}},
      {"server_exit", WIFEXITED(status) ? WEXITSTATUS(status) : -1}};
  std::cout << report.dump(2) << "\n";
  return sent == journaled && failed == 0 ? 0 : 1;
}
