// The surface curvature tools as the renderer draws them: the Dupin
// indicatrix at a hyperbolic point is four separate tubes (no tube joins two
// branches across the point), the osculating paraboloid a surface mesh.
#include <gtest/gtest.h>

#include <cmath>

#include "c3d/core/construction.h"
#include "c3d/sim/render/construction_scene.h"
#include "test_helpers.h"

namespace c3d::sim::render {
namespace {

// z = x y over [-1, 1]^2 (hidden), P at its centre (hidden): k1 = 1, k2 = -1,
// so the indicatrix x^2 - y^2 = +-1 (scale 0.5) keeps at least 0.5 from P.
const char* kSaddle = R"({"op": "point", "id": "S00", "at": [-1, -1, 1], "visible": false}
{"op": "point", "id": "S01", "at": [-1, 0, 0], "visible": false}
{"op": "point", "id": "S02", "at": [-1, 1, -1], "visible": false}
{"op": "point", "id": "S10", "at": [0, -1, 0], "visible": false}
{"op": "point", "id": "S11", "at": [0, 0, 0], "visible": false}
{"op": "point", "id": "S12", "at": [0, 1, 0], "visible": false}
{"op": "point", "id": "S20", "at": [1, -1, -1], "visible": false}
{"op": "point", "id": "S21", "at": [1, 0, 0], "visible": false}
{"op": "point", "id": "S22", "at": [1, 1, 1], "visible": false}
{"op": "nurbs_surface", "id": "s", "control": [["S00", "S01", "S02"], ["S10", "S11", "S12"], ["S20", "S21", "S22"]], "degree_u": 2, "degree_v": 2, "visible": false}
{"op": "point_on", "id": "P", "object": "s", "near": [0, 0, 0], "visible": false}
)";

TEST(RenderCurvatureTools, HyperbolicIndicatrixIsFourTubesNoneCrossingThePoint) {
  Construction c;
  test::run_scene(c, kSaddle);
  test::apply(c, R"({"op": "dupin_indicatrix", "id": "d", "surface": "s", "point": "P", "scale": 0.5})");
  ConstructionSceneBuilder b;
  const Scene scene = b.build(c, {});
  EXPECT_EQ(b.last_stats().objects, 1u);
  ASSERT_EQ(scene.meshes.size(), 4u);
  int quadrants[4] = {0, 0, 0, 0};
  double nearest = 1e9;
  for (const auto& m : scene.meshes)
    for (const Eigen::Vector3f& v : m.mesh->positions) {
      nearest = std::min(nearest, static_cast<double>(std::hypot(v.x(), v.y())));
      // The branches open along the diagonals (the principal directions).
      const bool right = v.x() + v.y() > 0, up = v.y() - v.x() > 0;
      ++quadrants[(right ? 1 : 0) + (up ? 2 : 0)];
    }
  // The vertices nearest P are the branches' vertices, 0.5 from it, less the tube radius.
  EXPECT_GT(nearest, 0.45);
  EXPECT_LT(nearest, 0.5);
  for (int q : quadrants) EXPECT_GT(q, 100);
}

TEST(RenderCurvatureTools, EllipticIndicatrixIsOneClosedTubeAndTheParaboloidASurface) {
  Construction c;
  test::run_scene(c, R"({"op": "point", "id": "O", "at": [0, 0, 0]}
{"op": "sphere", "id": "sp", "center": "O", "radius": 1, "visible": false}
{"op": "point_on", "id": "P", "object": "sp", "near": [1, 0, 0], "visible": false}
{"op": "dupin_indicatrix", "id": "d", "surface": "sp", "point": "P", "scale": 0.5}
{"op": "osculating_paraboloid", "id": "q", "surface": "sp", "point": "P", "scale": 0.3})");
  ConstructionSceneBuilder b;
  const Scene scene = b.build(c, {});
  EXPECT_EQ(b.last_stats().objects, 3u);  // O, the indicatrix, the paraboloid
  // The indicatrix: a circle of radius 0.5 about P = (1, 0, 0) in the tangent plane x = 1.
  std::size_t on_circle = 0, on_paraboloid = 0, other = 0;
  for (const auto& m : scene.meshes)
    for (const Eigen::Vector3f& v : m.mesh->positions) {
      const double r = std::hypot(v.y(), v.z());
      if (std::abs(r - 0.5) < 0.02 && std::abs(v.x() - 1) < 0.02) ++on_circle;
      // x = 1 - (y^2 + z^2)/2 (k = -1 with the outward normal) over |y|, |z| <= 0.3.
      else if (std::abs(v.x() - (1 - 0.5 * r * r)) < 1e-3 && std::abs(v.y()) <= 0.3 + 1e-6) ++on_paraboloid;
      else if ((v.cast<double>()).norm() > 0.05) ++other;  // the point O's sphere is at the origin
    }
  EXPECT_GT(on_circle, 100u);
  EXPECT_GT(on_paraboloid, 50u);
  EXPECT_EQ(other, 0u);
}

}  // namespace
}  // namespace c3d::sim::render
