// `c3d-class serve`: the classroom server (docs/classroom.md). Argument
// parsing and exit codes only.
#include <iostream>
#include <memory>
#include <string>

#include "c3d/classroom/class_server.h"
#include "c3d/core/tools/subcommand_runner.h"

namespace {

struct ServeArgs {
  c3d::classroom::ServeOptions options;
  std::string cert, key, token;
  int port = 0;
};

int serve(ServeArgs& a) {
  c3d::classroom::ServeOptions o = a.options;
  o.port = static_cast<uint16_t>(a.port);
  if (!a.cert.empty()) o.tls_cert = a.cert;
  if (!a.key.empty()) o.tls_key = a.key;
  if (!a.token.empty()) o.teacher_token = a.token;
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

c3d::tools::Runner add_serve_command(CLI::App& app) {
  auto a = std::make_shared<ServeArgs>();
  c3d::classroom::ServeOptions& o = a->options;
  auto* serve_cmd = app.add_subcommand("serve", "serve the class: pages, the teacher's API, the students' WebSocket");
  serve_cmd->add_option("--data", o.data_dir, "the data directory: class key, rooms, journals")->required();
  serve_cmd->add_option("--host", o.host, "the address to listen on (0.0.0.0: every interface)");
  serve_cmd->add_option("--port", a->port, "the port (0: a free one)")->check(CLI::Range(0, 65535));
  serve_cmd->add_option("--exercise", o.exercises, "an exercise file rooms may use (repeatable)")
      ->check(CLI::ExistingFile);
  serve_cmd->add_option("--journal", o.journals, "a recorded journal the teacher may replay (repeatable)")
      ->check(CLI::ExistingFile);
  serve_cmd->add_option("--tls-cert", a->cert, "PEM certificate (HTTPS, needed by WebXR off localhost)");
  serve_cmd->add_option("--tls-key", a->key, "PEM private key of the certificate");
  serve_cmd->add_option("--teacher-token", a->token, "the teacher's token (generated when not given)");
  serve_cmd->add_option("--web-root", o.web_root, "serve the pages from this directory");
  serve_cmd->add_option("--threads", o.threads, "I/O threads")->check(CLI::Range(1, 64));
  return [a] { return serve(*a); };
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"c3d-class: the classroom server (docs/classroom.md)"};
  return c3d::tools::run_subcommands(app, argc, argv, {add_serve_command});
}
