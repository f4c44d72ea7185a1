// `c3d-class serve`: the classroom server (docs/classroom.md). Argument
// parsing and exit codes only.
#include <iostream>

#include <CLI/CLI.hpp>

#include "c3d/classroom/class_server.h"

int main(int argc, char** argv) {
  CLI::App app{"c3d-class: the classroom server (docs/classroom.md)"};
  app.require_subcommand(1);
  c3d::classroom::ServeOptions o;
  std::string cert, key, token;
  int port = 0;
  auto* serve = app.add_subcommand("serve", "serve the class: pages, the teacher's API, the students' WebSocket");
  serve->add_option("--data", o.data_dir, "the data directory: class key, rooms, journals")->required();
  serve->add_option("--host", o.host, "the address to listen on (0.0.0.0: every interface)");
  serve->add_option("--port", port, "the port (0: a free one)")->check(CLI::Range(0, 65535));
  serve->add_option("--exercise", o.exercises, "an exercise file rooms may use (repeatable)")->check(CLI::ExistingFile);
  serve->add_option("--journal", o.journals, "a recorded journal the teacher may replay (repeatable)")->check(CLI::ExistingFile);
  serve->add_option("--tls-cert", cert, "PEM certificate (HTTPS, needed by WebXR off localhost)");
  serve->add_option("--tls-key", key, "PEM private key of the certificate");
  serve->add_option("--teacher-token", token, "the teacher's token (generated when not given)");
  serve->add_option("--web-root", o.web_root, "serve the pages from this directory");
  serve->add_option("--threads", o.threads, "I/O threads")->check(CLI::Range(1, 64));
  CLI11_PARSE(app, argc, argv);
  o.port = static_cast<uint16_t>(port);
  if (!cert.empty()) o.tls_cert = cert;
  if (!key.empty()) o.tls_key = key;
  if (!token.empty()) o.teacher_token = token;
  try {
    c3d::classroom::ClassServer server(o);
    if (server.classroom().key_created())
      std::cerr << "c3d-class: made the class key " << server.classroom().key_path()
                << " (it signs every journal: keep a copy somewhere safe)\n";
    std::cout << "listening on " << server.url() << "\n"
              << "teacher token: " << server.token() << std::endl;
    server.run();
  } catch (const std::exception& e) {
    std::cerr << "c3d-class: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
