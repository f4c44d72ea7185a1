// Copy detection over a class: 30 synthesized students (pen, PIP and HMD at
// 120 Hz with a tracker's noise, each placing the same construction's points
// at their own positions), fingerprinted once each and compared pairwise
// (435 pairs). The grader does both after grading (c3d-grade, docs/grader.md
// "Copies").
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/grader/copy_detection.h"
#include "c3d/sim/synth/synthesize.h"

namespace {

namespace fs = std::filesystem;
using namespace c3d::grader;

struct CopyClass {
  std::vector<std::string> sessions;
  std::vector<SessionFingerprint> fingerprints;
  std::size_t samples = 0;
  fs::path dir;

  CopyClass() {
    dir = fs::temp_directory_path() / ("c3d-copy-bench-" + std::to_string(getpid()));
    fs::create_directories(dir);
    for (int i = 0; i < 30; ++i) {
      // Four points and a plane and a line on them: about 14 s of session each.
      std::string script;
      for (int k = 0; k < 4; ++k) {
        const double x = 0.05 * k + 0.003 * i, y = 0.02 * ((k * 7 + i) % 5), z = 0.01 * ((k + i) % 3);
        script += nlohmann::json{{"op", "point"}, {"id", "X" + std::to_string(k)}, {"at", {x, y, z}}}.dump() + "\n";
      }
      script += R"({"op": "line", "id": "g", "through": ["X0", "X1"]})" "\n";
      script += R"({"op": "plane", "id": "e", "through": ["X1", "X2", "X3"]})" "\n";
      std::istringstream in(script);
      c3d::sim::synth::SynthOptions o;
      o.seed = static_cast<uint64_t>(i + 1);
      o.noise.position = 0.0005;
      o.noise.rotation = 0.2;
      o.header_extra["student"] = "student" + std::to_string(100 + i);
      const std::string path = (dir / ("s" + std::to_string(100 + i) + ".sqlite")).string();
      samples += c3d::sim::synth::synthesize_to_file(c3d::sim::synth::parse_script(in, "s"), o, path).samples;
      sessions.push_back(path);
    }
    for (const auto& s : sessions) fingerprints.push_back(fingerprint_session(s, Exercise{}));
  }
  ~CopyClass() { fs::remove_all(dir); }
};

CopyClass& copy_class() {
  static CopyClass c;
  return c;
}

void BM_FingerprintClass(benchmark::State& state) {
  auto& c = copy_class();
  std::size_t windows = 0;
  for (auto _ : state) {
    windows = 0;
    for (const auto& s : c.sessions) windows += fingerprint_session(s, Exercise{}).windows.size();
    benchmark::DoNotOptimize(windows);
  }
  state.counters["sessions"] = static_cast<double>(c.sessions.size());
  state.counters["samples"] = static_cast<double>(c.samples);
  state.counters["windows"] = static_cast<double>(windows);
}

void BM_FindCopiesClass(benchmark::State& state) {
  auto& c = copy_class();
  std::size_t found = 0;
  for (auto _ : state) {
    found = find_copies(c.fingerprints).size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["pairs"] = static_cast<double>(c.sessions.size() * (c.sessions.size() - 1) / 2);
  state.counters["flagged"] = static_cast<double>(found);
}

}  // namespace

BENCHMARK(BM_FingerprintClass)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FindCopiesClass)->Unit(benchmark::kMillisecond);
