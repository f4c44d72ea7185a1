// Grading a class: 30 sessions x 20 trials of a bundled exercise, sessions
// graded in parallel (Arg = threads; the goal is <= 5 s on 2 cores), results
// in file order. The 30 sessions are the exercise's bundled sessions
// (correct, placed, wrong, missing, ...) copied round-robin under 30 names.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "c3d/grader/batch.h"

namespace {

namespace fs = std::filesystem;
using namespace c3d::grader;

struct ClassFixture {
  PreparedExercise prep;
  std::vector<std::string> sessions;
  fs::path dir;

  explicit ClassFixture(const std::string& exercise) {
    const fs::path ex = fs::path(C3D_SOURCE_DIR) / "recordings" / "exercises" / exercise;
    Exercise e = load_exercise((ex / "exercise.json").string());
    e.trials = 20;
    prep = prepare_exercise(std::move(e));
    const auto bundled = collect_sessions({(ex / "sessions").string()});
    dir = fs::temp_directory_path() / ("c3d-grade-bench-" + exercise + "-" + std::to_string(getpid()));
    fs::create_directories(dir);
    for (int i = 0; i < 30; ++i) {
      const fs::path to = dir / ("student" + std::to_string(100 + i) + ".jsonl");
      fs::copy_file(bundled[i % bundled.size()], to, fs::copy_options::overwrite_existing);
      sessions.push_back(to.string());
    }
  }
  ~ClassFixture() { fs::remove_all(dir); }
};

void grade_class(benchmark::State& state, const std::string& exercise) {
  static std::map<std::string, std::unique_ptr<ClassFixture>> fixtures;
  auto& f = fixtures[exercise];
  if (!f) f = std::make_unique<ClassFixture>(exercise);
  BatchOptions options;
  options.threads = static_cast<int>(state.range(0));
  double correct = 0;
  for (auto _ : state) {
    const auto results = grade_batch(f->prep, f->sessions, options);
    correct = 0;
    for (const auto& r : results)
      for (const auto& t : r.tasks) correct += t.status == TaskStatus::Correct;
    benchmark::DoNotOptimize(results.data());
  }
  state.counters["sessions"] = static_cast<double>(f->sessions.size());
  state.counters["trials"] = 20;
  state.counters["correct_tasks"] = correct;
}

void BM_GradeClass_Curvature(benchmark::State& state) { grade_class(state, "curvature"); }
void BM_GradeClass_TwoCylinders(benchmark::State& state) { grade_class(state, "two-cylinders"); }
void BM_GradeClass_HelicalSweep(benchmark::State& state) { grade_class(state, "helical-sweep"); }

BENCHMARK(BM_GradeClass_Curvature)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_GradeClass_TwoCylinders)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_GradeClass_HelicalSweep)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
