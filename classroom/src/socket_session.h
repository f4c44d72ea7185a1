#pragma once
// Internal: one WebSocket connection (plain or TLS), the RoomClient of a
// room. Writes are queued on the connection's strand, so a room may send
// from any thread without waiting; a client that does not read (its queue
// over max_queued_bytes) is closed rather than allowed to grow the server's
// memory. Reads are bounded (max_message_bytes: a larger message closes the
// connection with code 1009) and rate-limited (a token bucket: a flood closes
// it with 1008).
#include <deque>
#include <memory>
#include <string>

#include "c3d/classroom/room.h"
#include "server_state.h"

namespace c3d::classroom::detail {

template <class Stream>
class SocketSession : public RoomClient, public std::enable_shared_from_this<SocketSession<Stream>> {
 public:
  SocketSession(Stream&& stream, ServerState& state)
      : ws_(std::move(stream)), state_(state), slot_(state), tokens_(state.options.limits.message_burst),
        last_refill_(std::chrono::steady_clock::now()) {}

  void accept(Request req) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(state_.options.limits.max_message_bytes);
    ws_.async_accept(req, beast::bind_front_handler(&SocketSession::on_accept, this->shared_from_this()));
  }

  void send_text(std::string text) override { queue(std::move(text), false); }
  void send_binary(std::string bytes) override { queue(std::move(bytes), true); }

  /// Closes with a WebSocket close code and a reason, after what is queued.
  void close_with(websocket::close_code code, std::string reason) {
    net::post(ws_.get_executor(), [self = this->shared_from_this(), code, reason = std::move(reason)] {
      if (self->closing_) return;
      self->closing_ = true;
      self->close_reason_ = websocket::close_reason(code, reason);
      if (!self->writing_) self->do_close();
    });
  }

 protected:
  virtual void on_open() = 0;
  virtual void on_text(std::string text, std::chrono::steady_clock::time_point arrived) = 0;
  virtual void on_closed() = 0;
  ServerState& state() { return state_; }
  auto executor() { return ws_.get_executor(); }

 private:
  void on_accept(beast::error_code ec) {
    if (ec) return;
    open_ = true;
    on_open();
    do_read();
  }

  void do_read() {
    ws_.async_read(buffer_, beast::bind_front_handler(&SocketSession::on_read, this->shared_from_this()));
  }

  bool take_token() {
    const auto now = std::chrono::steady_clock::now();
    const double rate = state_.options.limits.messages_per_second;
    tokens_ = std::min(state_.options.limits.message_burst,
                       tokens_ + rate * std::chrono::duration<double>(now - last_refill_).count());
    last_refill_ = now;
    if (tokens_ < 1) return false;
    tokens_ -= 1;
    return true;
  }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec) {
      if (ec == websocket::error::message_too_big) ++state_.refused.oversized;
      finish();
      return;
    }
    const auto arrived = std::chrono::steady_clock::now();
    if (!take_token()) {
      ++state_.refused.floods;
      close_with(websocket::close_code::policy_error, "flood: more messages than the server takes");
      return;
    }
    if (ws_.got_binary()) {
      buffer_.consume(buffer_.size());
      ++state_.refused.rejected_messages;
      send_text(R"({"error":"binary messages are not taken: send JSON text"})");
    } else {
      std::string text = beast::buffers_to_string(buffer_.data());
      buffer_.consume(buffer_.size());
      on_text(std::move(text), arrived);
    }
    if (!closing_) do_read();
  }

  void queue(std::string message, bool binary) {
    const std::size_t n = message.size();
    if (queued_bytes_.fetch_add(n) + n > state_.options.limits.max_queued_bytes) {
      queued_bytes_.fetch_sub(n);
      if (!slow_.exchange(true)) {
        ++state_.refused.slow_clients;
        close_with(websocket::close_code::try_again_later, "the client does not read what it is sent");
      }
      return;
    }
    net::post(ws_.get_executor(), [self = this->shared_from_this(), m = std::move(message), binary]() mutable {
      if (self->closing_ || self->finished_) {
        self->queued_bytes_.fetch_sub(m.size());
        return;
      }
      self->out_.emplace_back(std::move(m), binary);
      if (!self->writing_ && self->open_) self->write_next();
    });
  }

  void write_next() {
    writing_ = true;
    ws_.binary(out_.front().second);
    ws_.async_write(net::buffer(out_.front().first),
                    beast::bind_front_handler(&SocketSession::on_write, this->shared_from_this()));
  }

  void on_write(beast::error_code ec, std::size_t) {
    queued_bytes_.fetch_sub(out_.front().first.size());
    out_.pop_front();
    writing_ = false;
    if (ec) {
      finish();
      return;
    }
    if (!out_.empty()) write_next();
    else if (closing_) do_close();
  }

  void do_close() {
    if (close_sent_ || !open_) return;
    close_sent_ = true;
    ws_.async_close(close_reason_, [self = this->shared_from_this()](beast::error_code) { self->finish(); });
  }

  /// Once: the room learns the connection is gone.
  void finish() {
    if (finished_) return;
    finished_ = true;
    if (open_) on_closed();
  }

  websocket::stream<Stream> ws_;
  ServerState& state_;
  ConnectionSlot slot_;
  beast::flat_buffer buffer_;
  std::deque<std::pair<std::string, bool>> out_;
  std::atomic<std::size_t> queued_bytes_{0};
  std::atomic<bool> slow_{false};
  bool writing_ = false, closing_ = false, close_sent_ = false, open_ = false, finished_ = false;
  websocket::close_reason close_reason_;
  double tokens_;
  std::chrono::steady_clock::time_point last_refill_;
};

}  // namespace c3d::classroom::detail
