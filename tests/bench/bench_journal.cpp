// The journal: append throughput of the Recorder beside a raw prepared
// SQLite insert of the same rows, in the same run; enqueue latency on the
// recording thread; bytes per sample on disk. docs/benchmarks.md "Journal".
#include <benchmark/benchmark.h>

#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "bench_journal_session.h"
#include "c3d/core/journal/journal_recorder.h"
#include "c3d/core/journal/sqlite_journal.h"

namespace {

using namespace c3d::journal;
namespace fs = std::filesystem;

using c3d::bench::make_samples;

const std::vector<Sample>& samples() {
  static const std::vector<Sample> s = make_samples(100000, true);
  return s;
}

std::string temp_path(const char* name) {
  const fs::path p = fs::temp_directory_path() / ("c3d_bench_" + std::to_string(::getpid()) + "_" + name);
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(p.string() + suffix);
  return p.string();
}

void remove_journal(const std::string& path) {
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path + suffix);
}

void check(int rc, sqlite3* db, benchmark::State& state) {
  if (rc != SQLITE_OK && rc != SQLITE_DONE) state.SkipWithError(sqlite3_errmsg(db));
}

/// The baseline: the same rows, one prepared INSERT each into a plain table
/// of REAL columns, 1,000 rows a transaction, WAL with synchronous=NORMAL.
void BM_JournalRawSqliteInsert(benchmark::State& state) {
  const auto& rows = samples();
  for (auto _ : state) {
    const std::string path = temp_path("raw.sqlite");
    sqlite3* db = nullptr;
    sqlite3_open(path.c_str(), &db);
    sqlite3_exec(db, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;", nullptr, nullptr, nullptr);
    sqlite3_exec(db,
                 "CREATE TABLE samples (t REAL, device INTEGER, x REAL, y REAL, z REAL, qw REAL, "
                 "qx REAL, qy REAL, qz REAL, buttons INTEGER)",
                 nullptr, nullptr, nullptr);
    sqlite3_stmt* ins = nullptr;
    sqlite3_prepare_v2(db, "INSERT INTO samples VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)", -1,
                       &ins, nullptr);
    std::size_t n = 0;
    for (const auto& s : rows) {
      if (n % 1000 == 0) sqlite3_exec(db, "BEGIN", nullptr, nullptr, nullptr);
      sqlite3_bind_double(ins, 1, s.t);
      sqlite3_bind_int64(ins, 2, (s.device[0] - 'a') * 16 + (s.device[3] - '0'));
      for (int k = 0; k < 3; ++k) sqlite3_bind_double(ins, 3 + k, s.pos[k]);
      for (int k = 0; k < 4; ++k) sqlite3_bind_double(ins, 6 + k, s.rot[k]);
      sqlite3_bind_int64(ins, 10, s.buttons);
      check(sqlite3_step(ins), db, state);
      sqlite3_reset(ins);
      if (++n % 1000 == 0) sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
    }
    if (n % 1000) sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
    sqlite3_finalize(ins);
    sqlite3_close(db);
    state.PauseTiming();
    state.counters["bytes_per_sample"] = static_cast<double>(fs::file_size(path)) / rows.size();
    remove_journal(path);
    state.ResumeTiming();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * rows.size()));
}
BENCHMARK(BM_JournalRawSqliteInsert)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);

/// The same rows through the Recorder (queue, writer thread, digest chain,
/// sample chunks), waiting for room rather than dropping, until closed.
void BM_JournalRecorderAppend(benchmark::State& state) {
  const auto& rows = samples();
  for (auto _ : state) {
    const std::string path = temp_path("recorder.sqlite");
    RecorderOptions o;
    o.samples_when_full = FullPolicy::Block;
    {
      Recorder rec(std::make_unique<SqliteJournalWriter>(path), SessionHeader{}, o);
      for (const auto& s : rows) rec.record_sample(s);
      rec.close();
    }
    state.PauseTiming();
    state.counters["bytes_per_sample"] = static_cast<double>(fs::file_size(path)) / rows.size();
    remove_journal(path);
    state.ResumeTiming();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * rows.size()));
}
BENCHMARK(BM_JournalRecorderAppend)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);

/// The writer alone on one thread (no queue), committing every 1,000 records.
void BM_JournalWriterAppend(benchmark::State& state) {
  const auto& rows = samples();
  for (auto _ : state) {
    const std::string path = temp_path("writer.sqlite");
    {
      SqliteJournalWriter w(path);
      w.write_header({});
      std::size_t n = 0;
      for (const auto& s : rows) {
        w.append(s);
        if (++n % 1000 == 0) w.flush();
      }
      w.close();
    }
    state.PauseTiming();
    remove_journal(path);
    state.ResumeTiming();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * rows.size()));
}
BENCHMARK(BM_JournalWriterAppend)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);

/// Calls `enqueue(i)` for the first `n` samples in frames of 9 (3 users' hmd,
/// pen, pip) paced at `rate` frames per second, busy-waiting between frames;
/// returns each call's duration in nanoseconds.
template <class F>
std::vector<double> paced_latencies(std::size_t n, double rate, F&& enqueue) {
  using clock = std::chrono::steady_clock;
  std::vector<double> ns;
  ns.reserve(n);
  const auto start = clock::now();
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 9 == 0)
      while (clock::now() < start + std::chrono::duration<double>(static_cast<double>(i / 9) / rate)) {
      }
    const auto t0 = clock::now();
    enqueue(i);
    const auto t1 = clock::now();
    ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  return ns;
}

void report_quantiles(benchmark::State& state, std::vector<double> ns) {
  std::sort(ns.begin(), ns.end());
  auto q = [&](double p) { return ns[std::min(ns.size() - 1, static_cast<std::size_t>(p * ns.size()))]; };
  state.counters["p50_ns"] = q(0.50);
  state.counters["p90_ns"] = q(0.90);
  state.counters["p99_ns"] = q(0.99);
  state.counters["p999_ns"] = q(0.999);
  state.counters["max_ns"] = ns.back();
  state.counters["samples"] = static_cast<double>(ns.size());
}

/// Latency of record_sample() on the producing thread, at the default
/// settings, while the writer thread commits, for frames paced at range(0)
/// frames per second (120 is live; 1200 is ten times live).
void BM_JournalEnqueueLatency(benchmark::State& state) {
  const double rate = static_cast<double>(state.range(0));
  const auto& rows = samples();
  const std::size_t n = std::min<std::size_t>(rows.size(), static_cast<std::size_t>(rate * 9 * 4));
  std::vector<double> ns;
  uint64_t dropped = 0;
  for (auto _ : state) {
    const std::string path = temp_path("latency.sqlite");
    {
      Recorder rec(std::make_unique<SqliteJournalWriter>(path), SessionHeader{});
      ns = paced_latencies(n, rate, [&](std::size_t i) { rec.record_sample(rows[i]); });
      rec.close();
      dropped = rec.stats().dropped_samples;
    }
    remove_journal(path);
  }
  report_quantiles(state, ns);
  state.counters["dropped"] = static_cast<double>(dropped);
}
BENCHMARK(BM_JournalEnqueueLatency)->Arg(120)->Arg(1200)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The floor for the same pacing: a copy of the sample pushed under a mutex
/// into a reserved vector, no other thread. On this VM the first call after
/// an idle frame runs cold (caches, TLB) whatever it does.
void BM_JournalEnqueueLatencyFloor(benchmark::State& state) {
  const double rate = static_cast<double>(state.range(0));
  const auto& rows = samples();
  const std::size_t n = std::min<std::size_t>(rows.size(), static_cast<std::size_t>(rate * 9 * 4));
  std::vector<double> ns;
  for (auto _ : state) {
    std::mutex mu;
    std::vector<Record> queue;
    queue.reserve(n);
    ns = paced_latencies(n, rate, [&](std::size_t i) {
      std::lock_guard lock(mu);
      queue.push_back(rows[i]);
    });
  }
  report_quantiles(state, ns);
}
BENCHMARK(BM_JournalEnqueueLatencyFloor)->Arg(120)->Arg(1200)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Bytes per sample on disk for a 10-minute session of 3 users at 120 Hz
/// (648,000 samples, a command every 0.25 s), closed. range(0): 1 float
/// poses, 0 doubles; range(1): samples per commit (22 = the 20 ms batches of
/// live recording at 1,080 samples/s; 4096 = an import); range(2): 1 noise in
/// the rotations too.
void BM_JournalBytesPerSample(benchmark::State& state) {
  const bool floats = state.range(0) != 0;
  const auto batch = static_cast<std::size_t>(state.range(1));
  const std::vector<Sample> rows = make_samples(648000, floats, 3, state.range(2) != 0);
  for (auto _ : state) {
    const std::string path = temp_path("size.sqlite");
    {
      SqliteJournalWriter w(path);
      w.write_header({});
      std::size_t n = 0;
      int64_t seq = 0;
      for (const auto& s : rows) {
        w.append(s);
        if (++n % 270 == 0) {  // every 0.25 s
          CommandRecord c;
          c.t = s.t;
          c.seq = ++seq;
          c.command = {{"op", "move"}, {"id", "P1"}, {"to", {s.pos.x(), s.pos.y(), s.pos.z()}}};
          c.hash = std::string(64, 'a');
          w.append(c);
        }
        if (n % batch == 0) w.flush();
      }
      w.close();
    }
    const auto bytes = fs::file_size(path);
    if (getenv("C3D_BENCH_KEEP")) fs::copy_file(path, path + ".kept", fs::copy_options::overwrite_existing);
    state.counters["bytes_per_sample"] = static_cast<double>(bytes) / static_cast<double>(rows.size());
    state.counters["file_MB"] = static_cast<double>(bytes) / 1e6;
    remove_journal(path);
  }
}
BENCHMARK(BM_JournalBytesPerSample)
    ->Args({1, 22, 0})
    ->Args({1, 4096, 0})
    ->Args({0, 22, 0})
    ->Args({0, 4096, 0})
    ->Args({1, 22, 1})
    ->Args({0, 22, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
