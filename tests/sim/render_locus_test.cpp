// Loci are drawn like any curve and surface: a locus becomes a tube along
// the traced curve, a locus surface a shaded mesh, and the pixels they add
// lie where the traced circle projects.
#include <gtest/gtest.h>

#include "c3d/core/construction.h"
#include "c3d/sim/render/construction_scene.h"
#include "c3d/sim/render/renderer.h"
#include "c3d/sim/render/view_presets.h"
#include "test_helpers.h"

namespace c3d::sim::render {
namespace {

// M, the midpoint of A and P (P on the circle k of radius 0.4 about O),
// traces the circle of radius 0.2 about A/2; the circle c carried by P2 along
// the z axis sweeps a cylinder of radius 0.1.
const char* kScene = R"({"op":"point","id":"O","at":[0,0,0]}
{"op":"point","id":"X","at":[0.4,0,0]}
{"op":"point","id":"Y","at":[0,0.4,0]}
{"op":"circle","id":"k","center":"O","point":"X","plane_point":"Y","visible":false}
{"op":"point","id":"A","at":[0.4,0.4,0],"visible":false}
{"op":"point_on","id":"P","object":"k","t":0.3,"visible":false}
{"op":"midpoint","id":"M","of":["A","P"],"visible":false}
{"op":"locus","id":"L","point":"M","driver":"P"}
{"op":"point","id":"Z","at":[0,0,1],"visible":false}
{"op":"line","id":"g","through":["O","Z"],"visible":false}
{"op":"point_on","id":"P2","object":"g","t":0,"visible":false}
{"op":"point","id":"A1","at":[0.1,0,0],"visible":false}
{"op":"point","id":"A2","at":[0.1,0,1],"visible":false}
{"op":"line","id":"m1","through":["A1","A2"],"visible":false}
{"op":"point","id":"B1","at":[0,0.1,0],"visible":false}
{"op":"point","id":"B2","at":[0,0.1,1],"visible":false}
{"op":"line","id":"m2","through":["B1","B2"],"visible":false}
{"op":"plane_normal_to_line","id":"pi","line":"g","point":"P2","visible":false}
{"op":"intersect","id":"XX","of":["pi","m1"],"visible":false}
{"op":"intersect","id":"YY","of":["pi","m2"],"visible":false}
{"op":"circle","id":"c","center":"P2","point":"XX","plane_point":"YY","visible":false}
{"op":"locus_surface","id":"S","curve":"c","driver":"P2","range":[-0.3,0]}
)";

std::size_t differing(const Image& a, const Image& b, auto where) {
  std::size_t n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const uint8_t *p = a.at(x, y), *q = b.at(x, y);
      if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 30 && where(x, y)) ++n;
    }
  return n;
}

TEST(RenderLocus, TheLocusAndTheLocusSurfaceAreDrawnWhereTheyAre) {
  Construction c;
  test::run_scene(c, kScene);
  ASSERT_TRUE(c.find("L")->evaluation.defined()) << c.find("L")->evaluation.reason;
  ASSERT_TRUE(c.find("S")->evaluation.defined()) << c.find("S")->evaluation.reason;
  ConstructionSceneBuilder b;
  DisplayState d;
  d.options.labels = false;
  const Camera cam = frame_construction(c, Intrinsics::from_vertical_fov(45, 320, 240));
  auto r = make_osmesa_renderer();
  const Image both = r->render(b.build(c, d), cam);
  if (std::getenv("C3D_RENDER_DEBUG")) write_png(both, "/tmp/locus.png");
  test::apply(c, R"({"op":"set","id":"L","visible":false})");
  const Image no_locus = r->render(b.build(c, d), cam);
  test::apply(c, R"({"op":"set","id":"S","visible":false})");
  const Image neither = r->render(b.build(c, d), cam);
  // The pixels the locus adds lie along the projection of the traced circle
  // (radius 0.2 about (0.2, 0.2, 0)).
  std::vector<Vec2> ring;
  for (int i = 0; i < 256; ++i) {
    const double a = 2 * M_PI * i / 256;
    Vec2 q;
    ASSERT_TRUE(cam.project(Vec3(0.2 + 0.2 * std::cos(a), 0.2 + 0.2 * std::sin(a), 0), q));
    ring.push_back(q);
  }
  const auto near_ring = [&](int x, int y) {
    double best = 1e9;
    for (const Vec2& q : ring) best = std::min(best, (q - Vec2(x, y)).norm());
    return best < 6;
  };
  const std::size_t locus_pixels = differing(both, no_locus, [](int, int) { return true; });
  EXPECT_GT(locus_pixels, 150u);
  EXPECT_GT(differing(both, no_locus, near_ring), locus_pixels * 9 / 10);
  // The cylinder covers a large area.
  EXPECT_GT(differing(no_locus, neither, [](int, int) { return true; }), 3000u);
}

}  // namespace
}  // namespace c3d::sim::render
