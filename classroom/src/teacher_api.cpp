#include <filesystem>
#include <fstream>
#include <sstream>

#include "c3d/classroom/class_error.h"
#include "c3d/classroom/secrets.h"
#include "c3d/classroom/web_root.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "server_state.h"

namespace c3d::classroom::detail {

namespace {

using nlohmann::ordered_json;

Response json_response(const Request& req, http::status status, const ordered_json& body) {
  return text_response(req, status, body.dump(), "application/json");
}

Response error_response(const Request& req, http::status status, const std::string& message) {
  return json_response(req, status, {{"error", message}});
}

bool authorized(const ServerState& s, const Request& req) {
  const auto it = req.find(http::field::authorization);
  if (it == req.end()) return false;
  const std::string_view v(it->value().data(), it->value().size());
  constexpr std::string_view kBearer = "Bearer ";
  return v.substr(0, kBearer.size()) == kBearer && same_secret(v.substr(kBearer.size()), s.token);
}

Response create_room(ServerState& s, const Request& req) {
  nlohmann::json body;
  try {
    body = nlohmann::json::parse(req.body());
  } catch (const nlohmann::json::exception&) {
    return error_response(req, http::status::bad_request, "the body is not JSON");
  }
  if (!body.is_object() || !body.contains("name") || !body["name"].is_string())
    return error_response(req, http::status::bad_request, "the body needs a \"name\"");
  std::string exercise;
  if (body.contains("exercise") && !body["exercise"].is_null()) {
    if (!body["exercise"].is_string()) return error_response(req, http::status::bad_request, "\"exercise\" must be a string");
    exercise = body["exercise"].get<std::string>();
  }
  bool per_student = false;
  if (body.contains("per_student")) {
    if (!body["per_student"].is_boolean())
      return error_response(req, http::status::bad_request, "\"per_student\" must be true or false");
    per_student = body["per_student"].get<bool>();
  }
  try {
    const CreatedRoom r = s.classroom->create_room(body["name"].get<std::string>(), exercise, per_student);
    return json_response(req, http::status::ok, {{"room", r.room}, {"code", r.code}});
  } catch (const Error& e) {
    return error_response(req, http::status::bad_request, e.what());
  }
}

Response journal_download(ServerState& s, const Request& req, const std::string& room) {
  const auto path = s.classroom->journal_path(room);
  if (!path) return error_response(req, http::status::not_found, "no room \"" + room + "\"");
  const auto live = s.classroom->find(room);
  if (live) live->flush_journal();
  // A consistent copy of a journal that is being written, WAL included.
  const std::string copy = (std::filesystem::temp_directory_path() /
                            ("c3d-class-" + make_token().substr(0, 16) + ".sqlite")).string();
  std::string bytes;
  try {
    journal::snapshot_journal(*path, copy);
    if (live) {
      // The copy of a room in class is closed under the class key (after a
      // journal_resumed seam record), so that it verifies and grades as the
      // room stood at the export; the room's own journal goes on.
      journal::SqliteJournalOptions o;
      o.key = s.classroom->key();
      journal::SqliteJournalWriter::resume(copy, o)->close();
    }
    std::ifstream in(copy, std::ios::binary);
    std::ostringstream all;
    all << in.rdbuf();
    bytes = all.str();
  } catch (const Error& e) {
    std::filesystem::remove(copy);
    return error_response(req, http::status::internal_server_error, e.what());
  }
  std::filesystem::remove(copy);
  Response res = text_response(req, http::status::ok, std::move(bytes), "application/vnd.sqlite3");
  res.set(http::field::content_disposition, "attachment; filename=\"" + room + ".sqlite\"");
  return res;
}

Response stats(ServerState& s, const Request& req) {
  const RoomLatency l = s.classroom->latency();
  const auto figures = [](const LatencyStats& x) {
    return ordered_json{{"count", x.count()}, {"p50", x.quantile(0.5)}, {"p99", x.quantile(0.99)}, {"max", x.max()}};
  };
  const auto& r = s.refused;
  return json_response(
      req, http::status::ok,
      {{"connections", s.connections.load()},
       {"latency_us", figures(l.updates)},
       {"mesh_latency_us", figures(l.meshes)},
       {"refused",
        {{"unauthorized", r.unauthorized.load()}, {"bad_joins", r.bad_joins.load()},
         {"bad_origins", r.bad_origins.load()}, {"rejected_messages", r.rejected_messages.load()},
         {"floods", r.floods.load()}, {"oversized", r.oversized.load()},
         {"too_many_connections", r.too_many_connections.load()}, {"slow_clients", r.slow_clients.load()},
         {"not_found", r.not_found.load()}}}});
}

}  // namespace

Response handle_api(ServerState& s, const Request& req) {
  if (!authorized(s, req)) {
    ++s.refused.unauthorized;
    return text_response(req, http::status::unauthorized, "");
  }
  const std::string target(req.target());
  const std::string path = target.substr(0, target.find('?'));
  const auto method = req.method();
  if (path == "/api/rooms" && method == http::verb::post) return create_room(s, req);
  if (path == "/api/rooms" && method == http::verb::get)
    return json_response(req, http::status::ok, s.classroom->rooms_json());
  if (path == "/api/exercises" && method == http::verb::get)
    return json_response(req, http::status::ok, s.classroom->exercises_json());
  if (path == "/api/journals" && method == http::verb::get)
    return json_response(req, http::status::ok, s.classroom->journals_json());
  if (path == "/api/stats" && method == http::verb::get) return stats(s, req);
  constexpr std::string_view kRooms = "/api/rooms/", kJournal = "/journal";
  if (method == http::verb::get && path.rfind(kRooms, 0) == 0 && path.size() > kRooms.size() + kJournal.size() &&
      path.compare(path.size() - kJournal.size(), kJournal.size(), kJournal) == 0) {
    const auto room = url_decode(path.substr(kRooms.size(), path.size() - kRooms.size() - kJournal.size()), false);
    if (room) return journal_download(s, req, *room);
  }
  ++s.refused.not_found;
  return error_response(req, http::status::not_found, "no such API call: " + std::string(req.method_string()) + " " + path);
}

Response handle_static(ServerState& s, const Request& req) {
  if (req.method() != http::verb::get && req.method() != http::verb::head)
    return text_response(req, http::status::method_not_allowed, "only GET\n");
  const auto file = resolve_web_file(s.web_root, std::string_view(req.target().data(), req.target().size()));
  if (!file) {
    ++s.refused.not_found;
    return text_response(req, http::status::not_found, "not found\n");
  }
  std::ifstream in(file->path, std::ios::binary);
  std::ostringstream all;
  all << in.rdbuf();
  Response res = text_response(req, http::status::ok, all.str(), file->content_type.c_str());
  res.set(http::field::cache_control, "no-cache");
  return res;
}

Response text_response(const Request& req, http::status status, std::string body, const char* content_type) {
  Response res{status, req.version()};
  res.set(http::field::server, "c3d-class");
  res.set(http::field::content_type, content_type);
  res.set("X-Content-Type-Options", "nosniff");
  res.keep_alive(req.keep_alive());
  res.body() = std::move(body);
  res.prepare_payload();
  return res;
}

bool JoinThrottle::blocked(const std::string& address) {
  std::lock_guard lock(mu_);
  const auto it = windows_.find(address);
  if (it == windows_.end()) return false;
  if (std::chrono::steady_clock::now() - it->second.start > std::chrono::minutes(1)) {
    windows_.erase(it);
    return false;
  }
  return it->second.failures >= per_minute_;
}

void JoinThrottle::failed(const std::string& address) {
  std::lock_guard lock(mu_);
  auto& w = windows_[address];
  const auto now = std::chrono::steady_clock::now();
  if (w.failures == 0 || now - w.start > std::chrono::minutes(1)) w = Window{now, 0};
  ++w.failures;
  if (windows_.size() > 100000) windows_.clear();  // bounded memory under a spray of addresses
}

}  // namespace c3d::classroom::detail
