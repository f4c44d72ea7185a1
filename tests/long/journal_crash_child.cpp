// The recording process of the crash tests: records a live-like session
// (three users' hmd, pen and pip at 120 Hz, a command every 0.25 s) into
// the journal PATH with the Recorder at its default settings, until it is
// killed. On file descriptor FD it writes messages of two 8-byte little-endian
// numbers, a kind and a value: 1, the session's start (steady-clock
// nanoseconds, once the header is committed); 2, the number of committed
// records after every commit; 3, the time (ns) of the last sample of every
// frame, once the frame is queued.
//
//   journal_crash_child PATH FD
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "c3d/core/journal/journal_recorder.h"
#include "c3d/core/journal/sqlite_journal.h"

namespace {

void send(int fd, uint64_t kind, uint64_t v) {
  unsigned char b[16];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(kind >> (8 * i));
  for (int i = 0; i < 8; ++i) b[8 + i] = static_cast<unsigned char>(v >> (8 * i));
  if (::write(fd, b, 16) != 16) std::_Exit(3);  // one atomic pipe write
}

}  // namespace

int main(int argc, char** argv) {
  using namespace c3d::journal;
  using clock = std::chrono::steady_clock;
  if (argc != 3) {
    std::fprintf(stderr, "usage: journal_crash_child PATH FD\n");
    return 2;
  }
  const int fd = std::atoi(argv[2]);
  try {
    SessionHeader header;
    header.fields = {{"users", 3}, {"purpose", "crash test"}};
    RecorderOptions options;
    options.on_commit = [fd](std::size_t n) { send(fd, 2, n); };
    Recorder recorder(std::make_unique<SqliteJournalWriter>(argv[1]), header, options);
    const auto start = clock::now();
    send(fd, 1,
         static_cast<uint64_t>(
             std::chrono::duration_cast<std::chrono::nanoseconds>(start.time_since_epoch()).count()));
    const char* names[] = {"hmd", "pen", "pip"};
    int64_t seq = 0;
    for (int64_t tick = 0;; ++tick) {
      std::this_thread::sleep_until(start + std::chrono::nanoseconds(tick * 8333333));
      int64_t frame_ns = 0;
      for (int u = 0; u < 3; ++u) {
        for (int d = 0; d < 3; ++d) {
          const int64_t ns =
              std::chrono::duration_cast<std::chrono::nanoseconds>(clock::now() - start).count();
          Sample s;
          s.t = static_cast<double>(ns) / 1e9;
          s.device = names[d];
          s.device += std::to_string(u);
          const double a = 0.7 * s.t + 3 * u + d;
          s.pos = c3d::Vec3(static_cast<float>(0.5 * u + 0.3 * std::sin(a)),
                            static_cast<float>(1.2 + 0.2 * std::cos(a)), static_cast<float>(0.1 * d));
          s.rot = {static_cast<float>(std::cos(a / 2)), 0.0, static_cast<float>(std::sin(a / 2)), 0.0};
          s.buttons = d == 1 && tick % 60 < 20 ? 1 : 0;
          recorder.record_sample(std::move(s));
          frame_ns = ns;
        }
      }
      send(fd, 3, static_cast<uint64_t>(frame_ns));
      if (tick % 30 == 29) {
        CommandRecord c;
        c.t = static_cast<double>(
                  std::chrono::duration_cast<std::chrono::nanoseconds>(clock::now() - start).count()) /
              1e9;
        c.seq = ++seq;
        std::string id = "P";
        id += std::to_string(seq);
        c.command = {{"op", "point"}, {"id", id}, {"at", {0.1 * seq, 0, 0}}};
        recorder.record_command(std::move(c));
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "journal_crash_child: %s\n", e.what());
    return 1;
  }
}
