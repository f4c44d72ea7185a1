// Benchmarks of the construction kernel (c3d::Construction):
//   * BM_FullEvaluation[WarmHeap|FromText]: a scene of N = 10 .. 10,000
//     elementary objects built from scratch, command by command;
//   * BM_Move[WarmHeap]: move of a free point with 1 and with 50 dependents
//     inside scenes of N objects whose other objects do not depend on it,
//     alternating between two targets (every move recomputes);
//     BM_MoveUndo: the same move followed by its undo;
//   * BM_StateHash, BM_CanonicalSerialization: a 1,000-object scene.
// Scenes are generated deterministically (fixed arithmetic sequences, no
// randomness), so every run measures the same constructions. "cold" variants
// start from a trimmed heap and count the page faults the growing undo
// history costs; "WarmHeap" variants reuse already mapped pages (the
// kernel's own work). Results and analysis: docs/benchmarks.md.
//
// Run: build/bin/c3d_bench --benchmark_filter='BM_(FullEvaluation|Move|StateHash|CanonicalSerialization)'
//        --benchmark_min_time=0.2 --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <malloc.h>
#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"
#include "c3d/core/state_hash.h"

namespace {

using nlohmann::json;

json vec(double x, double y, double z) { return json::array({x, y, z}); }

/// Minor page faults of the process so far (first touches of fresh heap).
long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

/// prefix followed by the decimal digits of i ("A" + std::to_string(i) trips
/// a false -Wrestrict of GCC 12, PR 105651).
std::string numbered(const char* prefix, int i) {
  std::string s(prefix);
  s += std::to_string(i);
  return s;
}

// ---------------------------------------------------------------------------
// Scene generator
// ---------------------------------------------------------------------------

/// Objects of one background block: a realistic mix of elementary ops.
constexpr int kBlockSize = 10;

/// Appends `count` background objects made of blocks of ten:
///   3 free points, a line, a midpoint, a plane, a circle through three
///   points, a sphere and two distances.
/// Block k sits at base(k) = (0.5 k, 0.25 (k mod 8), 0.125 (k mod 5)); its
/// three points are never collinear. A truncated last block keeps a prefix
/// of the block, which is still in dependency order. `tag` keeps the ids of
/// several background runs in one scene distinct.
void append_background(std::vector<json>& out, int count, const std::string& tag) {
  for (int k = 0; count > 0; ++k) {
    std::string p = tag;
    p += std::to_string(k);
    p += '_';
    const double bx = 0.5 * k, by = 0.25 * (k % 8), bz = 0.125 * (k % 5);
    const std::vector<json> block = {
        {{"op", "point"}, {"id", p + "p0"}, {"at", vec(bx, by, bz)}},
        {{"op", "point"}, {"id", p + "p1"}, {"at", vec(bx + 1.0, by + 0.25, bz)}},
        {{"op", "point"}, {"id", p + "p2"}, {"at", vec(bx + 0.25, by + 1.0, bz + 0.5)}},
        {{"op", "line"}, {"id", p + "ln"}, {"through", {p + "p0", p + "p1"}}},
        {{"op", "midpoint"}, {"id", p + "mid"}, {"of", {p + "p0", p + "p2"}}},
        {{"op", "plane"}, {"id", p + "pl"}, {"through", {p + "p0", p + "p1", p + "p2"}}},
        {{"op", "circle"}, {"id", p + "ci"}, {"through", {p + "p0", p + "p1", p + "p2"}}},
        {{"op", "sphere"}, {"id", p + "sp"}, {"center", p + "mid"}, {"point", p + "p1"}},
        {{"op", "distance"}, {"id", p + "d1"}, {"of", {p + "mid", p + "p1"}}},
        {{"op", "distance"}, {"id", p + "d2"}, {"of", {p + "p2", p + "ln"}}},
    };
    for (int i = 0; i < kBlockSize && count > 0; ++i, --count) out.push_back(block[i]);
  }
}

std::vector<json> background_scene(int n) {
  std::vector<json> out;
  out.reserve(n);
  append_background(out, n, "b");
  return out;
}

/// The two positions the moved point alternates between.
const json kTargets[2] = {vec(-10.0, -10.0, 1.0), vec(-9.5, -10.25, 1.5)};

/// The moved free point "X" and what depends on it.
///   dependents == 1:  X, anchor A0, midpoint(X, A0)                   (3 objects)
///   dependents == 50: X, anchors A0..A9, B, C, and ten groups of five (63 objects):
///     midpoint M_g = (X, A_g), line (X, A_g), circle through (X, A_g, B),
///     sphere (centre M_g, through B) for even g or plane (X, A_g, C) for odd g,
///     distance (M_g, C).
/// The anchors are free points that depend on nothing; the closure of X is
/// exactly `dependents` objects.
std::vector<json> moved_cluster(int dependents) {
  std::vector<json> out;
  out.push_back({{"op", "point"}, {"id", "X"}, {"at", kTargets[0]}});
  if (dependents == 1) {
    out.push_back({{"op", "point"}, {"id", "A0"}, {"at", vec(-20.0, -5.0, 3.0)}});
    out.push_back({{"op", "midpoint"}, {"id", "M0"}, {"of", {"X", "A0"}}});
    return out;
  }
  if (dependents != 50) throw std::logic_error("moved_cluster: 1 or 50 dependents");
  constexpr int kGroups = 10;
  for (int g = 0; g < kGroups; ++g)
    out.push_back({{"op", "point"},
                   {"id", numbered("A", g)},
                   {"at", vec(-20.0 - g, -5.0 + 0.5 * g, 3.0 + 0.25 * g)}});
  out.push_back({{"op", "point"}, {"id", "B"}, {"at", vec(-10.0, -25.0, -2.0)}});
  out.push_back({{"op", "point"}, {"id", "C"}, {"at", vec(-30.0, -10.0, 7.0)}});
  for (int g = 0; g < kGroups; ++g) {
    const std::string a = numbered("A", g), m = numbered("M", g);
    out.push_back({{"op", "midpoint"}, {"id", m}, {"of", {"X", a}}});
    out.push_back({{"op", "line"}, {"id", numbered("L", g)}, {"through", {"X", a}}});
    out.push_back({{"op", "circle"}, {"id", numbered("K", g)}, {"through", {"X", a, "B"}}});
    if (g % 2 == 0)
      out.push_back({{"op", "sphere"}, {"id", numbered("S", g)}, {"center", m}, {"point", "B"}});
    else
      out.push_back({{"op", "plane"}, {"id", numbered("P", g)}, {"through", {"X", a, "C"}}});
    out.push_back({{"op", "distance"}, {"id", numbered("D", g)}, {"of", {m, "C"}}});
  }
  return out;
}

/// A scene of `n` objects (or just the cluster, if it alone is larger)
/// with the moved cluster in the middle of the creation order: half of the
/// independent background before it, half after it.
std::vector<json> move_scene(int n, int dependents) {
  const std::vector<json> cluster = moved_cluster(dependents);
  const int background = std::max(0, n - static_cast<int>(cluster.size()));
  std::vector<json> out;
  out.reserve(background + cluster.size());
  append_background(out, background / 2, "b");
  out.insert(out.end(), cluster.begin(), cluster.end());
  append_background(out, background - background / 2, "c");
  return out;
}

void build(c3d::Construction& c, const std::vector<json>& commands) {
  for (const json& cmd : commands) c.apply(cmd);
}

/// Throws unless every object is defined (a degenerate generator would
/// measure the cheap "undefined" path instead of the real computation).
void check_all_defined(const c3d::Construction& c) {
  for (const auto& o : c.objects())
    if (!o.evaluation.defined())
      throw std::runtime_error("scene object '" + o.definition.id +
                               "' is undefined: " + o.evaluation.reason);
}

// ---------------------------------------------------------------------------
// Full evaluation
// ---------------------------------------------------------------------------

/// Keeps the memory freed below it in the process while alive. glibc gives
/// freed memory back to the system only from the top of the heap; this
/// block, taken from the top (it is larger than any free chunk the scenes
/// leave, yet below the mmap threshold), pins everything beneath it, so a
/// rebuild or a later move reuses pages that are already mapped. Unlike
/// mallopt(), it changes no allocator setting for later benchmarks.
class HeapPin {
 public:
  HeapPin() : block_(static_cast<char*>(std::malloc(kSize))) {
    if (block_) block_[0] = 1;
  }
  ~HeapPin() { std::free(block_); }
  HeapPin(const HeapPin&) = delete;
  HeapPin& operator=(const HeapPin&) = delete;

 private:
  static constexpr std::size_t kSize = 96 * 1024;
  char* block_;
};

/// Builds the scene from scratch, command after command, into a new
/// Construction; the teardown is not timed. cold: the heap is trimmed
/// before every build, so it must take fresh pages from the system as a new
/// `c3d eval` process does; warm: the pages of the previous build are reused
/// (HeapPin): the kernel's own work.
void full_evaluation(benchmark::State& state, bool cold) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<json> commands = background_scene(n);
  {
    c3d::Construction c;
    build(c, commands);
    check_all_defined(c);
    if (c.size() != static_cast<std::size_t>(n)) throw std::logic_error("scene size");
  }
  std::optional<c3d::Construction> c;
  std::optional<HeapPin> pin;
  if (cold) {
    malloc_trim(0);
  } else {  // one untimed build maps the pages every later build reuses
    c.emplace();
    build(*c, commands);
    pin.emplace();
    c.reset();
  }
  long faults = -minor_faults();  // inside the timed builds only
  for (auto _ : state) {
    c.emplace();
    build(*c, commands);
    benchmark::DoNotOptimize(c->size());
    state.PauseTiming();
    faults += minor_faults();
    c.reset();
    if (cold) malloc_trim(0);
    faults -= minor_faults();
    state.ResumeTiming();
  }
  faults += minor_faults();
  state.counters["objects"] = n;
  state.counters["faults_per_object"] = benchmark::Counter(
      static_cast<double>(faults) / n, benchmark::Counter::kAvgIterations);
  // Inverted rate: seconds (of CPU time) per object, printed with its unit.
  state.counters["time_per_object"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetItemsProcessed(state.iterations() * n);
}
void BM_FullEvaluation(benchmark::State& state) { full_evaluation(state, true); }
void BM_FullEvaluationWarmHeap(benchmark::State& state) { full_evaluation(state, false); }
BENCHMARK(BM_FullEvaluation)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FullEvaluationWarmHeap)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMicrosecond);

/// Same, from the text of a .jsonl scene (what `c3d eval` does): JSON
/// parsing included.
void BM_FullEvaluationFromText(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<std::string> lines;
  for (const json& cmd : background_scene(n)) lines.push_back(cmd.dump());
  std::optional<c3d::Construction> c;
  for (auto _ : state) {
    c.emplace();
    for (const std::string& line : lines) c->apply(json::parse(line));
    benchmark::DoNotOptimize(c->size());
    state.PauseTiming();
    c.reset();
    malloc_trim(0);
    state.ResumeTiming();
  }
  state.counters["objects"] = n;
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_FullEvaluationFromText)->Arg(10)->Arg(1000)->Unit(benchmark::kMicrosecond);

// ---------------------------------------------------------------------------
// Move
// ---------------------------------------------------------------------------

/// Number of objects whose evaluation a move of X replaced (X included).
std::size_t recomputed_by_move(c3d::Construction& c, const json& move) {
  std::vector<const c3d::Evaluation*> before;
  for (const auto& o : c.objects()) before.push_back(&o.evaluation);
  c.apply(move);
  std::size_t changed = 0, i = 0;
  for (const auto& o : c.objects()) changed += (&o.evaluation != before[i++]);
  return changed;
}

/// Each move stays in the undo history (its before/after evaluations are
/// kept alive). Rebuild the scene, outside the timing, once the history
/// holds this many recomputed objects, so memory stays bounded however long
/// the benchmark runs (about 100k moves with one dependent).
constexpr std::size_t kMaxRetainedRecomputations = 200'000;

/// The scene of a move benchmark, built and checked: both targets keep every
/// object defined, and a move recomputes exactly X and its dependents. X is
/// left at kTargets[0].
struct MoveScene {
  std::vector<json> commands;
  std::optional<c3d::Construction> c;
  json moves[2];  // to kTargets[1], to kTargets[0]

  MoveScene(int n, int dependents) : commands(move_scene(n, dependents)) {
    moves[0] = {{"op", "move"}, {"id", "X"}, {"to", kTargets[1]}};
    moves[1] = {{"op", "move"}, {"id", "X"}, {"to", kTargets[0]}};
    rebuild();
    check_all_defined(*c);
    for (const json& m : moves) {
      const std::size_t changed = recomputed_by_move(*c, m);
      check_all_defined(*c);
      if (changed != static_cast<std::size_t>(dependents) + 1)
        throw std::logic_error("a move recomputed " + std::to_string(changed) +
                               " objects, expected " + std::to_string(dependents + 1));
    }
  }
  void rebuild() {
    c.reset();
    c.emplace();
    build(*c, commands);
  }
};

/// Move of X, alternating between the two targets, every move recorded in
/// the undo history (as in an interactive session).
///   cold: the heap is trimmed (malloc_trim) before timing, so every run
///     starts from the same allocator state and the history's growth must
///     take fresh pages from the system, as a long session does;
///   warm: the same number of moves is first made untimed and the scene
///     rebuilt, its freed history pinned in the heap (HeapPin), so the timed
///     moves find their memory already paged in: the kernel's own work
///     without page faults.
void move_benchmark(benchmark::State& state, bool warm) {
  const int n = static_cast<int>(state.range(0));
  const int dependents = static_cast<int>(state.range(1));
  MoveScene scene(n, dependents);
  const std::size_t per_move = static_cast<std::size_t>(dependents) + 1;
  std::optional<HeapPin> pin;
  if (warm) {
    const std::size_t planned = std::min<std::size_t>(
        static_cast<std::size_t>(state.max_iterations), kMaxRetainedRecomputations / per_move + 2);
    for (std::size_t k = 0; k < planned; ++k) scene.c->apply(scene.moves[k & 1]);
    pin.emplace();
    scene.rebuild();  // frees that history below the pin; the heap keeps its pages
  } else {
    malloc_trim(0);
  }
  std::size_t retained = 0;
  std::size_t k = 0;
  long faults = -minor_faults();  // page faults inside the timed moves only
  for (auto _ : state) {
    benchmark::DoNotOptimize(scene.c->apply(scene.moves[k & 1]));
    ++k;
    retained += per_move;
    if (retained >= kMaxRetainedRecomputations && (k & 1) == 0) {
      state.PauseTiming();
      faults += minor_faults();
      scene.rebuild();
      if (!warm) malloc_trim(0);
      retained = 0;
      faults -= minor_faults();
      state.ResumeTiming();
    }
  }
  faults += minor_faults();
  state.counters["objects"] = static_cast<double>(scene.c->size());
  state.counters["dependents"] = dependents;
  // The undo history keeps every move's before/after evaluations, so the
  // heap grows with each move; this shows how often that costs a page fault.
  state.counters["faults_per_move"] =
      benchmark::Counter(static_cast<double>(faults), benchmark::Counter::kAvgIterations);
  state.SetItemsProcessed(state.iterations());
}
void BM_Move(benchmark::State& state) { move_benchmark(state, false); }
void BM_MoveWarmHeap(benchmark::State& state) { move_benchmark(state, true); }

/// A move followed by its undo, per iteration: the next move drops the redo
/// branch and reuses its memory, so the heap does not grow and no page is
/// faulted in. This isolates the kernel's own work (move + undo together).
void BM_MoveUndo(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int dependents = static_cast<int>(state.range(1));
  MoveScene scene(n, dependents);
  const json undo = {{"op", "undo"}};
  for (int i = 0; i < 100; ++i) {  // warm the allocator to its steady state
    scene.c->apply(scene.moves[0]);
    scene.c->apply(undo);
  }
  long faults = -minor_faults();
  for (auto _ : state) {
    benchmark::DoNotOptimize(scene.c->apply(scene.moves[0]));  // X: kTargets[0] -> [1]
    benchmark::DoNotOptimize(scene.c->apply(undo));            // and back
  }
  faults += minor_faults();
  state.counters["objects"] = static_cast<double>(scene.c->size());
  state.counters["dependents"] = dependents;
  state.counters["faults_per_iteration"] =
      benchmark::Counter(static_cast<double>(faults), benchmark::Counter::kAvgIterations);
  state.SetItemsProcessed(state.iterations());
}

void move_args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"objects", "dependents"});
  for (int dependents : {1, 50})
    for (int n : {10, 100, 1000, 10000}) b->Args({n, dependents});
  b->Unit(benchmark::kMicrosecond);
}
BENCHMARK(BM_Move)->Apply(move_args);
BENCHMARK(BM_MoveWarmHeap)->Apply(move_args);
BENCHMARK(BM_MoveUndo)->Apply(move_args);

// ---------------------------------------------------------------------------
// State hash
// ---------------------------------------------------------------------------

void BM_StateHash(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  c3d::Construction c;
  build(c, background_scene(n));
  const std::size_t bytes = c3d::canonical_serialization(c).size();
  for (auto _ : state) benchmark::DoNotOptimize(c3d::state_hash(c));
  state.counters["objects"] = n;
  state.counters["serialized_bytes"] = static_cast<double>(bytes);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
}
BENCHMARK(BM_StateHash)->Arg(1000)->Unit(benchmark::kMicrosecond);

/// Its two parts: the canonical serialization alone (SHA-256 excluded).
void BM_CanonicalSerialization(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  c3d::Construction c;
  build(c, background_scene(n));
  for (auto _ : state) benchmark::DoNotOptimize(c3d::canonical_serialization(c));
  state.counters["objects"] = n;
}
BENCHMARK(BM_CanonicalSerialization)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
