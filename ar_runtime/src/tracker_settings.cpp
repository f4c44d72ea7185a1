#include "c3d/ar_runtime/tracker_settings.h"

#include <cmath>
#include <limits>
#include <type_traits>

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/core/number_text.h"

namespace c3d::ar {
namespace {

nlohmann::ordered_json limit_json(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(); }

nlohmann::ordered_json filter_json(const OneEuroParams& p) {
  return {{"min_cutoff", p.min_cutoff}, {"beta", p.beta}, {"d_cutoff", p.d_cutoff}};
}

/// Far beyond any sensible setting, and well inside a double's and a float's range.
constexpr double kLarge = 1e9;

/// Reads the keys of one JSON object into settings, each with its check.
class Fields {
 public:
  Fields(const nlohmann::ordered_json& j, std::string where) : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) throw ArError(where_ + ": must be an object");
  }
  const nlohmann::ordered_json* child(const char* key) const { return j_.contains(key) ? &j_[key] : nullptr; }
  std::string where(const char* key) const { return where_ + "." + key; }

  void flag(const char* key, bool& out) const {
    if (const auto* v = child(key)) {
      if (!v->is_boolean()) throw ArError(where(key) + ": must be true or false");
      out = v->get<bool>();
    }
  }
  /// A number in [low, high] (low excluded unless low_inclusive): the bounds
  /// also keep a value from a student's file inside its type (1e300 cast to
  /// an int is undefined).
  template <class T>
  void number(const char* key, T& out, double low, bool low_inclusive, double high) const {
    if (const auto* v = child(key)) {
      if (!v->is_number()) throw ArError(where(key) + ": must be a number");
      const double x = v->get<double>();
      const bool ok = std::isfinite(x) && (low_inclusive ? x >= low : x > low);
      if (!ok) throw ArError(where(key) + ": must be " + (low_inclusive ? "at least " : "more than ") + number_text(low));
      if (x > high) throw ArError(where(key) + ": must be at most " + number_text(high));
      if constexpr (std::is_integral_v<T>) {
        if (x != std::floor(x)) throw ArError(where(key) + ": must be an integer");
      }
      out = static_cast<T>(x);
    }
  }
  /// A limit: JSON has no infinity, so "no limit" is written and read as null.
  void limit(const char* key, double& out) const {
    if (const auto* v = child(key); v && v->is_null()) {
      out = std::numeric_limits<double>::infinity();
      return;
    }
    number(key, out, 0, false, kLarge);
  }
  void text(const char* key, std::string& out) const {
    if (const auto* v = child(key)) {
      if (!v->is_string()) throw ArError(where(key) + ": must be a string");
      out = v->get<std::string>();
    }
  }

 private:
  const nlohmann::ordered_json& j_;
  std::string where_;
};

void read_filter(const Fields& f, const char* key, OneEuroParams& p) {
  if (const auto* v = f.child(key)) {
    const Fields g(*v, f.where(key));
    g.number("min_cutoff", p.min_cutoff, 0, false, kLarge);
    g.number("beta", p.beta, 0, true, kLarge);
    g.number("d_cutoff", p.d_cutoff, 0, false, kLarge);
  }
}

const char* filter_model_name(FilterModel m) { return m == FilterModel::OneEuro ? "one_euro" : "motion_model"; }

void read_motion_filter(const Fields& f, MotionModelParams& p) {
  if (const auto* v = f.child("motion_filter")) {
    const Fields g(*v, f.where("motion_filter"));
    g.number("still_position_q", p.still_position_q, 0, false, kLarge);
    g.number("still_rotation_q", p.still_rotation_q, 0, false, kLarge);
    g.number("moving_position_q", p.moving_position_q, 0, false, kLarge);
    g.number("moving_rotation_q", p.moving_rotation_q, 0, false, kLarge);
    // A header from before the steady model: recorded without it.
    p.steady_position_q = p.steady_rotation_q = 0;
    g.number("steady_position_q", p.steady_position_q, 0, true, kLarge);
    g.number("steady_rotation_q", p.steady_rotation_q, 0, true, kLarge);
    g.number("mean_mode_time", p.mean_mode_time, 0, false, kLarge);
    g.number("initial_speed", p.initial_speed, 0, false, kLarge);
    g.number("initial_angular_speed", p.initial_angular_speed, 0, false, kLarge);
    g.flag("position_per_axis", p.position_per_axis);  // absent: one set of models, as before
  }
}

}  // namespace

nlohmann::ordered_json tracker_settings_to_json(const TrackerOptions& o) {
  nlohmann::ordered_json j;
  j["static_camera"] = o.static_camera;
  j["filter"] = o.filter;
  j["position_filter"] = filter_json(o.position_filter);
  j["rotation_filter"] = filter_json(o.rotation_filter);
  j["lost_after_frames"] = o.lost_after_frames;
  j["filter_model"] = filter_model_name(o.filter_model);
  const MotionModelParams& m = o.motion_filter;
  j["motion_filter"] = {{"still_position_q", m.still_position_q},   {"still_rotation_q", m.still_rotation_q},
                        {"moving_position_q", m.moving_position_q}, {"moving_rotation_q", m.moving_rotation_q},
                        {"steady_position_q", m.steady_position_q}, {"steady_rotation_q", m.steady_rotation_q},
                        {"mean_mode_time", m.mean_mode_time},       {"initial_speed", m.initial_speed},
                        {"initial_angular_speed", m.initial_angular_speed},
                        {"position_per_axis", m.position_per_axis}};
  j["corner_noise_frames"] = o.corner_noise_frames;
  j["search_missed"] = o.search_missed;
  j["display_latency_s"] = o.display_latency_s;
  j["pose"] = {{"max_rms_px", limit_json(o.pose.max_rms_px)},
               {"refine", o.pose.refine},
               {"border_margin_px", o.pose.border_margin_px},
               {"outlier_tag_rms_px", limit_json(o.pose.outlier_tag_rms_px)},
               {"candidate_tags", o.pose.candidate_tags},
               {"use_prior", o.pose.use_prior}};
  j["detector"] = {{"family", o.detector.family},
                   {"quad_decimate", o.detector.quad_decimate},
                   {"quad_sigma", o.detector.quad_sigma},
                   {"refine_edges", o.detector.refine_edges},
                   {"decode_sharpening", o.detector.decode_sharpening},
                   {"max_hamming", o.detector.max_hamming}};
  return j;
}

TrackerOptions tracker_settings_from_json(const nlohmann::ordered_json& j, const std::string& where) {
  TrackerOptions o;
  // A header without these keys was written by a runtime that had neither:
  // it was tracked with One Euro filters and no search for missed devices.
  o.filter_model = FilterModel::OneEuro;
  o.search_missed = false;
  const Fields f(j, where);
  f.flag("static_camera", o.static_camera);
  f.flag("filter", o.filter);
  read_filter(f, "position_filter", o.position_filter);
  read_filter(f, "rotation_filter", o.rotation_filter);
  f.number("lost_after_frames", o.lost_after_frames, 1, true, 1e6);
  if (const auto* v = f.child("filter_model")) {
    if (!v->is_string() || (*v != "one_euro" && *v != "motion_model"))
      throw ArError(f.where("filter_model") + ": must be \"one_euro\" or \"motion_model\"");
    o.filter_model = *v == "one_euro" ? FilterModel::OneEuro : FilterModel::MotionModel;
  }
  read_motion_filter(f, o.motion_filter);
  f.number("corner_noise_frames", o.corner_noise_frames, 1, true, 1e6);
  f.flag("search_missed", o.search_missed);
  f.number("display_latency_s", o.display_latency_s, 0, true, 10);
  if (const auto* v = f.child("pose")) {
    const Fields p(*v, f.where("pose"));
    p.limit("max_rms_px", o.pose.max_rms_px);
    p.flag("refine", o.pose.refine);
    p.number("border_margin_px", o.pose.border_margin_px, -kLarge, true, kLarge);
    p.limit("outlier_tag_rms_px", o.pose.outlier_tag_rms_px);
    p.number("candidate_tags", o.pose.candidate_tags, 1, true, 1000);
    p.flag("use_prior", o.pose.use_prior);
  }
  if (const auto* v = f.child("detector")) {
    const Fields d(*v, f.where("detector"));
    d.text("family", o.detector.family);
    d.number("quad_decimate", o.detector.quad_decimate, 1, true, 64);
    d.number("quad_sigma", o.detector.quad_sigma, 0, true, 100);
    d.flag("refine_edges", o.detector.refine_edges);
    d.number("decode_sharpening", o.detector.decode_sharpening, 0, true, 100);
    d.number("max_hamming", o.detector.max_hamming, 0, true, 2);  // the family is added with 2 bits
  }
  return o;
}

}  // namespace c3d::ar
