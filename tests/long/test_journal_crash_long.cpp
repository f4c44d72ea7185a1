// The crash loop (ctest -L long): a recording process SIGKILLed at seeded
// pseudo-random moments, again and again. Each time the journal opens, passes
// PRAGMA integrity_check, verifies, holds every batch the process had
// committed, and lacks at most 100 ms of samples at the default settings.
#include <gtest/gtest.h>

#include <algorithm>

#include "journal_crash_support.h"
#include "journal_test_support.h"

namespace c3d::journal_test {
namespace {

TEST(JournalCrashLong, SurvivesSigkillAtRandomMoments) {
  TempDir dir;
  Rng rng(20261213);
  double worst = 0;
  for (int run = 0; run < 12; ++run) {
    const int after_ms = 40 + static_cast<int>(rng.below(1500));
    std::string name = "crash";
    name += std::to_string(run);
    const CrashOutcome c = record_and_kill(dir.file(name + ".sqlite"), after_ms);
    SCOPED_TRACE("run " + std::to_string(run) + ", killed after " + std::to_string(after_ms) + " ms");
    ASSERT_TRUE(c.started);
    ASSERT_EQ(c.error, "");
    EXPECT_EQ(c.integrity, "ok");
    EXPECT_TRUE(c.verify.intact) << c.verify.message;
    EXPECT_GE(c.stored, c.reported);
    // Lost: the samples the process had queued after the last stored one.
    const double lost = c.queued_t - c.last_t;
    worst = std::max(worst, lost);
    EXPECT_LE(lost, 0.1) << "lost " << lost << " s of samples";
    std::printf("run %2d: killed at %.3f s, %zu records stored (%zu reported committed), last "
                "sample queued %.3f s, stored %.3f s: %.1f ms lost\n",
                run, c.killed_at, c.stored, c.reported, c.queued_t, c.last_t, 1e3 * lost);
  }
  std::printf("worst loss: %.1f ms\n", 1e3 * worst);
}

}  // namespace
}  // namespace c3d::journal_test
