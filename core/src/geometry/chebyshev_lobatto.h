#pragma once
// Internal: polynomial interpolation on the Chebyshev-Lobatto nodes of an
// interval, with the interpolant's derivatives up to the third. Loci are
// sampled on these nodes: the interpolant of a smooth function converges
// spectrally there (no Runge oscillation), and so do its derivatives, which
// is what makes the curvature and torsion of a locus accurate.
#include <array>

namespace c3d {

/// Degree of every interpolating piece (17 nodes).
inline constexpr int kLobattoDegree = 16;
inline constexpr int kLobattoNodes = kLobattoDegree + 1;

using LobattoWeights = std::array<double, kLobattoNodes>;

/// Node j of [a, b] (j = 0 is a, j = kLobattoDegree is b).
double lobatto_node(double a, double b, int j);
/// The point halfway (in angle) between nodes j and j + 1: where the
/// interpolant is checked against the true function.
double lobatto_midpoint(double a, double b, int j);

/// Weights w[d][j] such that the d-th t-derivative of the interpolant of
/// values f_j at the nodes of [a, b] is sum_j w[d][j] f_j at t (d = 0..3).
/// Exact derivatives of the interpolating polynomial (no difference
/// quotients of samples beyond the interpolation itself).
std::array<LobattoWeights, 4> lobatto_weights(double a, double b, double t);

}  // namespace c3d
