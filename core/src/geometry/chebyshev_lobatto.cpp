#include "geometry/chebyshev_lobatto.h"

#include <cmath>

namespace c3d {

namespace {

constexpr int N = kLobattoDegree;

/// Node j in [-1, 1], running from -1 (j = 0) to 1 (j = N).
double unit_node(int j) { return -std::cos(M_PI * j / N); }

/// M[k][j]: Chebyshev coefficient k of the interpolant of the j-th unit
/// vector of node values (the DCT-I on the Lobatto nodes).
struct CoefficientMatrix {
  double m[N + 1][N + 1];
  CoefficientMatrix() {
    for (int k = 0; k <= N; ++k)
      for (int j = 0; j <= N; ++j) {
        // x_j = -cos(pi j / N) = cos(pi (N - j) / N): T_k(x_j) = cos(pi k (N - j) / N).
        double c = (2.0 / N) * std::cos(M_PI * k * (N - j) / N);
        if (j == 0 || j == N) c *= 0.5;
        if (k == 0 || k == N) c *= 0.5;
        m[k][j] = c;
      }
  }
};

const CoefficientMatrix& coefficient_matrix() {
  static const CoefficientMatrix m;
  return m;
}

}  // namespace

double lobatto_node(double a, double b, int j) {
  if (j == 0) return a;
  if (j == N) return b;
  return a + 0.5 * (unit_node(j) + 1) * (b - a);
}

double lobatto_midpoint(double a, double b, int j) {
  const double x = -std::cos(M_PI * (j + 0.5) / N);
  return a + 0.5 * (x + 1) * (b - a);
}

std::array<LobattoWeights, 4> lobatto_weights(double a, double b, double t) {
  const double x = 2 * (t - a) / (b - a) - 1, scale = 2 / (b - a);
  // T_k and its first three x-derivatives by the three-term recurrence
  // T_{k+1} = 2x T_k - T_{k-1}, differentiated d times:
  // T_{k+1}^(d) = 2x T_k^(d) + 2d T_k^(d-1) - T_{k-1}^(d).
  double T[4][N + 1] = {};
  T[0][0] = 1;
  T[0][1] = x;
  T[1][1] = 1;
  for (int k = 1; k < N; ++k)
    for (int d = 0; d < 4; ++d)
      T[d][k + 1] = 2 * x * T[d][k] + (d > 0 ? 2 * d * T[d - 1][k] : 0.0) - T[d][k - 1];
  const CoefficientMatrix& M = coefficient_matrix();
  std::array<LobattoWeights, 4> w{};
  double factor = 1;
  for (int d = 0; d < 4; ++d, factor *= scale)
    for (int j = 0; j <= N; ++j) {
      double s = 0;
      for (int k = 0; k <= N; ++k) s += T[d][k] * M.m[k][j];
      w[d][j] = s * factor;
    }
  return w;
}

}  // namespace c3d
