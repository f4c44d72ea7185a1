#pragma once
// Internal: the three kinds of WebSocket connection. A student's joins a
// room and feeds it messages; a teacher's watch receives a room's updates; a
// teacher's replay shows a journal at the moment the timeline asks for.
#include <optional>

#include "c3d/classroom/class_error.h"
#include "c3d/classroom/client_message.h"
#include "c3d/classroom/replay_view.h"
#include "socket_session.h"

namespace c3d::classroom::detail {

template <class Stream>
class StudentSession final : public SocketSession<Stream> {
 public:
  StudentSession(Stream&& s, ServerState& state, std::shared_ptr<Room> room, std::string name)
      : SocketSession<Stream>(std::move(s), state), room_(std::move(room)), name_(std::move(name)) {}

 private:
  void on_open() override {
    try {
      user_ = room_->join(name_, this->shared_from_this());
    } catch (const Error& e) {
      this->close_with(websocket::close_code::try_again_later, e.what());
    }
  }
  void on_text(std::string text, std::chrono::steady_clock::time_point arrived) override {
    if (!user_) return;
    try {
      room_->handle(*user_, clock_, parse_client_message(text), *this, arrived);
    } catch (const ClassError& e) {
      ++this->state().refused.rejected_messages;
      this->send_text(nlohmann::ordered_json{{"error", e.what()}}.dump());
    }
  }
  void on_closed() override { room_->leave(this, user_, clock_); }

  std::shared_ptr<Room> room_;
  std::string name_;
  std::optional<int64_t> user_;
  ConnectionClock clock_;
};

template <class Stream>
class WatchSession final : public SocketSession<Stream> {
 public:
  WatchSession(Stream&& s, ServerState& state, std::shared_ptr<Room> room)
      : SocketSession<Stream>(std::move(s), state), room_(std::move(room)) {}

 private:
  void on_open() override { room_->watch(this->shared_from_this()); }
  void on_text(std::string, std::chrono::steady_clock::time_point) override {
    this->send_text(R"({"error":"a watching teacher sends nothing"})");
  }
  void on_closed() override { room_->leave(this, std::nullopt, clock_); }

  std::shared_ptr<Room> room_;
  ConnectionClock clock_;
};

template <class Stream>
class ReplaySession final : public SocketSession<Stream> {
 public:
  ReplaySession(Stream&& s, ServerState& state, std::string name, std::string path)
      : SocketSession<Stream>(std::move(s), state), name_(std::move(name)), path_(std::move(path)),
        timer_(this->executor()) {}

 private:
  static constexpr double kTick = 0.1;  // seconds between frames while playing

  void on_open() override {
    try {
      view_.emplace(path_);
    } catch (const Error& e) {
      this->close_with(websocket::close_code::internal_error, e.what());
      return;
    }
    this->send_text(nlohmann::ordered_json{{"type", "welcome"}, {"protocol", 1}, {"replay", name_}, {"user", nullptr}}.dump());
    show(0);
  }

  void show(double t) {
    t = std::clamp(t, 0.0, view_->duration());
    SceneDiff diff;
    try {
      diff = view_->seek(t);
    } catch (const Error& e) {
      this->send_text(nlohmann::ordered_json{{"error", std::string("replay: ") + e.what()}}.dump());
      playing_ = false;
      return;
    }
    for (const auto& d : diff.changed) {
      this->send_text(d.meta.dump());
      if (d.geometry) this->send_binary(*d.geometry);
    }
    if (!diff.removed.empty()) this->send_text(nlohmann::ordered_json{{"type", "removed"}, {"ids", diff.removed}}.dump());
    this->send_text(nlohmann::ordered_json{{"type", "replay"}, {"t", t}, {"duration", view_->duration()},
                                           {"playing", playing_}, {"rate", rate_}}.dump());
  }

  void tick() {
    timer_.expires_after(std::chrono::milliseconds(static_cast<int>(kTick * 1000)));
    timer_.async_wait([self = std::static_pointer_cast<ReplaySession>(this->shared_from_this())](beast::error_code ec) {
      if (ec || !self->playing_) return;
      const double next = self->view_->position() + kTick * self->rate_;
      if (next >= self->view_->duration()) self->playing_ = false;
      self->show(next);
      if (self->playing_) self->tick();
    });
  }

  void on_text(std::string text, std::chrono::steady_clock::time_point) override {
    if (!view_) return;
    nlohmann::json m = nlohmann::json::parse(text, nullptr, false);
    auto number = [&](const char* key) -> std::optional<double> {
      if (!m.is_object() || !m.contains(key) || !m[key].is_number()) return std::nullopt;
      const double v = m[key].get<double>();
      return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
    };
    if (const auto t = number("seek")) {
      show(*t);
    } else if (const auto rate = number("play")) {
      rate_ = std::clamp(*rate, 0.05, 64.0);
      if (!playing_) {
        playing_ = true;
        tick();
      }
      show(view_->position());
    } else if (m.is_object() && m.contains("pause")) {
      playing_ = false;
      timer_.cancel();
      show(view_->position());
    } else {
      this->send_text(R"({"error":"a replay takes {\"seek\": T}, {\"play\": RATE} or {\"pause\": true}"})");
    }
  }
  void on_closed() override {
    playing_ = false;
    timer_.cancel();
  }

  std::string name_, path_;
  std::optional<ReplayView> view_;
  net::steady_timer timer_;
  bool playing_ = false;
  double rate_ = 1.0;
};

}  // namespace c3d::classroom::detail
