#pragma once
// GoogleTest assertions on vectors that report both vectors and the distance.
#include <gtest/gtest.h>

#include "c3d/core/vec.h"

namespace c3d::test {

inline ::testing::AssertionResult near(const Vec3& a, const Vec3& b, double tol) {
  const double d = (a - b).norm();
  if (d <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "[" << a.transpose() << "] vs [" << b.transpose()
                                       << "]: distance " << d << " > " << tol;
}

}  // namespace c3d::test
