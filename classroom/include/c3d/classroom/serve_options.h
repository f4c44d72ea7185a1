#pragma once
// What `c3d-class serve` is started with (shared/spec/classroom.md "Command
// line"; docs/classroom.md for what the project adds).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace c3d::classroom {

struct Limits {
  std::size_t max_message_bytes = 64 * 1024;   // a larger WebSocket message closes the connection
  double messages_per_second = 2000;           // sustained rate before a connection is a flood
  double message_burst = 4000;                 // messages a connection may send at once
  std::size_t max_connections = 512;           // open sockets of all kinds
  std::size_t max_users_per_room = 64;
  std::size_t max_rooms = 1024;
  std::size_t max_request_bytes = 64 * 1024;   // an HTTP request's body
  int failed_joins_per_minute = 20;            // per client address, then 429
  std::size_t max_queued_bytes = 32 * 1024 * 1024;  // unsent bytes to one client, then it is closed
};

struct ServeOptions {
  std::string data_dir;
  std::string host = "127.0.0.1";
  uint16_t port = 0;
  std::vector<std::string> exercises;     // exercise files offered to rooms
  std::vector<std::string> journals;      // recorded journals offered for replay
  std::optional<std::string> tls_cert, tls_key;
  std::optional<std::string> teacher_token;  // generated when not given
  std::string web_root;                      // the pages; empty: the built client
  int threads = 2;                           // I/O threads
  Limits limits;
};

}  // namespace c3d::classroom
