#pragma once
// `c3d-class serve` (shared/spec/classroom.md): HTTP and WebSocket on
// Boost.Beast, TLS through OpenSSL when a certificate is given. It serves the
// pages from the web root, the teacher's API (every /api/ call needs the
// teacher token), the students' WebSocket /ws (a join code and a name) and
// the teacher's /ws/teacher (watch a room live, or replay a journal). Every
// room is a Room of the Classroom; the server only moves bytes and refuses
// what must be refused (wrong codes, tokens and origins, floods, oversized
// messages, too many connections).
#include <cstdint>
#include <memory>
#include <string>

#include "c3d/classroom/classroom.h"
#include "c3d/classroom/serve_options.h"

namespace c3d::classroom {

class ClassServer {
 public:
  /// Opens the data directory and binds the port (0: a free one). Throws
  /// ClassError for what stops it from starting, with a sentence.
  explicit ClassServer(ServeOptions options);
  ~ClassServer();
  ClassServer(const ClassServer&) = delete;
  ClassServer& operator=(const ClassServer&) = delete;

  uint16_t port() const;
  /// "http://HOST:PORT/" (https with TLS).
  std::string url() const;
  const std::string& token() const;
  Classroom& classroom();

  /// Serves until stop() or SIGINT/SIGTERM; then every journal is closed.
  void run();
  /// Thread-safe: closes the journals and ends run().
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace c3d::classroom
