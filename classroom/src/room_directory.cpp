#include "c3d/classroom/room_directory.h"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "c3d/classroom/class_error.h"

namespace c3d::classroom {

namespace {

bool valid_id(const std::string& id) {
  if (id.empty() || id.size() > 120) return false;
  for (char c : id)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) return false;
  return true;
}

}  // namespace

std::string slug(const std::string& name) {
  std::string out;
  for (unsigned char c : name) {
    if (c >= 'A' && c <= 'Z') c = static_cast<unsigned char>(c - 'A' + 'a');
    if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) out += static_cast<char>(c);
    else if (!out.empty() && out.back() != '-') out += '-';
    if (out.size() >= 48) break;
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "room" : out;
}

RoomDirectory::RoomDirectory(std::string data_dir) : path_(std::move(data_dir) + "/rooms.json") {
  if (!std::filesystem::exists(path_)) return;
  std::ifstream in(path_);
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw ClassError(path_ + ": not JSON (the list of rooms is damaged)");
  }
  if (!doc.is_object() || !doc.contains("rooms") || !doc["rooms"].is_array())
    throw ClassError(path_ + ": it has no \"rooms\" list");
  for (const auto& r : doc["rooms"]) {
    RoomEntry e;
    try {
      e.room = r.at("room").get<std::string>();
      e.name = r.value("name", e.room);
      e.exercise = r.value("exercise", "");
      e.code = r.value("code", "");
      e.per_student = r.value("per_student", false);
      e.parent = r.value("parent", "");
      e.student = r.value("student", "");
    } catch (const nlohmann::json::exception&) {
      throw ClassError(path_ + ": a room entry is malformed");
    }
    if (!valid_id(e.room)) throw ClassError(path_ + ": \"" + e.room + "\" is not a room id");
    entries_.push_back(std::move(e));
  }
}

const RoomEntry* RoomDirectory::find(const std::string& room) const {
  for (const auto& e : entries_)
    if (e.room == room) return &e;
  return nullptr;
}

std::string RoomDirectory::fresh_id(const std::string& name) const {
  const std::string base = slug(name);
  std::string id = base;
  for (int k = 2; find(id); ++k) id = base + "-" + std::to_string(k);
  return id;
}

void RoomDirectory::add(RoomEntry entry) {
  if (!valid_id(entry.room) || find(entry.room)) throw ClassError("room id \"" + entry.room + "\" is taken or invalid");
  entries_.push_back(std::move(entry));
  try {
    write();
  } catch (...) {
    entries_.pop_back();
    throw;
  }
}

void RoomDirectory::write() const {
  nlohmann::ordered_json rooms = nlohmann::ordered_json::array();
  for (const auto& e : entries_)
    rooms.push_back({{"room", e.room}, {"name", e.name}, {"exercise", e.exercise}, {"code", e.code},
                     {"per_student", e.per_student}, {"parent", e.parent}, {"student", e.student}});
  const std::string tmp = path_ + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << nlohmann::ordered_json{{"rooms", rooms}}.dump(1) << "\n";
    out.flush();
    if (!out) throw ClassError(tmp + ": cannot write the list of rooms");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path_, ec);
  if (ec) throw ClassError(path_ + ": cannot replace the list of rooms: " + ec.message());
}

}  // namespace c3d::classroom
