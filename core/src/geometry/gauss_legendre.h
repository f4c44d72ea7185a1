#pragma once
// Internal: the 10-point Gauss-Legendre rule on [-1, 1] (exact for
// polynomials up to degree 19), the one table of the kernel's quadratures
// (arc length, area). The rule is symmetric: nodes +-x[i] share weight w[i].
namespace c3d::detail {

inline constexpr int kGaussLegendreHalf = 5;
inline constexpr double kGaussLegendreNodes[kGaussLegendreHalf] = {
    0.1488743389816312, 0.4333953941292472, 0.6794095682990244, 0.8650633666889845, 0.9739065285171717};
inline constexpr double kGaussLegendreWeights[kGaussLegendreHalf] = {
    0.2955242247147529, 0.2692667193099963, 0.2190863625159820, 0.1494513491505806, 0.0666713443086881};

}  // namespace c3d::detail
