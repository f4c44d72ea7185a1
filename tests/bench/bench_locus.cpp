// Loci while dragging: one move of an input re-evaluates the locus (every
// sample a scratch evaluation of the construction between the driver and the
// traced point). Scenes as in tests/unit/test_locus.cpp.
#include <benchmark/benchmark.h>

#include <sstream>

#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"
#include "c3d/core/scene_reader.h"
#include "locus_scenes.h"

namespace {

using nlohmann::json;

void apply_all(c3d::Construction& c, const char* scene) {
  std::istringstream in(scene);
  c3d::read_scene(in, [&](std::size_t, const json& cmd) { c.apply(cmd); });
}

using c3d::test::kCarriedCircle;
using c3d::test::kHelixCentre;
using c3d::test::kMidpointCircle;

/// Drags a free point the locus depends on: A (the midpoint's end), A1 (on
/// a line the carried circle meets) or O (the helix's axis foot).
void drag(benchmark::State& state, const char* scene, const char* id = "A") {
  c3d::Construction c;
  apply_all(c, scene);
  int i = 0;
  for (auto _ : state) {
    const double s = 0.01 * (i++ % 50);
    c.apply(json{{"op", "move"}, {"id", id}, {"to", {1 + s, 1 - s, 0.5}}, {"drag", "bench"}});
  }
}

void BM_LocusDragMidpointCircle(benchmark::State& state) { drag(state, kMidpointCircle); }
void BM_LocusDragHelixCentre(benchmark::State& state) { drag(state, kHelixCentre, "O"); }
void BM_LocusSurfaceDragCylinder(benchmark::State& state) { drag(state, kCarriedCircle, "A1"); }

}  // namespace

BENCHMARK(BM_LocusDragMidpointCircle)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LocusDragHelixCentre)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LocusSurfaceDragCylinder)->Unit(benchmark::kMillisecond);
