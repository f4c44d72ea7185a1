#pragma once
// The tracker's settings as a run's header records them ("tracker"), so that
// `c3d-ar retrack` re-runs an old session as it was tracked (a table camera
// stays a table camera, the filters keep their cutoffs) without being told
// again, and a teacher can read how a session was tracked.
#include <string>

#include <nlohmann/json.hpp>

#include "c3d/ar_runtime/rig_tracker.h"

namespace c3d::ar {

/// {"static_camera", "filter", "position_filter": {"min_cutoff", "beta",
/// "d_cutoff"}, "rotation_filter": {...}, "lost_after_frames", "filter_model"
/// ("motion_model" or "one_euro"), "motion_filter": {"still_position_q",
/// "still_rotation_q", "moving_position_q", "moving_rotation_q",
/// "steady_position_q", "steady_rotation_q", "mean_mode_time", "initial_speed", "initial_angular_speed", "position_per_axis"},
/// "corner_noise_frames", "search_missed", "display_latency_s", "pose":
/// {"max_rms_px", "refine", "border_margin_px", "outlier_tag_rms_px",
/// "candidate_tags", "use_prior"}, "detector": {"family", "quad_decimate",
/// "quad_sigma", "refine_edges", "decode_sharpening", "max_hamming"}}.
/// The detector's thread count is left out: it changes speed, not results.
/// An unbounded limit (max_rms_px, outlier_tag_rms_px) is written as null.
nlohmann::ordered_json tracker_settings_to_json(const TrackerOptions& options);

/// The settings of a header's "tracker"; a key left out keeps its default
/// (journals may come from older runtimes; but a header without
/// "filter_model" or "search_missed" was tracked with One Euro filters and
/// no search, and reads so, and a "motion_filter" without "steady_position_q"
/// and "steady_rotation_q" had no steady model: they read as 0), and a key this runtime does not
/// know is ignored (they may come from newer ones). Throws ArError naming
/// `where` and the key for a wrong type or a value out of its range (a cutoff
/// that is not positive, lost_after_frames < 1 or > 1e6, max_hamming > 2, ...).
TrackerOptions tracker_settings_from_json(const nlohmann::ordered_json& j, const std::string& where);

}  // namespace c3d::ar
