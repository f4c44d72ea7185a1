#include <filesystem>

#include "c3d/core/journal/sqlite_journal.h"
#include "sqlite_db.h"

namespace c3d::journal {

void snapshot_journal(const std::string& path, const std::string& copy_path) {
  if (std::filesystem::exists(copy_path)) throw JournalError(copy_path + " already exists");
  {
    sqlite::Db src(path, SQLITE_OPEN_READONLY);
    sqlite::Stmt vacuum(src, "VACUUM INTO ?1");
    vacuum.bind_text(1, copy_path).run();
  }
  // The copy keeps the source's WAL flag; a snapshot is one self-contained file.
  sqlite::Db copy(copy_path, SQLITE_OPEN_READWRITE);
  copy.exec("PRAGMA journal_mode = DELETE");
  copy.close();
}

}  // namespace c3d::journal
