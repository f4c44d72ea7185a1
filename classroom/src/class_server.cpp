#include "c3d/classroom/class_server.h"

#include <csignal>
#include <filesystem>
#include <iostream>

#include "c3d/classroom/class_error.h"
#include "c3d/classroom/secrets.h"
#include "c3d/classroom/web_root.h"
#include "room_sessions.h"
#include "server_state.h"

namespace c3d::classroom {

namespace detail {

namespace {

void shutdown_stream(beast::tcp_stream& s) {
  beast::error_code ec;
  s.socket().shutdown(tcp::socket::shutdown_send, ec);
}
void shutdown_stream(beast::ssl_stream<beast::tcp_stream>& s) {
  s.async_shutdown([](beast::error_code) {});
}

std::string header_value(const Request& req, http::field f) {
  const auto it = req.find(f);
  return it == req.end() ? std::string() : std::string(it->value());
}

/// A browser's page must come from this server: its Origin names our host.
/// Clients that send no Origin are not browsers, and could claim any.
bool origin_allowed(const ServerState& s, const Request& req) {
  const std::string origin = header_value(req, http::field::origin);
  if (origin.empty()) return true;
  const std::string host = header_value(req, http::field::host);
  return origin == (s.tls ? "https://" : "http://") + host;
}

template <class Stream>
class HttpSession : public std::enable_shared_from_this<HttpSession<Stream>> {
 public:
  HttpSession(Stream&& stream, ServerState& state, std::string peer)
      : stream_(std::move(stream)), state_(state), peer_(std::move(peer)) {}

  void run() { do_read(); }

 private:
  void do_read() {
    parser_.emplace();
    parser_->body_limit(state_.options.limits.max_request_bytes);
    parser_->header_limit(16 * 1024);
    beast::get_lowest_layer(stream_).expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&HttpSession::on_read, this->shared_from_this()));
  }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec == http::error::end_of_stream) return shutdown_stream(stream_);
    if (ec) {
      if (ec == http::error::body_limit || ec == http::error::header_limit) {
        Request r;
        r.version(11);
        send(text_response(r, http::status::payload_too_large, "the request is too large\n"));
      }
      return;
    }
    Request req = parser_->release();
    if (websocket::is_upgrade(req)) return upgrade(std::move(req));
    const std::string_view target(req.target().data(), req.target().size());
    if (target.rfind("/api/", 0) == 0 || target == "/api") send(handle_api(state_, req));
    else send(handle_static(state_, req));
  }

  void refuse(const Request& req, http::status status, const std::string& why) {
    Response res = text_response(req, status, why + "\n");
    res.keep_alive(false);
    send(std::move(res));
  }

  void upgrade(Request req) {
    const std::string target(req.target());
    const std::string path = target.substr(0, target.find('?'));
    if (!origin_allowed(state_, req)) {
      ++state_.refused.bad_origins;
      return refuse(req, http::status::forbidden, "this page's origin may not connect");
    }
    beast::get_lowest_layer(stream_).expires_never();
    if (path == "/ws") return upgrade_student(std::move(req), target);
    if (path == "/ws/teacher") return upgrade_teacher(std::move(req), target);
    ++state_.refused.not_found;
    refuse(req, http::status::not_found, "no WebSocket at " + path);
  }

  void upgrade_student(Request req, const std::string& target) {
    if (state_.throttle.blocked(peer_)) {
      ++state_.refused.bad_joins;
      return refuse(req, http::status::too_many_requests, "too many failed joins: wait a minute");
    }
    const auto code = query_parameter(target, "code");
    const auto name = query_parameter(target, "name");
    std::shared_ptr<Room> room;
    try {
      if (code && name) room = state_.classroom->room_for_join(*code, *name);
    } catch (const Error& e) {
      return refuse(req, http::status::bad_request, e.what());
    }
    if (!room) {
      state_.throttle.failed(peer_);
      ++state_.refused.bad_joins;
      return refuse(req, http::status::forbidden, "no room has this join code");
    }
    std::make_shared<StudentSession<Stream>>(std::move(stream_), state_, std::move(room), *name)->accept(std::move(req));
  }

  void upgrade_teacher(Request req, const std::string& target) {
    const auto token = query_parameter(target, "token");
    if (!token || !same_secret(*token, state_.token)) {
      ++state_.refused.unauthorized;
      return refuse(req, http::status::unauthorized, "the teacher's token is needed");
    }
    if (const auto watch = query_parameter(target, "watch")) {
      auto room = state_.classroom->find(*watch);
      if (!room) return refuse(req, http::status::not_found, "no room \"" + *watch + "\"");
      std::make_shared<WatchSession<Stream>>(std::move(stream_), state_, std::move(room))->accept(std::move(req));
      return;
    }
    if (const auto replay = query_parameter(target, "replay")) {
      const auto path = state_.classroom->journal_path(*replay);
      if (!path) return refuse(req, http::status::not_found, "no journal \"" + *replay + "\"");
      std::make_shared<ReplaySession<Stream>>(std::move(stream_), state_, *replay, *path)->accept(std::move(req));
      return;
    }
    refuse(req, http::status::bad_request, "watch=ROOM or replay=NAME");
  }

  void send(Response res) {
    auto sp = std::make_shared<Response>(std::move(res));
    http::async_write(stream_, *sp, [self = this->shared_from_this(), sp](beast::error_code ec, std::size_t) {
      if (ec) return;
      if (sp->need_eof()) return shutdown_stream(self->stream_);
      self->do_read();
    });
  }

  Stream stream_;
  ServerState& state_;
  std::string peer_;
  ConnectionSlot slot_{state_};
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

class Listener : public std::enable_shared_from_this<Listener> {
 public:
  Listener(ServerState& s, tcp::endpoint endpoint) : state_(s), acceptor_(net::make_strand(s.ioc)) {
    beast::error_code ec;
    acceptor_.open(endpoint.protocol(), ec);
    if (!ec) acceptor_.set_option(net::socket_base::reuse_address(true), ec);
    if (!ec) acceptor_.bind(endpoint, ec);
    if (!ec) acceptor_.listen(net::socket_base::max_listen_connections, ec);
    if (ec)
      throw ClassError("cannot listen on " + endpoint.address().to_string() + ":" + std::to_string(endpoint.port()) +
                       ": " + ec.message());
  }
  uint16_t port() const { return acceptor_.local_endpoint().port(); }
  void start() { accept(); }
  void stop() {
    net::post(acceptor_.get_executor(), [self = shared_from_this()] {
      beast::error_code ec;
      self->acceptor_.close(ec);
    });
  }

 private:
  void accept() {
    acceptor_.async_accept(net::make_strand(state_.ioc), beast::bind_front_handler(&Listener::on_accept, shared_from_this()));
  }
  void on_accept(beast::error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted) return;
    if (!ec) {
      if (state_.connections.load() >= state_.options.limits.max_connections) {
        ++state_.refused.too_many_connections;
        beast::error_code ignored;
        socket.close(ignored);
      } else {
        serve(std::move(socket));
      }
    }
    if (acceptor_.is_open()) accept();
  }
  void serve(tcp::socket socket) {
    beast::error_code ec;
    const auto remote = socket.remote_endpoint(ec);
    const std::string peer = ec ? std::string("?") : remote.address().to_string();
    if (!state_.tls) {
      std::make_shared<HttpSession<beast::tcp_stream>>(beast::tcp_stream(std::move(socket)), state_, peer)->run();
      return;
    }
    auto stream = std::make_shared<beast::ssl_stream<beast::tcp_stream>>(std::move(socket), *state_.tls);
    beast::get_lowest_layer(*stream).expires_after(std::chrono::seconds(10));
    stream->async_handshake(ssl::stream_base::server, [this, self = shared_from_this(), stream, peer](beast::error_code e) {
      if (e) return;
      std::make_shared<HttpSession<beast::ssl_stream<beast::tcp_stream>>>(std::move(*stream), state_, peer)->run();
    });
  }

  ServerState& state_;
  tcp::acceptor acceptor_;
};

}  // namespace

}  // namespace detail

struct ClassServer::Impl {
  detail::ServerState state;
  std::shared_ptr<detail::Listener> listener;
  std::once_flag stopped;
  explicit Impl(ServeOptions o) : state(std::move(o)) {}
};

ClassServer::ClassServer(ServeOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {
  namespace net = detail::net;
  auto& s = impl_->state;
  s.token = s.options.teacher_token.value_or(make_token());
  if (s.token.size() < 8) throw ClassError("--teacher-token: at least 8 characters");
  s.web_root = s.options.web_root.empty() ? std::string(C3D_WEB_ROOT) : s.options.web_root;
  if (!std::filesystem::is_directory(s.web_root))
    std::cerr << "c3d-class: the pages' directory " << s.web_root
              << " does not exist (build the client: scripts/setup.sh); only the API is served\n";
  if (s.options.tls_cert || s.options.tls_key) {
    if (!s.options.tls_cert || !s.options.tls_key) throw ClassError("--tls-cert and --tls-key go together");
    s.tls.emplace(detail::ssl::context::tls_server);
    boost::system::error_code ec;
    s.tls->use_certificate_chain_file(*s.options.tls_cert, ec);
    if (ec) throw ClassError(*s.options.tls_cert + ": not a readable PEM certificate: " + ec.message());
    s.tls->use_private_key_file(*s.options.tls_key, detail::ssl::context::pem, ec);
    if (ec) throw ClassError(*s.options.tls_key + ": not a readable PEM key for it: " + ec.message());
  }
  s.classroom = std::make_unique<Classroom>(
      s.options, [this](const std::shared_ptr<Room>& room, std::chrono::steady_clock::duration delay) {
        auto& ioc = impl_->state.ioc;
        if (delay <= std::chrono::steady_clock::duration::zero()) {
          net::post(ioc, [room] { room->flush(); });
          return;
        }
        auto timer = std::make_shared<net::steady_timer>(ioc, delay);
        timer->async_wait([room, timer](const boost::system::error_code& ec) {
          if (!ec) room->flush();
        });
      });
  boost::system::error_code ec;
  const auto address = net::ip::make_address(s.options.host, ec);
  if (ec) throw ClassError("--host " + s.options.host + ": not an IP address");
  impl_->listener = std::make_shared<detail::Listener>(s, detail::tcp::endpoint(address, s.options.port));
}

ClassServer::~ClassServer() {
  stop();
}

uint16_t ClassServer::port() const { return impl_->listener->port(); }

std::string ClassServer::url() const {
  const auto& s = impl_->state;
  return std::string(s.tls ? "https://" : "http://") + s.options.host + ":" + std::to_string(port()) + "/";
}

const std::string& ClassServer::token() const { return impl_->state.token; }
Classroom& ClassServer::classroom() { return *impl_->state.classroom; }

void ClassServer::run() {
  namespace net = detail::net;
  auto& s = impl_->state;
  net::signal_set signals(s.ioc, SIGINT, SIGTERM);
  signals.async_wait([this](const boost::system::error_code& ec, int) {
    if (!ec) stop();
  });
  impl_->listener->start();
  std::vector<std::thread> threads;
  for (int i = 1; i < s.options.threads; ++i) threads.emplace_back([&s] { s.ioc.run(); });
  s.ioc.run();
  for (auto& t : threads) t.join();
}

void ClassServer::stop() {
  std::call_once(impl_->stopped, [this] {
    auto& s = impl_->state;
    impl_->listener->stop();
    // Journals first: a message that comes after is refused by its closed room.
    s.classroom->close();
    s.ioc.stop();
  });
}

}  // namespace c3d::classroom
