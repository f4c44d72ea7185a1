// A journal being recorded is read at the same time (the classroom's live
// grading and teachers' exports): readers opening and closing it over and
// over never make the writer fail, and each reads a consistent prefix.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "c3d/core/journal/sqlite_journal.h"
#include "journal_test_support.h"

namespace c3d::journal_test {
namespace {

using namespace c3d::journal;

TEST(JournalLiveReaders, ReadersOpeningAndClosingNeverFailTheWriter) {
  TempDir dir;
  const std::string path = dir.file("live.sqlite");
  SqliteJournalWriter w(path);
  w.write_header({});
  w.flush();
  constexpr int kFlushes = 400, kPerFlush = 20;
  std::atomic<bool> done{false};
  std::atomic<int> reads{0};
  std::string reader_error;
  std::thread reader([&] {
    std::size_t last = 0;
    while (!done) {
      try {
        SqliteJournalReader r(path);
        const std::size_t n = r.record_count();
        if (n < last) reader_error = "the journal shrank from " + std::to_string(last) + " to " + std::to_string(n);
        last = n;
        ++reads;
      } catch (const JournalError& e) {
        reader_error = e.what();
        return;
      }
    }
  });
  std::string writer_error;
  try {
    for (int f = 0; f < kFlushes; ++f) {
      for (int k = 0; k < kPerFlush; ++k) w.append(make_sample(f + k / 100.0, "pen0", f * kPerFlush + k, true));
      w.flush();
    }
    w.close();
  } catch (const JournalError& e) {
    writer_error = e.what();
  }
  done = true;
  reader.join();
  EXPECT_EQ(writer_error, "");
  EXPECT_EQ(reader_error, "");
  EXPECT_GT(reads.load(), 0);
  EXPECT_EQ(SqliteJournalReader(path).record_count(), static_cast<std::size_t>(kFlushes * kPerFlush));
}

}  // namespace
}  // namespace c3d::journal_test
