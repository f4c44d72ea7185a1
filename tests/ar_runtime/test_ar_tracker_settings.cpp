// The tracker settings a run's header records (tracker_settings.h): every
// field round-trips, keys left out keep their defaults, unbounded limits are
// null, and a wrong value is an error naming its key.
#include <limits>

#include <gtest/gtest.h>

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/tracker_settings.h"

namespace c3d::ar {
namespace {

TrackerOptions unusual() {
  TrackerOptions o;
  o.static_camera = true;
  o.filter = false;
  o.position_filter = {0.7, 12.5, 2.0};
  o.rotation_filter = {0.9, 3.0, 1.5};
  o.lost_after_frames = 7;
  o.filter_model = FilterModel::OneEuro;
  o.motion_filter = {2e-6, 3e-4, 4.0, 90.0, 0.25, 1.5, 2.5};
  o.corner_noise_frames = 12;
  o.search_missed = false;
  o.display_latency_s = 0.045;
  o.pose.max_rms_px = 3.5;
  o.pose.refine = false;
  o.pose.border_margin_px = 4;
  o.pose.outlier_tag_rms_px = 1.25;
  o.pose.candidate_tags = 3;
  o.pose.use_prior = false;
  o.detector.family = "tag25h9";
  o.detector.quad_decimate = 1.5f;
  o.detector.quad_sigma = 0.8f;
  o.detector.refine_edges = false;
  o.detector.decode_sharpening = 0.5;
  o.detector.max_hamming = 0;
  return o;
}

TEST(ArTrackerSettings, EveryFieldRoundTrips) {
  const TrackerOptions o = unusual();
  const auto j = tracker_settings_to_json(o);
  const TrackerOptions r = tracker_settings_from_json(j, "h");
  EXPECT_EQ(tracker_settings_to_json(r).dump(), j.dump());
  EXPECT_TRUE(r.static_camera);
  EXPECT_FALSE(r.filter);
  EXPECT_EQ(r.position_filter.beta, 12.5);
  EXPECT_EQ(r.rotation_filter.d_cutoff, 1.5);
  EXPECT_EQ(r.lost_after_frames, 7);
  EXPECT_EQ(r.filter_model, FilterModel::OneEuro);
  EXPECT_EQ(r.motion_filter.moving_rotation_q, 90.0);
  EXPECT_EQ(r.motion_filter.mean_mode_time, 0.25);
  EXPECT_EQ(r.corner_noise_frames, 12);
  EXPECT_FALSE(r.search_missed);
  EXPECT_EQ(r.display_latency_s, 0.045);
  EXPECT_EQ(r.pose.candidate_tags, 3);
  EXPECT_FALSE(r.pose.use_prior);
  EXPECT_EQ(r.pose.outlier_tag_rms_px, 1.25);
  EXPECT_EQ(r.detector.family, "tag25h9");
  EXPECT_EQ(r.detector.quad_decimate, 1.5f);
  EXPECT_EQ(r.detector.max_hamming, 0);
}

TEST(ArTrackerSettings, KeysLeftOutKeepTheirDefaults) {
  // But for the filter model and the search: a header without them was
  // written by a runtime with One Euro filters and no search.
  TrackerOptions defaults;
  defaults.filter_model = FilterModel::OneEuro;
  defaults.search_missed = false;
  const TrackerOptions r = tracker_settings_from_json(nlohmann::ordered_json::parse(R"({"static_camera": true})"), "h");
  EXPECT_TRUE(r.static_camera);
  EXPECT_EQ(r.filter_model, FilterModel::OneEuro);
  auto expected = defaults;
  expected.static_camera = true;
  EXPECT_EQ(tracker_settings_to_json(r).dump(), tracker_settings_to_json(expected).dump());
  EXPECT_EQ(tracker_settings_to_json(tracker_settings_from_json(nlohmann::ordered_json::object(), "h")).dump(),
            tracker_settings_to_json(defaults).dump());
}

TEST(ArTrackerSettings, TodaysDefaultsAreTheMotionModelWithTheSearch) {
  const TrackerOptions r = tracker_settings_from_json(tracker_settings_to_json(TrackerOptions{}), "h");
  EXPECT_EQ(r.filter_model, FilterModel::MotionModel);
  EXPECT_TRUE(r.search_missed);
  EXPECT_EQ(tracker_settings_to_json(TrackerOptions{})["filter_model"], "motion_model");
}

TEST(ArTrackerSettings, AMotionFilterRecordedWithoutTheSteadyModelReadsWithout) {
  // Today's settings carry the steady model's noise; a header written before
  // it (the two-model filter) lacks the keys and is re-tracked as it was.
  const auto today = tracker_settings_to_json(TrackerOptions{});
  EXPECT_EQ(tracker_settings_from_json(today, "h").motion_filter.steady_position_q,
            TrackerOptions{}.motion_filter.steady_position_q);
  EXPECT_GT(TrackerOptions{}.motion_filter.steady_position_q, 0);
  auto before = today;
  before["motion_filter"].erase("steady_position_q");
  before["motion_filter"].erase("steady_rotation_q");
  before["motion_filter"].erase("position_per_axis");
  const TrackerOptions r = tracker_settings_from_json(before, "h");
  EXPECT_EQ(r.motion_filter.steady_position_q, 0);
  EXPECT_EQ(r.motion_filter.steady_rotation_q, 0);
  EXPECT_EQ(r.motion_filter.moving_position_q, TrackerOptions{}.motion_filter.moving_position_q);
  // Nor had it models per axis of the position, which today's settings name.
  EXPECT_FALSE(r.motion_filter.position_per_axis);
  auto per_axis = today;
  per_axis["motion_filter"]["position_per_axis"] = true;
  EXPECT_TRUE(tracker_settings_from_json(per_axis, "h").motion_filter.position_per_axis);
}

TEST(ArTrackerSettings, UnboundedLimitsAreWrittenAndReadAsNull) {
  TrackerOptions o;
  o.pose.outlier_tag_rms_px = std::numeric_limits<double>::infinity();
  const auto j = tracker_settings_to_json(o);
  EXPECT_TRUE(j["pose"]["outlier_tag_rms_px"].is_null());
  EXPECT_EQ(tracker_settings_from_json(j, "h").pose.outlier_tag_rms_px, std::numeric_limits<double>::infinity());
}

TEST(ArTrackerSettings, AWrongValueIsAnErrorNamingItsKey) {
  const std::pair<const char*, const char*> cases[] = {
      {R"([1, 2])", "h: must be an object"},
      {R"({"filter": 1})", "h.filter: must be true or false"},
      {R"({"lost_after_frames": 0})", "h.lost_after_frames: must be at least 1"},
      {R"({"lost_after_frames": 2.5})", "h.lost_after_frames: must be an integer"},
      {R"({"position_filter": {"min_cutoff": 0}})", "h.position_filter.min_cutoff: must be more than 0"},
      {R"({"rotation_filter": {"beta": "fast"}})", "h.rotation_filter.beta: must be a number"},
      {R"({"pose": {"candidate_tags": 0}})", "h.pose.candidate_tags: must be at least 1"},
      {R"({"pose": {"max_rms_px": -2}})", "h.pose.max_rms_px: must be more than 0"},
      {R"({"pose": 3})", "h.pose: must be an object"},
      {R"({"detector": {"quad_decimate": 0.5}})", "h.detector.quad_decimate: must be at least 1"},
      {R"({"detector": {"family": 36}})", "h.detector.family: must be a string"},
      // Values from a student's file beyond their types: refused, never cast.
      {R"({"lost_after_frames": 1e300})", "h.lost_after_frames: must be at most 1e+06"},
      {R"({"detector": {"quad_decimate": 1e300}})", "h.detector.quad_decimate: must be at most 64"},
      {R"({"detector": {"max_hamming": 3}})", "h.detector.max_hamming: must be at most 2"},
      {R"({"pose": {"candidate_tags": 4294967297}})", "h.pose.candidate_tags: must be at most 1000"},
      {R"({"position_filter": {"beta": 1e40}})", "h.position_filter.beta: must be at most 1e+09"},
      {R"({"filter_model": "kalman"})", "h.filter_model: must be \"one_euro\" or \"motion_model\""},
      {R"({"motion_filter": {"moving_position_q": 0}})", "h.motion_filter.moving_position_q: must be more than 0"},
      {R"({"motion_filter": {"mean_mode_time": "long"}})", "h.motion_filter.mean_mode_time: must be a number"},
      {R"({"motion_filter": {"steady_position_q": -1}})", "h.motion_filter.steady_position_q: must be at least 0"},
      {R"({"corner_noise_frames": 0.5})", "h.corner_noise_frames: must be at least 1"},
      {R"({"search_missed": "yes"})", "h.search_missed: must be true or false"},
      {R"({"display_latency_s": -0.01})", "h.display_latency_s: must be at least 0"},
  };
  for (const auto& [text, message] : cases) {
    try {
      tracker_settings_from_json(nlohmann::ordered_json::parse(text), "h");
      ADD_FAILURE() << text << " was accepted";
    } catch (const ArError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << text << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace c3d::ar
