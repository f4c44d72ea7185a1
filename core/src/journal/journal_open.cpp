#include "c3d/core/journal/journal_open.h"

#include <cstring>
#include <fstream>

#include "c3d/core/journal/session_jsonl.h"
#include "c3d/core/journal/sqlite_journal.h"

namespace c3d::journal {

bool is_sqlite_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  char magic[16] = {};
  f.read(magic, sizeof magic);
  return f.gcount() == 16 && std::memcmp(magic, "SQLite format 3", 16) == 0;
}

std::unique_ptr<JournalReader> open_journal_reader(const std::string& path) {
  {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw JournalError(path + ": cannot open the file");
  }
  if (is_sqlite_file(path)) return std::make_unique<SqliteJournalReader>(path);
  return std::make_unique<JsonlSessionReader>(path);
}

}  // namespace c3d::journal
