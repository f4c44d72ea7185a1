// The server over TLS (what a headset on the classroom network needs for
// WebXR): a self-signed certificate made by the openssl tool, the API and the
// students' WebSocket through it, and a plain-HTTP client refused.
#include <gtest/gtest.h>

#include <cstdlib>

#include <boost/asio/ssl.hpp>
#include <boost/beast/ssl.hpp>

#include "server_test_support.h"

namespace c3d::classroom::test {
namespace {

namespace ssl = net::ssl;

TEST(ClassroomTls, TheApiAndTheWebSocketWorkOverTls) {
  c3d::test::TempDir data, certs;
  const std::string cert = (certs.path() / "cert.pem").string(), key = (certs.path() / "key.pem").string();
  const std::string cmd = "openssl req -x509 -newkey rsa:2048 -nodes -days 2 -keyout '" + key + "' -out '" + cert +
                          "' -subj /CN=127.0.0.1 -addext subjectAltName=IP:127.0.0.1 >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "the openssl tool is needed (scripts/setup.sh installs it)";
  ServeOptions o;
  o.tls_cert = cert;
  o.tls_key = key;
  RunningServer s(data.path(), o);
  EXPECT_EQ(s.server().url(), "https://127.0.0.1:" + std::to_string(s.port()) + "/");

  net::io_context ioc;
  ssl::context ctx(ssl::context::tls_client);
  ctx.load_verify_file(cert);
  ctx.set_verify_mode(ssl::verify_peer);
  auto https = [&](http::verb verb, const std::string& target, const std::string& body) {
    beast::ssl_stream<beast::tcp_stream> stream(ioc, ctx);
    beast::get_lowest_layer(stream).connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), s.port()));
    stream.handshake(ssl::stream_base::client);
    http::request<http::string_body> req{verb, target, 11};
    req.set(http::field::host, "127.0.0.1");
    req.set(http::field::authorization, "Bearer " + s.token());
    req.body() = body;
    req.prepare_payload();
    http::write(stream, req);
    beast::flat_buffer buf;
    http::response<http::string_body> res;
    http::read(stream, buf, res);
    return res;
  };
  const auto created = https(http::verb::post, "/api/rooms", R"({"name":"tls"})");
  ASSERT_EQ(created.result_int(), 200u) << created.body();
  const std::string code = nlohmann::json::parse(created.body())["code"];

  websocket::stream<beast::ssl_stream<beast::tcp_stream>> ws(ioc, ctx);
  beast::get_lowest_layer(ws).connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), s.port()));
  ws.next_layer().handshake(ssl::stream_base::client);
  ws.handshake("127.0.0.1:" + std::to_string(s.port()), ws_target(code, "ann"));
  beast::flat_buffer buf;
  ws.read(buf);
  const auto welcome = nlohmann::json::parse(beast::buffers_to_string(buf.data()));
  EXPECT_EQ(welcome["type"], "welcome");
  EXPECT_EQ(welcome["user"], 0);

  // Plain HTTP to the TLS port gets no answer but a closed connection.
  EXPECT_ANY_THROW(http_request(s.port(), http::verb::get, "/api/rooms", s.token()));
}

}  // namespace
}  // namespace c3d::classroom::test
