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

using c3d::test::kHelixCentre;
using c3d::test::kMidpointCircle;

const char* const kCylinder = R"(
{"op":"point","id":"O","at":[0,0,0]}
{"op":"point","id":"Z","at":[0,0,1]}
{"op":"line","id":"g","through":["O","Z"]}
{"op":"point_on","id":"P","object":"g","t":0.2}
{"op":"point","id":"A","at":[1,0,0]}
{"op":"point","id":"A2","at":[1,0,1]}
{"op":"line","id":"m1","through":["A","A2"]}
{"op":"point","id":"B1","at":[0,1,0]}
{"op":"point","id":"B2","at":[0,1,1]}
{"op":"line","id":"m2","through":["B1","B2"]}
{"op":"plane_normal_to_line","id":"pi","line":"g","point":"P"}
{"op":"intersect","id":"X","of":["pi","m1"]}
{"op":"intersect","id":"Y","of":["pi","m2"]}
{"op":"circle","id":"k","center":"P","point":"X","plane_point":"Y"}
{"op":"locus_surface","id":"L","curve":"k","driver":"P","range":[0,2]}
)";

/// Drags a free point the locus depends on: A (the midpoint's end, the
/// circle's centre) or O (the helix's axis foot).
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
void BM_LocusSurfaceDragCylinder(benchmark::State& state) { drag(state, kCylinder); }

}  // namespace

BENCHMARK(BM_LocusDragMidpointCircle)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LocusDragHelixCentre)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LocusSurfaceDragCylinder)->Unit(benchmark::kMillisecond);
