#pragma once
// A real ClassServer on loopback (port 0, a fresh data directory) in a
// thread, and a small Beast client for HTTP requests and WebSockets.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include <boost/asio.hpp>
#include <boost/beast.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

#include "c3d/classroom/class_server.h"
#include "test_helpers.h"

namespace c3d::classroom::test {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

inline std::string two_cylinders_exercise() {
  return std::string(C3D_SOURCE_DIR) + "/recordings/exercises/two-cylinders/exercise.json";
}

class RunningServer {
 public:
  explicit RunningServer(const std::filesystem::path& data, ServeOptions o = {}) {
    o.data_dir = data.string();
    o.host = "127.0.0.1";
    o.port = 0;
    if (o.web_root.empty()) o.web_root = web_.path().string();
    if (o.exercises.empty()) o.exercises = {two_cylinders_exercise()};
    std::ofstream(web_.path() / "index.html") << "<!doctype html><title>c3d</title>student page\n";
    std::ofstream(web_.path() / "teacher.html") << "<!doctype html><title>c3d</title>teacher page\n";
    server_ = std::make_unique<ClassServer>(o);
    thread_ = std::thread([this] { server_->run(); });
  }
  ~RunningServer() { stop(); }
  void stop() {
    if (!server_) return;
    server_->stop();
    thread_.join();
    server_.reset();
  }
  uint16_t port() const { return server_->port(); }
  const std::string& token() const { return server_->token(); }
  ClassServer& server() { return *server_; }
  const std::filesystem::path& web_root() const { return web_.path(); }

 private:
  c3d::test::TempDir web_;
  std::unique_ptr<ClassServer> server_;
  std::thread thread_;
};

struct HttpReply {
  int status = 0;
  std::string body;
  nlohmann::json json() const { return nlohmann::json::parse(body); }
};

inline HttpReply http_request(uint16_t port, http::verb verb, const std::string& target, const std::string& token = "",
                              const std::string& body = "") {
  net::io_context ioc;
  beast::tcp_stream stream(ioc);
  stream.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  http::request<http::string_body> req{verb, target, 11};
  req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  if (!token.empty()) req.set(http::field::authorization, "Bearer " + token);
  if (!body.empty()) {
    req.set(http::field::content_type, "application/json");
    req.body() = body;
  }
  req.prepare_payload();
  http::write(stream, req);
  beast::flat_buffer buf;
  http::response_parser<http::string_body> parser;
  parser.body_limit(256 * 1024 * 1024);
  http::read(stream, buf, parser);
  beast::error_code ec;
  stream.socket().shutdown(tcp::socket::shutdown_both, ec);
  return {static_cast<int>(parser.get().result_int()), parser.get().body()};
}

/// POST /api/rooms; returns {room, code}.
inline nlohmann::json make_room(const RunningServer& s, const std::string& name, const std::string& exercise = "",
                                bool per_student = false) {
  nlohmann::json body{{"name", name}, {"per_student", per_student}};
  if (!exercise.empty()) body["exercise"] = exercise;
  const auto r = http_request(s.port(), http::verb::post, "/api/rooms", s.token(), body.dump());
  EXPECT_EQ(r.status, 200) << r.body;
  return r.json();
}

/// A synchronous WebSocket client.
class WsClient {
 public:
  /// Connects and upgrades; `status` receives the HTTP status of a refused upgrade.
  WsClient(uint16_t port, const std::string& target, const std::string& origin = "")
      : ws_(ioc_) {
    auto& sock = beast::get_lowest_layer(ws_);
    sock.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
    ws_.set_option(websocket::stream_base::decorator([origin](websocket::request_type& req) {
      if (!origin.empty()) req.set(http::field::origin, origin);
    }));
    ws_.read_message_max(256 * 1024 * 1024);
    websocket::response_type res;
    beast::error_code ec;
    ws_.handshake(res, "127.0.0.1:" + std::to_string(port), target, ec);
    status_ = static_cast<int>(res.result_int());
    open_ = !ec;
  }
  bool open() const { return open_; }
  int status() const { return status_; }
  void send(const std::string& text) { ws_.write(net::buffer(text)); }
  void send_json(const nlohmann::json& j) { send(j.dump()); }
  void send_binary(const std::string& bytes) {
    ws_.binary(true);
    ws_.write(net::buffer(bytes));
    ws_.binary(false);
  }
  /// The next message; text messages parsed (binary ones as {"binary": size}).
  /// nullopt when the connection closed (close_code() then says how).
  std::optional<nlohmann::json> read() {
    beast::flat_buffer buf;
    beast::error_code ec;
    ws_.read(buf, ec);
    if (ec) {
      open_ = false;
      return std::nullopt;
    }
    if (ws_.got_binary()) return nlohmann::json{{"binary", buf.size()}};
    return nlohmann::json::parse(beast::buffers_to_string(buf.data()));
  }
  /// Reads until a message satisfies `pred` (at most `limit` messages).
  std::optional<nlohmann::json> read_until(const std::function<bool(const nlohmann::json&)>& pred, int limit = 100000) {
    for (int i = 0; i < limit; ++i) {
      auto m = read();
      if (!m) return std::nullopt;
      if (pred(*m)) return m;
    }
    return std::nullopt;
  }
  int close_code() const { return static_cast<int>(ws_.reason().code); }
  std::string close_reason() const { const auto& r = ws_.reason().reason;
    return std::string(r.data(), r.size()); }
  void close() {
    beast::error_code ec;
    ws_.close(websocket::close_code::normal, ec);
  }

 private:
  net::io_context ioc_;
  websocket::stream<beast::tcp_stream> ws_;
  int status_ = 0;
  bool open_ = false;
};

inline std::string ws_target(const std::string& code, const std::string& name) {
  return "/ws?code=" + code + "&name=" + name;
}

}  // namespace c3d::classroom::test
