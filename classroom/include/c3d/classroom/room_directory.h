#pragma once
// The rooms of a data directory (DIR/rooms.json), so that a restarted server
// reopens them with their names, exercises and join codes. Rewritten whole
// on every change, through a temporary file renamed over the old one (a kill
// leaves the old list or the new one, never a torn one).
#include <optional>
#include <string>
#include <vector>

namespace c3d::classroom {

struct RoomEntry {
  std::string room;       // id: [a-z0-9-], the journal's file name
  std::string name;       // as the teacher gave it
  std::string exercise;   // "" for none
  std::string code;       // join code ("" for a per-student room: students join its class's code)
  bool per_student = false;  // a class: each student who joins gets a room of their own
  std::string parent;     // a per-student room: its class's id
  std::string student;    // a per-student room: its student
};

class RoomDirectory {
 public:
  /// Reads DIR/rooms.json if it exists. Throws ClassError for a malformed one.
  explicit RoomDirectory(std::string data_dir);
  const std::vector<RoomEntry>& entries() const { return entries_; }
  const RoomEntry* find(const std::string& room) const;
  /// Adds an entry and writes the file. Throws ClassError.
  void add(RoomEntry entry);
  /// A fresh id for a name: its slug, with -2, -3, ... when taken.
  std::string fresh_id(const std::string& name) const;

 private:
  void write() const;
  std::string path_;
  std::vector<RoomEntry> entries_;
};

/// Lower-case letters and digits of `name`, other runs as one '-', at most
/// 48 characters; "room" when nothing is left.
std::string slug(const std::string& name);

}  // namespace c3d::classroom
