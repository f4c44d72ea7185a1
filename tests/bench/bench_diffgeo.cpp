// Differential geometry, sweeps and booleans: the cost of one evaluation of
// each curve diffgeo op on a B-spline, a helix and an intersection curve; a
// drag of the two-cylinder scene with all nine diffgeo objects; sweep and
// boolean build times.
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"
#include "c3d/core/scene_reader.h"

namespace {

using nlohmann::json;

void apply_all(c3d::Construction& c, const char* scene) {
  std::istringstream in(scene);
  c3d::read_scene(in, [&](std::size_t, const json& cmd) { c.apply(cmd); });
}

const char* kCurves = R"(
{"op":"point","id":"C0","at":[0,0,0]}
{"op":"point","id":"C1","at":[1,1,0]}
{"op":"point","id":"C2","at":[2,0,1]}
{"op":"point","id":"C3","at":[3,2,1]}
{"op":"bspline","id":"bspline","control":["C0","C1","C2","C3"]}
{"op":"point_on","id":"Pb","object":"bspline","near":[0.9,0.495,0.216]}
{"op":"point","id":"A","at":[0,0,0]}
{"op":"point","id":"B","at":[0,0,1]}
{"op":"line","id":"ax","through":["A","B"]}
{"op":"point","id":"Q","at":[2,0,0]}
{"op":"helix","id":"helix","axis":"ax","point":"Q","parameter":0.5}
{"op":"point_on","id":"Ph","object":"helix","near":[1,1.7320508075688796,0.5235987755983]}
{"op":"point","id":"X0","at":[-3,0,0]}
{"op":"point","id":"X1","at":[3,0,0]}
{"op":"point","id":"Z0","at":[0,0,-3]}
{"op":"point","id":"Z1","at":[0,0,3]}
{"op":"cylinder","id":"cx","axis":["X0","X1"],"radius":1.0}
{"op":"cylinder","id":"cz","axis":["Z0","Z1"],"radius":0.5}
{"op":"intersect","id":"intersection","of":["cx","cz"]}
{"op":"point_on","id":"Pi","object":"intersection","near":[0.46053049700144255,0.19470917115432523,0.9808610190380672]}
)";

const char* kOps[] = {"frenet_frame",     "curvature_center", "curvature_circle",
                      "curvature_plane",  "normal_plane",     "rectifying_plane",
                      "curvature_axis",   "meusnier_point",   "osculating_sphere",
                      "curvature",        "torsion",          "curvature_radius"};
const char* kCurveIds[] = {"bspline", "helix", "intersection"};
const char* kPointIds[] = {"Pb", "Ph", "Pi"};

/// One preview (evaluation without journaling) of op on curve kind.
void BM_CurveDiffgeoOp(benchmark::State& state) {
  c3d::Construction c;
  apply_all(c, kCurves);
  const int op = static_cast<int>(state.range(0)), curve = static_cast<int>(state.range(1));
  const json cmd = {{"op", kOps[op]}, {"curve", kCurveIds[curve]}, {"point", kPointIds[curve]}};
  for (auto _ : state) benchmark::DoNotOptimize(c.preview(cmd));
  state.SetLabel(std::string(kOps[op]) + " on " + kCurveIds[curve]);
}
BENCHMARK(BM_CurveDiffgeoOp)
    ->ArgsProduct({benchmark::CreateDenseRange(0, 11, 1), {0, 1, 2}})
    ->Unit(benchmark::kMicrosecond);

/// Dragging the point on the two-cylinder curve with the nine diffgeo objects.
void BM_DragTwoCylinderDiffgeo(benchmark::State& state) {
  c3d::Construction c;
  apply_all(c, kCurves);
  for (const char* op : {"frenet_frame", "curvature_center", "curvature_circle", "curvature_plane",
                         "meusnier_point", "osculating_sphere", "curvature", "torsion",
                         "curvature_axis"})
    c.apply({{"op", op}, {"curve", "intersection"}, {"point", "Pi"}});
  const json a = {{"op", "move"}, {"id", "Pi"}, {"to", {0.46, 0.19, 0.98}}};
  const json b = {{"op", "move"}, {"id", "Pi"}, {"to", {0.40, 0.30, 0.95}}};
  bool flip = false;
  for (auto _ : state) c.apply((flip = !flip) ? a : b);
}
BENCHMARK(BM_DragTwoCylinderDiffgeo)->Unit(benchmark::kMicrosecond);

void BM_BuildScene(benchmark::State& state, const char* scene) {
  for (auto _ : state) {
    c3d::Construction c;
    apply_all(c, scene);
    benchmark::DoNotOptimize(c.size());
  }
}
const char* kHelicalSweep = R"(
{"op":"point","id":"O","at":[0,0,0]}
{"op":"point","id":"T","at":[0,0,1]}
{"op":"line","id":"axis","through":["O","T"]}
{"op":"point","id":"R","at":[1,0,0]}
{"op":"line","id":"radial","through":["O","R"]}
{"op":"helical_sweep","id":"h","axis":"axis","profile":"radial","parameter":0.2,"angle":720}
)";
const char* kTubular = R"(
{"op":"point","id":"O","at":[0,0,0]}
{"op":"point","id":"T","at":[0,0,1]}
{"op":"line","id":"axis","through":["O","T"]}
{"op":"point","id":"C","at":[1.5,0,0]}
{"op":"sphere","id":"s","center":"C","radius":0.2}
{"op":"helical_sweep","id":"h","axis":"axis","profile":"s","parameter":0.2,"angle":720}
)";
const char* kBoolean = R"(
{"op":"point","id":"A","at":[0,0,0]}
{"op":"point","id":"B","at":[1,1,1]}
{"op":"cuboid","id":"box","corner":"A","opposite":"B"}
{"op":"point","id":"C","at":[1,1,1]}
{"op":"sphere","id":"ball","center":"C","radius":0.6}
{"op":"point","id":"D","at":[1,1,0]}
{"op":"cylinder","id":"cyl","axis":["A","D"],"radius":0.3}
{"op":"union","id":"u","of":["box","cyl"]}
{"op":"difference","id":"d","of":["box","cyl"]}
)";
BENCHMARK_CAPTURE(BM_BuildScene, helical_sweep_720deg, kHelicalSweep)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildScene, tubular_helicoid_720deg, kTubular)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildScene, box_cylinder_union_and_difference, kBoolean)->Unit(benchmark::kMillisecond);

}  // namespace
