// Renderer benchmarks (docs/benchmarks.md, "Simulator"): frames per second at
// 1280x720 for a 200-object scene with several surfaces, beside the raw rate
// of the same triangles drawn as one mesh with nothing else; the cost of a
// drag frame in which one surface must be remeshed.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include "c3d/core/construction.h"
#include "c3d/core/scene_reader.h"
#include "c3d/sim/render/construction_scene.h"
#include "c3d/sim/render/renderer.h"

namespace {

using namespace c3d;
using namespace c3d::sim::render;

/// 200 objects: four sweeps and a NURBS patch (the surfaces), a sphere, 130
/// points, lines, circles, interpolated curves, planes, a Frenet frame.
std::string scene_200() {
  std::ostringstream s;
  s << R"({"op": "point", "id": "O", "at": [0, 0, 0]}
{"op": "point", "id": "Top", "at": [0, 0, 1]}
{"op": "line", "id": "axis", "through": ["O", "Top"]}
{"op": "point", "id": "R", "at": [1, 0, 0]}
{"op": "line", "id": "radial", "through": ["O", "R"]}
{"op": "helical_sweep", "id": "helicoid", "axis": "axis", "profile": "radial", "parameter": 0.2, "angle": 360}
{"op": "point", "id": "C", "at": [1.5, 0, 0]}
{"op": "sphere", "id": "ball", "center": "C", "radius": 0.2}
{"op": "helical_sweep", "id": "tube", "axis": "axis", "profile": "ball", "height": 0.8, "angle": 720}
{"op": "point", "id": "K0", "at": [2, 0, 0]}
{"op": "point", "id": "K1", "at": [2.3, 0, 0.3]}
{"op": "point", "id": "K2", "at": [2, 0, 0.6]}
{"op": "circle", "id": "meridian", "through": ["K0", "K1", "K2"]}
{"op": "revolve", "id": "torus", "profile": "meridian", "axis": "axis"}
{"op": "point", "id": "L0", "at": [0, 3, 0]}
{"op": "point", "id": "L1", "at": [0, 3, 1]}
{"op": "line", "id": "path", "through": ["L0", "L1"]}
{"op": "general_sweep", "id": "prism", "path": "path", "profiles": ["meridian"]}
)";
  // A movable 3x3 NURBS patch (S11 is dragged).
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      s << R"({"op": "point", "id": "S)" << i << j << R"(", "at": [)" << -2 + 0.5 * i << ", " << -1 + 0.5 * j
        << ", " << ((i == 1 && j == 1) ? 0.4 : 0.0) << "]}\n";
  s << R"({"op": "nurbs_surface", "id": "patch", "control": [["S00", "S01", "S02"], ["S10", "S11", "S12"], ["S20", "S21", "S22"]], "degree_u": 2, "degree_v": 2})" "\n";
  int objects = 18 + 9 + 1;
  // Points on a ring, lines and circles through them, interpolated curves.
  const int points = 120;
  for (int k = 0; k < points; ++k) {
    const double a = 2 * M_PI * k / points, r = 3.0 + 0.3 * std::sin(5 * a);
    s << R"({"op": "point", "id": "p)" << k << R"(", "at": [)" << r * std::cos(a) << ", " << r * std::sin(a) << ", "
      << 0.3 + 0.2 * std::cos(3 * a) << "]}\n";
  }
  objects += points;
  for (int k = 0; k + 1 < points && objects < 170; k += 4, ++objects)
    s << R"({"op": "line", "id": "l)" << k << R"(", "through": ["p)" << k << R"(", "p)" << k + 1 << R"("]})" "\n";
  for (int k = 0; k + 2 < points && objects < 186; k += 8, ++objects)
    s << R"({"op": "circle", "id": "c)" << k << R"(", "through": ["p)" << k << R"(", "p)" << k + 1 << R"(", "p)"
      << k + 2 << R"("]})" "\n";
  for (int k = 0; k + 5 < points && objects < 197; k += 11, ++objects)
    s << R"({"op": "interpolate", "id": "i)" << k << R"(", "through": ["p)" << k << R"(", "p)" << k + 2 << R"(", "p)"
      << k + 4 << R"(", "p)" << k + 5 << R"("]})" "\n";
  s << R"({"op": "plane", "id": "E", "through": ["p0", "p40", "p80"]})" "\n";
  s << R"({"op": "point_on", "id": "Q", "object": "i0", "near": [3, 0.2, 0.5]})" "\n";
  s << R"({"op": "frenet_frame", "id": "F", "curve": "i0", "point": "Q"})" "\n";
  return s.str();
}

struct Fixture {
  Construction c;
  ConstructionSceneBuilder builder;
  DisplayState display;
  Camera camera;
  std::unique_ptr<Renderer> renderer = make_osmesa_renderer();
  Fixture() {
    std::istringstream in(scene_200());
    read_scene(in, [&](std::size_t, const nlohmann::json& cmd) { c.apply(cmd); });
    display.options = display_options_for(construction_bounds(c));
    camera = frame_construction(c, Intrinsics::from_vertical_fov(45, 1280, 720));
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

/// Arguments: labels on/off, grid on/off (where the time beyond the raw
/// triangles goes).
void BM_Render200ObjectScene(benchmark::State& state) {
  Fixture& f = fixture();
  DisplayState d = f.display;
  d.options.labels = state.range(0) != 0;
  d.options.grid = state.range(1) != 0;
  Scene scene = f.builder.build(f.c, d);
  f.renderer->render(scene, f.camera);  // uploads once
  for (auto _ : state) benchmark::DoNotOptimize(f.renderer->render(scene, f.camera));
  state.counters["objects"] = static_cast<double>(f.c.size());
  state.counters["triangles"] = static_cast<double>(scene.triangle_count());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Render200ObjectScene)
    ->ArgNames({"labels", "grid"})
    ->Args({1, 1})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({0, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// The same frame with the scene rebuilt from the cache each time (what a
/// replay does per frame when nothing changed).
void BM_BuildAndRender200ObjectScene(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(f.renderer->render(f.builder.build(f.c, f.display), f.camera));
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BuildAndRender200ObjectScene)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The scene's triangles as one lit mesh, nothing else (no grid, lines,
/// labels, transparency, overlays): the raw rate to compare with.
void BM_RawTrianglesOfTheScene(benchmark::State& state) {
  Fixture& f = fixture();
  Scene full = f.builder.build(f.c, f.display);
  auto merged = std::make_shared<RenderMesh>();
  for (const auto& m : full.meshes) {
    const auto offset = static_cast<uint32_t>(merged->positions.size());
    merged->positions.insert(merged->positions.end(), m.mesh->positions.begin(), m.mesh->positions.end());
    if (m.mesh->normals.size() == m.mesh->positions.size())
      merged->normals.insert(merged->normals.end(), m.mesh->normals.begin(), m.mesh->normals.end());
    else
      merged->normals.insert(merged->normals.end(), m.mesh->positions.size(), Eigen::Vector3f(0, 0, 1));
    for (auto t : m.mesh->triangles) merged->triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  Scene raw;
  raw.meshes.push_back({.mesh = merged, .color = {0.8f, 0.3f, 0.3f, 1}});
  f.renderer->render(raw, f.camera);
  for (auto _ : state) benchmark::DoNotOptimize(f.renderer->render(raw, f.camera));
  state.counters["triangles"] = static_cast<double>(raw.triangle_count());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RawTrianglesOfTheScene)->Unit(benchmark::kMillisecond)->UseRealTime();

/// A drag frame: move S11 (the patch's middle control point), rebuild the
/// scene (S11 and the patch are remeshed, the rest comes from the cache) and
/// render it.
void BM_DragFrameRemeshingOneSurface(benchmark::State& state) {
  Fixture& f = fixture();
  f.renderer->render(f.builder.build(f.c, f.display), f.camera);
  int k = 0;
  std::size_t built = 0;
  for (auto _ : state) {
    const double z = 0.4 + 0.1 * std::sin(0.1 * ++k);
    f.c.apply(nlohmann::json::parse(R"({"op": "move", "id": "S11", "to": [-1.5, -0.5, )" + std::to_string(z) +
                                    R"(], "drag": "bench:1"})"));
    benchmark::DoNotOptimize(f.renderer->render(f.builder.build(f.c, f.display), f.camera));
    built += f.builder.last_stats().meshes_built;
  }
  state.counters["remeshed_per_frame"] = static_cast<double>(built) / static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DragFrameRemeshingOneSurface)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The remeshing part alone: the move and the scene build, no drawing.
void BM_DragSceneBuildOnly(benchmark::State& state) {
  Fixture& f = fixture();
  int k = 0;
  for (auto _ : state) {
    const double z = 0.4 + 0.1 * std::sin(0.1 * ++k);
    f.c.apply(nlohmann::json::parse(R"({"op": "move", "id": "S11", "to": [-1.5, -0.5, )" + std::to_string(z) +
                                    R"(], "drag": "bench:2"})"));
    benchmark::DoNotOptimize(f.builder.build(f.c, f.display));
  }
}
BENCHMARK(BM_DragSceneBuildOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
