#pragma once
// The crash test: start the recording process (tests/long/journal_crash_child.cpp),
// SIGKILL it at a given moment, then open what it left.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/sqlite_journal.h"

namespace c3d::journal_test {

struct CrashOutcome {
  bool started = false;           // the child committed its header and said so
  std::size_t reported = 0;       // records the child had reported committed
  double killed_at = 0;           // session time of the SIGKILL, seconds
  double queued_t = 0;            // time of the last sample the child reported queued
  std::string error;              // opening or reading failed: why
  std::string integrity;          // PRAGMA integrity_check
  journal::VerifyReport verify;
  std::size_t stored = 0;         // records in the journal
  double last_t = 0;              // time of the last stored sample
};

/// Records into `path` and kills the recorder `kill_after_ms` after its start.
inline CrashOutcome record_and_kill(const std::string& path, int kill_after_ms) {
  CrashOutcome out;
  int fds[2];
  if (::pipe(fds) != 0) {
    out.error = "pipe failed";
    return out;
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    if (fds[1] != 3) {
      ::dup2(fds[1], 3);
      ::close(fds[1]);
    }
    ::execl(C3D_JOURNAL_CRASH_CHILD, C3D_JOURNAL_CRASH_CHILD, path.c_str(), "3", nullptr);
    ::_exit(127);
  }
  ::close(fds[1]);
  // A message: two 8-byte little-endian numbers, kind and value.
  auto read_msg = [&](uint64_t& kind, uint64_t& v) {
    unsigned char b[16];
    std::size_t got = 0;
    while (got < 16) {
      const ssize_t n = ::read(fds[0], b + got, 16 - got);
      if (n <= 0) return false;
      got += static_cast<std::size_t>(n);
    }
    kind = v = 0;
    for (int i = 0; i < 8; ++i) kind |= static_cast<uint64_t>(b[i]) << (8 * i);
    for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(b[8 + i]) << (8 * i);
    return true;
  };
  uint64_t kind = 0, start_ns = 0;
  out.started = read_msg(kind, start_ns) && kind == 1;
  if (out.started) {
    const auto start = std::chrono::steady_clock::time_point(std::chrono::nanoseconds(start_ns));
    std::this_thread::sleep_until(start + std::chrono::milliseconds(kill_after_ms));
    ::kill(pid, SIGKILL);
    out.killed_at = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } else {
    ::kill(pid, SIGKILL);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  uint64_t v = 0;
  while (read_msg(kind, v)) {
    if (kind == 2) out.reported = static_cast<std::size_t>(v);
    if (kind == 3) out.queued_t = static_cast<double>(v) / 1e9;
  }
  ::close(fds[0]);
  if (!out.started) {
    out.error = "the recording process did not start";
    return out;
  }
  try {
    journal::SqliteJournalReader r(path);
    out.integrity = r.integrity_check();
    out.verify = journal::verify_journal(r);
    out.stored = r.record_count();
    r.for_each(0, [&](std::size_t, const journal::Record& rec) {
      if (std::holds_alternative<journal::Sample>(rec)) out.last_t = journal::time_of(rec);
      return true;
    });
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace c3d::journal_test
