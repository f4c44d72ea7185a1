// Replay speed of a 10-minute, 3-user, 120 Hz session without rendering
// (goal <= 0.5 s): the SQLite journal opened, every sample decoded
// and handed to a sink, every command applied to a construction.
// docs/benchmarks.md "Journal".
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>

#include "bench_journal_session.h"
#include "c3d/core/construction.h"
#include "c3d/core/journal/replay.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "c3d/core/state_hash.h"

namespace {

using namespace c3d::journal;
namespace fs = std::filesystem;

constexpr double kSeconds = 600;

/// The session as a closed journal (samples, and the commands with their
/// hashes, merged by time; the writer's default checkpoints are not made
/// here: a replay from the start reads none). Written once per process.
struct SessionFile {
  std::string path;
  std::size_t samples = 0, commands = 0;
  explicit SessionFile(bool floats) {
    path = (fs::temp_directory_path() /
            ("c3d_bench_replay_" + std::to_string(::getpid()) + (floats ? "_f" : "_d") + ".sqlite"))
               .string();
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path + suffix);
    const auto rows = c3d::bench::make_samples(static_cast<std::size_t>(kSeconds * 1080), floats);
    auto cmds = c3d::bench::make_commands(kSeconds);
    c3d::Construction c;
    for (auto& cmd : cmds) {
      c.apply(nlohmann::json(cmd.command));
      cmd.hash = c3d::state_hash(c);
    }
    SqliteJournalWriter w(path);
    w.write_header({});
    std::size_t next = 0, n = 0;
    for (const auto& s : rows) {
      while (next < cmds.size() && cmds[next].t <= s.t) w.append(cmds[next++]);
      w.append(s);
      if (++n % 22 == 0) w.flush();  // live commits: 20 ms of samples
    }
    while (next < cmds.size()) w.append(cmds[next++]);
    w.close();
    samples = rows.size();
    commands = cmds.size();
  }
  ~SessionFile() {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path + suffix);
  }
};

const SessionFile& session(bool floats) {
  static const SessionFile f(true), d(false);
  return floats ? f : d;
}

/// Open, then replay every record from the start: commands into a fresh
/// construction, samples into a sink that reads them. range(0): 1 float
/// poses, 0 doubles; range(1): 1 verify every recorded hash.
void BM_JournalReplaySession(benchmark::State& state) {
  const SessionFile& f = session(state.range(0) != 0);
  ReplayOptions o;
  o.verify = state.range(1) != 0;
  double sink = 0;
  ReplayResult r;
  for (auto _ : state) {
    SqliteJournalReader reader(f.path);
    c3d::Construction c;
    Replayer replayer(reader, c, o, as_fast_as_possible(),
                      [&](const Sample& s) { sink += s.pos.x() + s.rot[0] + static_cast<double>(s.buttons); });
    r = replayer.advance();
    if (r.status != ReplayResult::Status::Finished) state.SkipWithError("the replay did not finish");
    benchmark::DoNotOptimize(sink);
  }
  state.counters["samples"] = static_cast<double>(r.samples);
  state.counters["commands"] = static_cast<double>(r.commands);
  state.counters["verified"] = static_cast<double>(r.verified);
  state.counters["file_MB"] = static_cast<double>(fs::file_size(f.path)) / 1e6;
}
BENCHMARK(BM_JournalReplaySession)
    ->Args({1, 0})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3);

/// Reading alone: every record decoded, nothing applied.
void BM_JournalReadSession(benchmark::State& state) {
  const SessionFile& f = session(state.range(0) != 0);
  std::size_t n = 0;
  for (auto _ : state) {
    SqliteJournalReader reader(f.path);
    n = 0;
    reader.for_each(0, [&](std::size_t, const Record&) { return ++n, true; });
  }
  state.counters["records"] = static_cast<double>(n);
}
BENCHMARK(BM_JournalReadSession)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);

/// Applying the session's commands alone (no journal).
void BM_JournalReplayCommandsOnly(benchmark::State& state) {
  const auto cmds = c3d::bench::make_commands(kSeconds);
  for (auto _ : state) {
    c3d::Construction c;
    for (const auto& cmd : cmds) c.apply(nlohmann::json(cmd.command));
  }
  state.counters["commands"] = static_cast<double>(cmds.size());
}
BENCHMARK(BM_JournalReplayCommandsOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);

}  // namespace
