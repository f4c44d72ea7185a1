// Loci (`locus`, `locus_surface`) against closed forms: the midpoint of a
// fixed point and a point on a circle traces a circle of half the radius; the
// centre of curvature of a helix traces a helix; a point of a rolling
// construction traces a cycloid; a circle carried along a line sweeps a cylinder. Also: parts where the traced point is undefined, the
// degenerate trace, dragging, undo/redo, replays and checkpoints.
#include <cmath>

#include <Geom_Curve.hxx>
#include <gtest/gtest.h>

#include "c3d/core/construction_snapshot.h"
#include "c3d/core/errors.h"
#include "locus_scenes.h"
#include "test_helpers.h"

namespace {

using c3d::Vec3;
using c3d::test::Scene;

using c3d::test::kHelixCentre;
using c3d::test::kMidpointCircle;

// Glues a point to the locus at t and reads curvature and torsion there.
struct LocusProbe {
  double curvature, torsion;
  Vec3 point;
};
LocusProbe probe(Scene& s, const std::string& locus, double t) {
  static int n = 0;
  const std::string p = "probe" + std::to_string(++n);
  s.c.apply(nlohmann::json{{"op", "point_on"}, {"id", p}, {"object", locus}, {"t", t}});
  s.apply(R"({"op":"curvature","id":")" + p + R"(k","curve":")" + locus + R"(","point":")" + p + R"("})");
  s.apply(R"({"op":"torsion","id":")" + p + R"(t","curve":")" + locus + R"(","point":")" + p + R"("})");
  return {s.value(p + "k"), s.value(p + "t"), s.point(p)};
}

}  // namespace

TEST(Locus, MidpointOfAFixedPointAndACirclePointTracesACircleOfHalfTheRadius) {
  Scene s(kMidpointCircle);
  ASSERT_TRUE(s.defined("L")) << s.reason("L");
  const Vec3 centre(0.5, 0.5, 0.25);
  EXPECT_TRUE(s.json("L")["closed"].get<bool>());
  EXPECT_NEAR(s.num("L", "length"), 2 * M_PI, 1e-9);
  double worst_r = 0, worst_k = 0, worst_tau = 0;
  for (int i = 0; i < 24; ++i) {
    const double t = 2 * M_PI * (i + 0.37) / 24;
    const LocusProbe q = probe(s, "L", t);
    worst_r = std::max(worst_r, std::abs((q.point - centre).norm() - 1));
    EXPECT_NEAR(q.point.z(), 0.25, 1e-9);
    worst_k = std::max(worst_k, std::abs(q.curvature - 1.0));  // 2 / r, r = 2
    worst_tau = std::max(worst_tau, std::abs(q.torsion));
  }
  EXPECT_LT(worst_r, 1e-9);
  EXPECT_LT(worst_k, 1e-7);
  EXPECT_LT(worst_tau, 1e-5);
  std::printf("midpoint circle: radius error %.3g, curvature error %.3g, torsion %.3g\n", worst_r,
              worst_k, worst_tau);
}

TEST(Locus, CentreOfCurvatureOfAHelixTracesAHelixWithKnownCurvatureAndTorsion) {
  Scene s(kHelixCentre);
  ASSERT_TRUE(s.defined("L")) << s.reason("L");
  double worst_pos = 0, worst_k = 0, worst_tau = 0;
  for (int i = 0; i < 16; ++i) {
    const double t = 4 * M_PI * (i + 0.5) / 16;
    const LocusProbe q = probe(s, "L", t);
    const Vec3 expected(-0.25 * std::cos(t), -0.25 * std::sin(t), 0.5 * t);
    worst_pos = std::max(worst_pos, (q.point - expected).norm());
    worst_k = std::max(worst_k, std::abs(q.curvature - 0.8));
    worst_tau = std::max(worst_tau, std::abs(q.torsion - 1.6));
  }
  EXPECT_LT(worst_pos, 1e-7);
  EXPECT_LT(worst_k, 1e-6);
  EXPECT_LT(worst_tau, 1e-5);
  std::printf("helix centre: position error %.3g, curvature error %.3g, torsion error %.3g\n",
              worst_pos, worst_k, worst_tau);
}

// Rolling without rotation ops: the end P of a helix of radius r = 2 about
// the -z axis, started at (0, -r, 0) with c = r, is (-r sin a, -r cos a, -r a)
// while its angle a runs. Its height gives the distance rolled, s = r a: the
// plane z = -s through P meets the line along (1, 0, -1) at (s, 0, -s), and the
// plane x = s through that point meets the line y = r of the xy plane at
// C = (s, r, 0). P dropped onto the xy plane is (-r sin a, -r cos a, 0), and
// the midpoint of it and C is the cycloid of rolling radius R = r/2:
// (R (a - sin a), R (1 - cos a), 0), curvature 1 / (4 R |sin(a/2)|), torsion 0.
// The frame both rolling constructions stand on: the ground line g (x), the
// helix h about the -z axis, the diagonal along (1, 0, -1) and the line y = r.
const char* const kRollingFrame = R"(
{"op":"point","id":"O","at":[0,0,0]}
{"op":"point","id":"X1","at":[1,0,0]}
{"op":"line","id":"g","through":["O","X1"]}
{"op":"point","id":"Zm","at":[0,0,-1]}
{"op":"line","id":"ax","through":["O","Zm"]}
{"op":"point","id":"S","at":[0,-2,0]}
{"op":"helix","id":"h","axis":"ax","point":"S","parameter":2,"angle":720}
{"op":"point","id":"D","at":[1,0,-1]}
{"op":"line","id":"diag","through":["O","D"]}
{"op":"point","id":"R1","at":[0,2,0]}
{"op":"point","id":"R2","at":[1,2,0]}
{"op":"line","id":"top","through":["R1","R2"]}
)";

const std::string kRollingCycloid = std::string(kRollingFrame) + R"(
{"op":"point","id":"Y1","at":[0,1,0]}
{"op":"plane","id":"ground","through":["O","X1","Y1"]}
{"op":"point_on","id":"P","object":"h","t":1e6}
{"op":"plane_normal_to_line","id":"lev","line":"ax","point":"P"}
{"op":"intersect","id":"E","of":["lev","diag"]}
{"op":"plane_normal_to_line","id":"nT","line":"g","point":"E"}
{"op":"intersect","id":"C","of":["nT","top"]}
{"op":"line_normal_to_plane","id":"drop","plane":"ground","point":"P"}
{"op":"intersect","id":"Pg","of":["drop","ground"]}
{"op":"midpoint","id":"M","of":["C","Pg"]}
{"op":"locus","id":"L","point":"M","driver":"h","range":[10,710]}
)";

TEST(Locus, APointOfARollingConstructionTracesACycloid) {
  Scene s(kRollingCycloid);
  ASSERT_TRUE(s.defined("L")) << s.reason("L");
  const double R = 1;
  const auto cycloid = [R](double a) { return Vec3(R * (a - std::sin(a)), R * (1 - std::cos(a)), 0); };
  const double a0 = 10 * M_PI / 180, a1 = 710 * M_PI / 180;
  EXPECT_VEC_NEAR(s.vec("L", "start"), cycloid(a0), 1e-9);
  EXPECT_VEC_NEAR(s.vec("L", "end"), cycloid(a1), 1e-9);
  // Length of an arch between a0 and a1: 8 R over each whole arch, less the
  // ends' 4 R (1 - cos(a/2)) pieces.
  const double cut = 4 * R * (1 - std::cos(a0 / 2));
  const double length_error = std::abs(s.num("L", "length") - (16 * R - 2 * cut));
  EXPECT_LT(length_error, 1e-7);
  // Twelve probes on each arch, from 30 to 330 degrees past its cusp.
  double worst_pos = 0, worst_k = 0, worst_tau = 0;
  for (int arch = 0; arch < 2; ++arch)
    for (int i = 0; i < 12; ++i) {
      const double deg = 360 * arch + 30 + 300 * (i + 0.37) / 12, a = deg * M_PI / 180;
      const LocusProbe q = probe(s, "L", deg);
      worst_pos = std::max(worst_pos, (q.point - cycloid(a)).norm());
      const double kappa = 1 / (4 * R * std::abs(std::sin(a / 2)));
      worst_k = std::max(worst_k, std::abs(q.curvature - kappa) / kappa);
      worst_tau = std::max(worst_tau, std::abs(q.torsion));
    }
  EXPECT_LT(worst_pos, 1e-7);
  EXPECT_LT(worst_k, 1e-6);
  EXPECT_LT(worst_tau, 1e-5);
  std::printf("rolling cycloid: position error %.3g, relative curvature error %.3g, torsion %.3g, "
              "length error %.3g\n", worst_pos, worst_k, worst_tau, length_error);
  // Towards the cusp at 360 degrees the speed vanishes like |sin(a/2)| and
  // the curvature grows like its inverse, and so does its error relative to
  // the speed. A search sample sits on the cusp: locating a point there must
  // still find its own side.
  for (double off : {20.0, 10.0, 5.0, 2.0, 1.0, 0.1}) {
    const double deg = 360 - off, a = deg * M_PI / 180;
    const double kappa = 1 / (4 * R * std::abs(std::sin(a / 2)));
    const LocusProbe q = probe(s, "L", deg);
    EXPECT_LT((q.point - cycloid(a)).norm(), 1e-7) << off;
    EXPECT_LT(std::abs(q.curvature - kappa) / kappa, 1e-5) << off;
    std::printf("rolling cycloid %g degrees before the cusp: curvature %.6g, relative error %.3g\n", off,
                q.curvature, std::abs(q.curvature - kappa) / kappa);
  }
}

// The same rolling, driven as a student would drive it: T runs along the
// ground line (x = s), the plane x = s through T meets the diagonal at
// (s, 0, -s), the level plane z = -s through that point cuts the helix at
// its point of angle a = s / r, and the projection of that point onto the
// ground (a point, though `project` is declared a curve) and C give M.
const std::string kGroundDrivenCycloid = std::string(kRollingFrame) + R"(
{"op":"point_on","id":"T","object":"g","t":3}
{"op":"plane_normal_to_line","id":"nT","line":"g","point":"T"}
{"op":"intersect","id":"E","of":["nT","diag"]}
{"op":"plane_normal_to_line","id":"lev","line":"ax","point":"E"}
{"op":"intersect","id":"P","of":["h","lev"]}
{"op":"intersect","id":"C","of":["nT","top"]}
{"op":"project","id":"Pg","object":"P","onto":"xy"}
{"op":"midpoint","id":"M","of":["C","Pg"]}
)";

TEST(Locus, APointOfARollingConstructionDrivenAlongTheGroundTracesACycloid) {
  const double r = 2, R = 1;
  const auto cycloid = [R](double a) { return Vec3(R * (a - std::sin(a)), R * (1 - std::cos(a)), 0); };
  const double s0 = r * 10 * M_PI / 180, s1 = r * 710 * M_PI / 180;
  Scene s(kGroundDrivenCycloid + R"({"op":"locus","id":"L","point":"M","driver":"T","range":[)" +
          std::to_string(s0) + "," + std::to_string(s1) + "]}");
  ASSERT_TRUE(s.defined("M")) << s.reason("M") << s.reason("P");
  EXPECT_VEC_NEAR(s.point("M"), cycloid(3 / r), 1e-13);
  ASSERT_TRUE(s.defined("L")) << s.reason("L");
  double worst_pos = 0, worst_k = 0;
  for (int arch = 0; arch < 2; ++arch)
    for (int i = 0; i < 12; ++i) {
      const double a = (360 * arch + 30 + 300 * (i + 0.37) / 12) * M_PI / 180;
      const LocusProbe q = probe(s, "L", r * a);
      worst_pos = std::max(worst_pos, (q.point - cycloid(a)).norm());
      const double kappa = 1 / (4 * R * std::abs(std::sin(a / 2)));
      worst_k = std::max(worst_k, std::abs(q.curvature - kappa) / kappa);
    }
  EXPECT_LT(worst_pos, 1e-7);
  EXPECT_LT(worst_k, 1e-6);
  std::printf("ground-driven rolling cycloid: position error %.3g, relative curvature error %.3g\n", worst_pos,
              worst_k);
  // Dragging T drags the whole rolling construction along.
  s.apply(R"({"op":"move","id":"T","to":[7,0,0]})");
  EXPECT_VEC_NEAR(s.point("M"), cycloid(7 / r), 1e-12);
}

TEST(Locus, PartsWhereTheTracedPointIsUndefinedAreSeparate) {
  // The line from O through P meets the sphere about (0, 1.5, 0) of radius
  // 0.3 only while P is within asin(0.2) of the y axis: near t = pi/2 and
  // (the same line) near t = 3 pi / 2.
  Scene s(std::string(kMidpointCircle) + R"(
{"op":"point_on","id":"P2","object":"k","t":1.5}
{"op":"point","id":"SC","at":[0,1.5,0]}
{"op":"sphere","id":"sp","center":"SC","radius":0.3}
{"op":"line","id":"OP","through":["O","P2"]}
{"op":"intersect","id":"Q","of":["OP","sp"]}
{"op":"locus","id":"LQ","point":"Q","driver":"P2"}
{"op":"locus","id":"LQ1","point":"Q","driver":"P2","index":1}
)");
  ASSERT_TRUE(s.defined("LQ")) << s.reason("LQ");
  ASSERT_TRUE(s.defined("LQ1")) << s.reason("LQ1");
  const std::string before = s.hash();
  // Where the line misses the sphere, Q is undefined; the locus stays.
  s.apply(R"({"op":"move","id":"P2","to":[2,0,0]})");
  EXPECT_FALSE(s.defined("Q"));
  EXPECT_TRUE(s.defined("LQ")) << s.reason("LQ");
  s.apply(R"({"op":"undo"})");
  EXPECT_EQ(s.hash(), before);
  const double d = std::asin(0.2), touch = std::sqrt(1.5 * 1.5 - 0.09);
  // Each part runs between the two tangent points from O.
  for (const char* id : {"LQ", "LQ1"}) {
    EXPECT_FALSE(s.json(id)["closed"].get<bool>());
    for (const char* end : {"start", "end"}) {
      const Vec3 e = s.vec(id, end);
      EXPECT_NEAR(e.norm(), touch, 1e-3) << id << " " << end;
      EXPECT_NEAR(std::abs(std::atan2(e.x(), std::abs(e.y()))), d, 1e-3) << id << " " << end;
    }
  }
}

TEST(Locus, APointThatDoesNotDependOnTheDriverIsRejected) {
  Scene s(kMidpointCircle);
  try {
    s.apply(R"({"op":"locus","id":"bad","point":"A","driver":"P"})");
    FAIL() << "accepted a locus of a point that does not depend on the driver";
  } catch (const c3d::CommandError& e) {
    EXPECT_NE(std::string(e.what()).find("'A' does not depend on 'P'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(s.c.find("bad"));
  // A free point cannot run.
  EXPECT_THROW(s.apply(R"({"op":"locus","id":"bad","point":"M","driver":"A"})"), c3d::CommandError);
  // A glued point on a line needs a range.
  Scene line(R"(
{"op":"point","id":"O","at":[0,0,0]}
{"op":"point","id":"Z","at":[0,0,1]}
{"op":"line","id":"g","through":["O","Z"]}
{"op":"point_on","id":"P","object":"g","t":0}
{"op":"point","id":"A","at":[1,0,0]}
{"op":"midpoint","id":"M","of":["A","P"]}
)");
  EXPECT_THROW(line.apply(R"({"op":"locus","point":"M","driver":"P"})"), c3d::CommandError);
  line.apply(R"({"op":"locus","id":"L","point":"M","driver":"P","range":[0,2]})");
  EXPECT_NEAR(line.num("L", "length"), 1.0, 1e-12);
  // The support is the kernel's: another list is rejected.
  EXPECT_THROW(line.apply(R"({"op":"locus","point":"M","driver":"P","range":[0,2],"support":["A"]})"),
               c3d::CommandError);
}

TEST(Locus, DraggingAnInputMovesTheLocusAndUndoRedoRestoreIt) {
  Scene s(kMidpointCircle);
  const std::string before = s.hash();
  s.apply(R"({"op":"move","id":"A","to":[-1,0,0],"drag":"d1"})");
  s.apply(R"({"op":"move","id":"A","to":[-2,0,0],"drag":"d1"})");
  const std::string after = s.hash();
  EXPECT_NE(before, after);
  // The traced circle is now about (-1, 0, 0), radius 1.
  const c3d::BBox box = c3d::as_curve(s.value_of("L"))->cached_bbox();
  EXPECT_VEC_NEAR(box.min, Vec3(-2, -1, 0), 1e-6);
  EXPECT_VEC_NEAR(box.max, Vec3(0, 1, 0), 1e-6);
  // Dragging the driver leaves the locus where it is.
  s.apply(R"({"op":"move","id":"P","to":[0,-5,0]})");
  const c3d::BBox box2 = c3d::as_curve(s.value_of("L"))->cached_bbox();
  EXPECT_VEC_NEAR(box2.min, box.min, 1e-12);
  s.apply(R"({"op":"undo"})");
  EXPECT_EQ(s.hash(), after);
  s.apply(R"({"op":"undo"})");
  EXPECT_EQ(s.hash(), before);
  s.apply(R"({"op":"redo"})");
  EXPECT_EQ(s.hash(), after);
}

TEST(Locus, ReplaysAndCheckpointsAreBitExact) {
  Scene a(kMidpointCircle), b(kMidpointCircle);
  EXPECT_EQ(a.hash(), b.hash());
  a.apply(R"({"op":"move","id":"A","to":[0.2,0.1,0.3]})");
  b.apply(R"({"op":"move","id":"A","to":[0.2,0.1,0.3]})");
  EXPECT_EQ(a.hash(), b.hash());
  c3d::Construction r;
  auto snapshot = c3d::ConstructionSnapshot::restore(r, c3d::ConstructionSnapshot::capture(a.c));
  EXPECT_EQ(c3d::state_hash(r), a.hash());
  snapshot.prepare(nlohmann::json::parse(R"({"op":"undo"})"));
  r.apply(nlohmann::json::parse(R"({"op":"undo"})"));
  a.apply(R"({"op":"undo"})");
  EXPECT_EQ(c3d::state_hash(r), a.hash());
}

TEST(LocusSurface, ACircleCarriedAlongALineSweepsACylinder) {
  Scene s(c3d::test::kCarriedCircle);
  ASSERT_TRUE(s.defined("S")) << s.reason("S");
  EXPECT_NEAR(s.num("S", "area"), 4 * M_PI, 1e-6);
  double worst = 0;
  for (int i = 0; i < 8; ++i) {
    const double a = 2 * M_PI * (i + 0.3) / 8, z = 0.1 + 0.23 * i;
    const std::string q = "q" + std::to_string(i);
    s.apply(R"({"op":"point_on","id":")" + q + R"(","object":"S","near":[)" +
            std::to_string(1.3 * std::cos(a)) + "," + std::to_string(1.3 * std::sin(a)) + "," +
            std::to_string(z) + "]}");
    EXPECT_NEAR(s.point(q).head<2>().norm(), 1.0, 1e-9);
    s.apply(R"({"op":"principal_curvatures","id":")" + q + R"(c","surface":"S","point":")" + q + R"("})");
    const double k1 = s.num(q + "c", "k1"), k2 = s.num(q + "c", "k2");
    // k1 >= k2; with either orientation of the normal one is +-1, the other 0.
    const double big = std::abs(k1) > std::abs(k2) ? k1 : k2, small = std::abs(k1) > std::abs(k2) ? k2 : k1;
    worst = std::max({worst, std::abs(std::abs(big) - 1), std::abs(small)});
  }
  EXPECT_LT(worst, 1e-7);
  std::printf("cylinder: principal curvature error %.3g\n", worst);
}

TEST(Locus, AnAngleDriverRunsItsRangeInDegrees) {
  // P is glued to the end of the helix (a parameter beyond it is clamped), so
  // while the helix's angle runs, P traces the helix itself: radius 1, c = 0.5,
  // curvature r/(r^2+c^2) = 0.8, torsion c/(r^2+c^2) = 0.4.
  Scene s(R"(
{"op":"point","id":"O","at":[0,0,0]}
{"op":"point","id":"Z","at":[0,0,1]}
{"op":"line","id":"ax","through":["O","Z"]}
{"op":"point","id":"S","at":[1,0,0]}
{"op":"helix","id":"h","axis":"ax","point":"S","parameter":0.5,"angle":360}
{"op":"point_on","id":"P","object":"h","t":1e6}
)");
  EXPECT_THROW(s.apply(R"({"op":"locus","point":"P","driver":"h"})"), c3d::CommandError);  // no range
  s.apply(R"({"op":"locus","id":"L","point":"P","driver":"h","range":[90,720]})");
  ASSERT_TRUE(s.defined("L")) << s.reason("L");
  EXPECT_VEC_NEAR(s.vec("L", "start"), Vec3(0, 1, 0.25 * M_PI), 1e-9);
  EXPECT_VEC_NEAR(s.vec("L", "end"), Vec3(1, 0, 2 * M_PI), 1e-9);
  for (double deg : {100.0, 333.3, 700.0}) {
    const LocusProbe q = probe(s, "L", deg);
    EXPECT_NEAR(q.point.head<2>().norm(), 1.0, 1e-9);
    EXPECT_NEAR(q.point.z(), 0.5 * deg * M_PI / 180, 1e-9);
    EXPECT_NEAR(q.curvature, 0.8, 1e-7);
    EXPECT_NEAR(q.torsion, 0.4, 1e-6);
  }
}

TEST(Locus, ItsOpenCascadeCurveForDisplayAndExportFollowsItAlsoWhenClosed) {
  // A closed locus once failed here: OCCT's periodic interpolation takes one
  // parameter more than points.
  Scene s(kMidpointCircle);
  const auto occt = c3d::as_curve(s.value_of("L"))->to_occt();
  ASSERT_FALSE(occt.IsNull());
  const double a = occt->FirstParameter(), b = occt->LastParameter();
  double worst = 0;
  for (int i = 0; i <= 200; ++i) {
    const gp_Pnt p = occt->Value(a + (b - a) * i / 200);
    worst = std::max(worst, std::abs(std::hypot(p.X() - 0.5, p.Y() - 0.5) - 1) + std::abs(p.Z() - 0.25));
  }
  EXPECT_LT(worst, 1e-5);
  std::printf("OCCT form of the midpoint circle: largest distance from the circle %.3g\n", worst);
}

TEST(Locus, IntersectsLikeAnyCurve) {
  // The plane x = 0.5 through the traced circle's centre meets it at
  // (0.5, 0.5 +- 1, 0.25).
  Scene s(std::string(kMidpointCircle) + R"(
{"op":"point","id":"E1","at":[0.5,0,0]}
{"op":"point","id":"E2","at":[0.5,1,0]}
{"op":"point","id":"E3","at":[0.5,0,1]}
{"op":"plane","id":"E","through":["E1","E2","E3"]}
{"op":"intersect","id":"I0","of":["L","E"]}
{"op":"intersect","id":"I1","of":["L","E"],"index":1}
)");
  ASSERT_TRUE(s.defined("I0")) << s.reason("I0");
  ASSERT_TRUE(s.defined("I1")) << s.reason("I1");
  Vec3 a = s.point("I0"), b = s.point("I1");
  if (a.y() > b.y()) std::swap(a, b);
  EXPECT_VEC_NEAR(a, Vec3(0.5, -0.5, 0.25), 1e-9);
  EXPECT_VEC_NEAR(b, Vec3(0.5, 1.5, 0.25), 1e-9);
}
