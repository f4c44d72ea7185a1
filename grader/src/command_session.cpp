#include "c3d/grader/command_session.h"

#include <filesystem>
#include <fstream>

#include "c3d/core/construction.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "c3d/core/state_hash.h"

namespace c3d::grader {

namespace {

std::string drag_of(const nlohmann::json& c) {
  return c.is_object() && c.value("op", "") == "move" && c.contains("drag") && c["drag"].is_string()
             ? c["drag"].get<std::string>() : "";
}

}  // namespace

void write_command_session(const std::string& path, const Exercise& exercise, const std::string& student,
                           const std::vector<nlohmann::json>& student_commands) {
  std::vector<nlohmann::json> all = exercise.given;
  all.insert(all.end(), student_commands.begin(), student_commands.end());
  journal::SessionHeader header;
  header.fields["student"] = student;
  header.fields["exercise"] = exercise.id;
  header.fields["program"] = "c3d-grade (command session)";
  std::vector<journal::Record> records;
  Construction c;
  double t = 0;
  std::string previous_drag;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const std::string drag = drag_of(all[i]);
    t += (!drag.empty() && drag == previous_drag) ? 0.05 : 1.0;
    previous_drag = drag;
    try {
      c.apply(all[i]);
    } catch (const Error& e) {
      throw Error("command " + std::to_string(i + 1) + " " + all[i].dump() + ": " + e.what());
    }
    journal::CommandRecord rec;
    rec.t = t;
    rec.seq = static_cast<int64_t>(i + 1);
    rec.command = nlohmann::ordered_json(all[i]);
    rec.hash = state_hash(c);
    records.emplace_back(std::move(rec));
  }
  const std::string tmp = path + ".tmp";
  std::filesystem::remove(tmp);
  if (std::filesystem::path(path).extension() == ".sqlite") {
    std::filesystem::remove(path);
    {
      journal::SqliteJournalWriter w(tmp);
      w.write_header(header);
      for (const auto& r : records) w.append(r);
      w.close();
    }
  } else {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot write");
    out << journal::session_header_line(header) << "\n";
    for (const auto& r : records) out << journal::session_record_line(r) << "\n";
    if (!out) throw Error(path + ": cannot write");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace c3d::grader
