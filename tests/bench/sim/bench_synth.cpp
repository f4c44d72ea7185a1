// Synth speed: how fast c3d-sim synth turns a script into a session. The
// performer drives the live interaction layer at every sample, so this is
// dominated by the layer (picking, PIP hover and previews, state hashes of
// commands), plus writing the journal for the file case.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "c3d/core/journal/journal_store.h"
#include "c3d/sim/synth/synthesize.h"

namespace {

using namespace c3d;
using namespace c3d::sim::synth;

class NullJournal : public journal::JournalWriter {
 public:
  void write_header(const journal::SessionHeader&) override {}
  void append(const journal::Record&) override { ++records; }
  void append_checkpoint(const journal::Checkpoint&) override {}
  void flush() override {}
  std::size_t records = 0;
};

Script bundled(const std::string& name) {
  return read_script_file(std::string(C3D_SOURCE_DIR) + "/recordings/sessions/synth/" + name +
                          ".script.jsonl");
}

void report(benchmark::State& state, const SynthResult& r) {
  state.counters["samples"] = static_cast<double>(r.samples);
  state.counters["session_s"] = r.duration;
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(r.samples) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  state.counters["realtime_x"] = benchmark::Counter(
      r.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_SynthInMemory(benchmark::State& state, const std::string& name, SynthOptions o) {
  const Script s = bundled(name);
  SynthResult r;
  for (auto _ : state) {
    NullJournal j;
    r = synthesize(s, o, j);
    benchmark::DoNotOptimize(j.records);
  }
  report(state, r);
}

void BM_SynthToSqlite(benchmark::State& state, const std::string& name) {
  const Script s = bundled(name);
  const auto path = std::filesystem::temp_directory_path() / "c3d_bench_synth.sqlite";
  SynthResult r;
  for (auto _ : state) {
    std::filesystem::remove(path);
    r = synthesize_to_file(s, {}, path.string());
  }
  std::filesystem::remove(path);
  report(state, r);
}

SynthOptions noisy() {
  SynthOptions o;
  o.noise = {.position = 0.0005, .rotation = 0.2, .latency = 0.015, .drop = 0.01};
  return o;
}
SynthOptions desktop() {
  SynthOptions o;
  o.desktop = true;
  return o;
}

BENCHMARK_CAPTURE(BM_SynthInMemory, frenet_frame, "frenet_frame", SynthOptions{})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SynthInMemory, frenet_frame_noise, "frenet_frame", noisy())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SynthInMemory, frenet_frame_desktop, "frenet_frame", desktop())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SynthInMemory, meusnier_two_cylinders, "meusnier_two_cylinders",
                  SynthOptions{})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SynthInMemory, general_sweep, "general_sweep", SynthOptions{})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SynthToSqlite, frenet_frame, "frenet_frame")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SynthToSqlite, meusnier_two_cylinders, "meusnier_two_cylinders")
    ->Unit(benchmark::kMillisecond);

}  // namespace
