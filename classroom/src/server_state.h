#pragma once
// Internal: what every connection of the server shares, and the Beast and
// Asio names the server's files use.
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <boost/asio.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/beast.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>

#include "c3d/classroom/classroom.h"
#include "c3d/classroom/serve_options.h"

namespace c3d::classroom::detail {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
namespace ssl = net::ssl;
using tcp = net::ip::tcp;
using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

/// Failed joins per client address in the last minute; blocked past the limit.
class JoinThrottle {
 public:
  explicit JoinThrottle(int per_minute) : per_minute_(per_minute) {}
  bool blocked(const std::string& address);
  void failed(const std::string& address);

 private:
  struct Window {
    std::chrono::steady_clock::time_point start;
    int failures = 0;
  };
  int per_minute_;
  std::mutex mu_;
  std::map<std::string, Window> windows_;
};

/// Counts what the server refused (the teacher's /api/stats, the tests).
struct RefusalCounters {
  std::atomic<uint64_t> unauthorized{0}, bad_joins{0}, bad_origins{0}, rejected_messages{0}, floods{0},
      oversized{0}, too_many_connections{0}, slow_clients{0}, not_found{0};
};

struct ServerState {
  ServeOptions options;
  std::string token;
  std::string web_root;
  std::optional<ssl::context> tls;
  std::unique_ptr<Classroom> classroom;
  std::atomic<std::size_t> connections{0};
  JoinThrottle throttle;
  RefusalCounters refused;
  // Last, so it is destroyed first: the connections its pending handlers
  // hold go while everything they refer to is still there.
  net::io_context ioc;
  explicit ServerState(ServeOptions o)
      : options(std::move(o)), throttle(options.limits.failed_joins_per_minute), ioc(options.threads) {}
};

/// Holds one of the server's connection slots while a connection lives.
class ConnectionSlot {
 public:
  explicit ConnectionSlot(ServerState& s) : s_(&s) { ++s_->connections; }
  ~ConnectionSlot() { --s_->connections; }
  ConnectionSlot(const ConnectionSlot&) = delete;
  ConnectionSlot& operator=(const ConnectionSlot&) = delete;

 private:
  ServerState* s_;
};

/// A plain response with a text body.
Response text_response(const Request& req, http::status status, std::string body,
                       const char* content_type = "text/plain; charset=utf-8");

/// The teacher's API (/api/...): a response for every request.
Response handle_api(ServerState& s, const Request& req);

/// A page's file, or 404.
Response handle_static(ServerState& s, const Request& req);

}  // namespace c3d::classroom::detail
