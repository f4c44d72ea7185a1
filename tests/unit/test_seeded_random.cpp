// The seeded generator: SplitMix64's published sequence, streams and forks
// that are reproducible and independent, and the distributions' moments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

#include "c3d/core/seeded_random.h"

namespace {

using c3d::SeededRandom;

TEST(SeededRandom, GivesSplitMix64sReferenceSequence) {
  // Vigna's splitmix64.c from seed 1234567.
  SeededRandom r(1234567);
  EXPECT_EQ(r.next(), 6457827717110365317ULL);
  EXPECT_EQ(r.next(), 3203168211198807973ULL);
  EXPECT_EQ(r.next(), 9817491932198370423ULL);
}

TEST(SeededRandom, AStreamIsTheSeedXoredAndForksKeepIt) {
  const uint64_t stream = 0x6a09e667f3bcc909ULL;
  SeededRandom a(42, stream), b(42 ^ stream);
  EXPECT_EQ(a.next(), b.next());
  SeededRandom c(42, stream), d(42, stream);
  SeededRandom fc = c.fork(1), fd = d.fork(1), fe = SeededRandom(42, stream).fork(2);
  const uint64_t x = fc.next();
  EXPECT_EQ(x, fd.next());
  EXPECT_NE(x, fe.next());
  // A fork is seeded from its parent's next number, salted, in the parent's stream.
  SeededRandom p(42, stream);
  const uint64_t seed = p.next() ^ (1 * 0xd1b54a32d192ed03ULL);
  EXPECT_EQ(x, SeededRandom(seed, stream).next());
}

TEST(SeededRandom, SameSeedSameNumbersAndAStandardNormal) {
  SeededRandom a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
  SeededRandom r(7);
  double sum = 0, sum2 = 0, lo = 1, hi = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    sum += z;
    sum2 += z * z;
    const double u = r.uniform();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_NEAR(sum / n, 0, 0.01);
  EXPECT_NEAR(sum2 / n, 1, 0.01);
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
}

TEST(SeededRandom, BelowAndTheBallStayInRange) {
  SeededRandom r(3);
  EXPECT_EQ(r.below(0), 0u);
  std::size_t seen[5] = {};
  for (int i = 0; i < 5000; ++i) ++seen[r.below(5)];
  for (std::size_t k : seen) EXPECT_GT(k, 900u);
  for (int i = 0; i < 1000; ++i) {
    const double u = r.uniform(-2, 3);
    EXPECT_GE(u, -2.0);
    EXPECT_LT(u, 3.0);
    EXPECT_LE(r.in_ball(0.5).norm(), 0.5);
  }
}

}  // namespace
