#pragma once
// The loci whose closed forms the locus tests check and whose drags the
// locus benchmark times.

namespace c3d::test {

// A circle of radius 2 about O in the xy plane, P glued to it, M the
// midpoint of A and P: M traces the circle of radius 1 about A/2 (O + A)/2.
const char* const kMidpointCircle = R"(
{"op":"point","id":"O","at":[0,0,0]}
{"op":"point","id":"X","at":[2,0,0]}
{"op":"point","id":"Y","at":[0,2,0]}
{"op":"circle","id":"k","center":"O","point":"X","plane_point":"Y"}
{"op":"point","id":"A","at":[1,1,0.5]}
{"op":"point_on","id":"P","object":"k","t":0.3}
{"op":"midpoint","id":"M","of":["A","P"]}
{"op":"locus","id":"L","point":"M","driver":"P"}
)";

// A right-handed helix of radius r = 1 and parameter c = 0.5 about the z
// axis; its centre of curvature traces the helix of radius c^2/r = 0.25 with
// the same c: curvature R/(R^2+c^2) = 0.8, torsion c/(R^2+c^2) = 1.6.
const char* const kHelixCentre = R"(
{"op":"point","id":"O","at":[0,0,0]}
{"op":"point","id":"Z","at":[0,0,1]}
{"op":"line","id":"ax","through":["O","Z"]}
{"op":"point","id":"S","at":[1,0,0]}
{"op":"helix","id":"h","axis":"ax","point":"S","parameter":0.5,"angle":720}
{"op":"point_on","id":"P","object":"h","t":1}
{"op":"curvature_center","id":"C","curve":"h","point":"P"}
{"op":"locus","id":"L","point":"C","driver":"P"}
)";

// A unit circle about P in the plane normal to the z axis through P, P
// glued to the axis (t in [0, 2]): the circle carried along the axis sweeps
// the cylinder of radius 1 and height 2, area 4 pi.
const char* const kCarriedCircle = R"(
{"op":"point","id":"O","at":[0,0,0]}
{"op":"point","id":"Z","at":[0,0,1]}
{"op":"line","id":"g","through":["O","Z"]}
{"op":"point_on","id":"P","object":"g","t":0.2}
{"op":"point","id":"A1","at":[1,0,0]}
{"op":"point","id":"A2","at":[1,0,1]}
{"op":"line","id":"m1","through":["A1","A2"]}
{"op":"point","id":"B1","at":[0,1,0]}
{"op":"point","id":"B2","at":[0,1,1]}
{"op":"line","id":"m2","through":["B1","B2"]}
{"op":"plane_normal_to_line","id":"pi","line":"g","point":"P"}
{"op":"intersect","id":"X","of":["pi","m1"]}
{"op":"intersect","id":"Y","of":["pi","m2"]}
{"op":"circle","id":"k","center":"P","point":"X","plane_point":"Y"}
{"op":"locus_surface","id":"S","curve":"k","driver":"P","range":[0,2]}
)";

}  // namespace c3d::test
