// The number formatter: %g's text at every precision the tree uses (printf
// beside to_chars), and the shortest text that reads back exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "c3d/core/number_text.h"
#include "c3d/core/seeded_random.h"

namespace {

std::string printf_g(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

TEST(NumberText, IsPrintfsGAtEveryPrecisionUsed) {
  const double samples[] = {0.0,     -0.0,    0.25,     86400, 1e9,    0.1,
                            1.0 / 3, -2.5e-7, 123456.5, 1e21,  5e-324, std::numeric_limits<double>::max(),
                            M_PI};
  for (int digits : {3, 6, 17})
    for (double v : samples) EXPECT_EQ(c3d::number_text(v, digits), printf_g(v, digits)) << v << " " << digits;
  c3d::SeededRandom r(5);
  for (int i = 0; i < 2000; ++i) {
    const double v = (r.uniform() - 0.5) * std::pow(10.0, r.uniform(-12, 12));
    for (int digits : {3, 6, 17}) ASSERT_EQ(c3d::number_text(v, digits), printf_g(v, digits)) << v;
  }
  EXPECT_EQ(c3d::number_text(0.25), "0.25");
  EXPECT_EQ(c3d::number_text(1e9), "1e+09");
  EXPECT_EQ(c3d::number_text(std::numeric_limits<double>::infinity()), "inf");
}

TEST(NumberText, RoundTripTextIsShortestAndReadsBack) {
  EXPECT_EQ(c3d::round_trip_text(0.1), "0.1");
  EXPECT_EQ(c3d::round_trip_text(1.25), "1.25");
  EXPECT_EQ(c3d::round_trip_text(1e300), "1e+300");
  c3d::SeededRandom r(9);
  for (int i = 0; i < 2000; ++i) {
    const double v = (r.uniform() - 0.5) * std::pow(10.0, r.uniform(-30, 30));
    const std::string s = c3d::round_trip_text(v);
    EXPECT_EQ(std::stod(s), v) << s;
    EXPECT_LE(s.size(), c3d::number_text(v, 17).size()) << s;
  }
}

}  // namespace
