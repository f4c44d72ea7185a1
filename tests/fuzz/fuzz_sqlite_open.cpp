// Fuzz target: opening arbitrary bytes as a SQLite journal, reading every
// record and checkpoint, verifying the chain and checking integrity. It must
// refuse with a JournalError or work; any other exception, a crash, a hang or
// a sanitizer report is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/sqlite_journal.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace c3d::journal;
  static const std::string path = (std::filesystem::temp_directory_path() /
                                   ("c3d_fuzz_sqlite_" + std::to_string(::getpid()) + ".sqlite"))
                                      .string();
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    SqliteJournalReader r(path);
    std::size_t n = 0;
    r.for_each(0, [&](std::size_t, const Record&) { return ++n > 0; });
    for (int64_t seq : r.checkpoint_seqs()) r.checkpoint_at_or_before(seq);
    if (r.record_count() > 0) r.for_each(r.record_count() / 2, [](std::size_t, const Record&) { return false; });
    verify_journal(r);
    r.integrity_check();
  } catch (const JournalError&) {
  }
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) std::remove((path + suffix).c_str());
  return 0;
}
