#include "c3d/ar_runtime/window_button_recovery.h"

#include <variant>

#include "c3d/ar_runtime/ar_records.h"

namespace c3d::ar {

namespace {
constexpr const char* kWindowPen = "pen0";  // the window's button drives user 0's pen (ArSession)

bool is_string(const nlohmann::ordered_json& j, const char* key, const char* value) {
  return j.is_object() && j.contains(key) && j[key].is_string() && j[key].get<std::string>() == value;
}
}  // namespace

WindowButtonRecovery::WindowButtonRecovery(const Rig& old_rig) {
  if (const RigDevice* pen = old_rig.device(kWindowPen)) {
    marker_ = pen->button_tag;
    marker_when_hidden_ = pen->button_when_hidden;
  }
}

void WindowButtonRecovery::add(const journal::Record& r) {
  if (const auto* e = std::get_if<journal::EventRecord>(&r)) {
    if (e->key == kFrameRecordKey) {
      close_frame();
      in_frame_ = true;
      pen_lost_ = has_sample_ = false;
      pen_bits_ = 0;
      marker_pressing_ = false;
      if (marker_) {
        bool seen = false;
        for (const auto& d : detections_of(*e)) seen = seen || d.id == *marker_;
        marker_pressing_ = seen != marker_when_hidden_;
      }
    } else if (e->key == kTrackingRecordKey && in_frame_ && is_string(e->data, "device", kWindowPen) &&
               is_string(e->data, "state", "lost")) {
      pen_lost_ = true;
    }
  } else if (const auto* s = std::get_if<journal::Sample>(&r)) {
    if (in_frame_ && s->device == kWindowPen) {
      has_sample_ = true;
      pen_bits_ = s->buttons;
    }
  }
}

void WindowButtonRecovery::close_frame() {
  if (!in_frame_) return;
  if (has_sample_ && !pen_lost_ && !marker_pressing_) held_ = (pen_bits_ & 1) != 0;
  states_.push_back(held_);
  in_frame_ = false;
}

std::vector<bool> WindowButtonRecovery::finish() {
  close_frame();
  return std::move(states_);
}

}  // namespace c3d::ar
