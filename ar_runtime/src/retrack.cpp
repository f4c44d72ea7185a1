#include "c3d/ar_runtime/retrack.h"

#include <filesystem>
#include <memory>
#include <variant>
#include <vector>

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/ar_records.h"
#include "c3d/ar_runtime/exercise_start.h"
#include "c3d/ar_runtime/tracker_settings.h"
#include "c3d/ar_runtime/window_button_recovery.h"
#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/journal_recorder.h"
#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/recording_provenance.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "c3d/core/state_hash.h"

namespace c3d::ar {
namespace {

std::string record_where(const std::string& path, std::size_t index, const journal::EventRecord& e) {
  return path + ": record " + std::to_string(index) + " (" + e.key + " at t = " + std::to_string(e.t) + ")";
}

/// What the first pass learns: the window button per frame, the old final hash.
struct OldSession {
  journal::SessionHeader header;
  Rig rig;
  CameraModel camera;
  std::vector<bool> window_button;
  std::optional<std::string> final_hash;
  std::vector<nlohmann::ordered_json> given;  // the header's "given" (c3d-ar run --exercise)
};

OldSession read_old_session(const journal::JournalReader& reader, const std::string& path,
                            const RetrackOptions& options) {
  OldSession old;
  old.header = reader.header();
  const auto& f = old.header.fields;
  const std::string program = f.contains("program") && f["program"].is_string() ? f["program"].get<std::string>() : "";
  if (program != "c3d-ar")
    throw ArError(path + ": not an AR journal (its header's program is " +
                  (program.empty() ? std::string("not given") : "'" + program + "'") + ", not c3d-ar)");
  if (f.contains("desktop") && f["desktop"] == true)
    throw ArError(path + ": a desktop session (no camera frames to re-track)");
  // The old rig decides the old button marker; the new one (if given) tracks.
  if (!f.contains("rig")) throw ArError(path + ": the header has no rig");
  old.rig = parse_rig(f["rig"], path + " header");
  if (options.camera) {
    old.camera = *options.camera;
  } else {
    if (!f.contains("camera")) throw ArError(path + ": the header has no camera (give --calib)");
    old.camera = camera_from_json(f["camera"], path + " header");
  }
  if (f.contains("given")) old.given = checked_given(f["given"], path + " header");
  WindowButtonRecovery window(old.rig);
  std::size_t frames = 0;
  reader.for_each(0, [&](std::size_t index, const journal::Record& r) {
    if (const auto* e = std::get_if<journal::EventRecord>(&r); e && e->key == kFrameRecordKey) {
      try {
        if (!e->data.is_object() || !e->data.contains("frame") || !e->data["frame"].is_number_integer())
          throw ArError("needs an integer \"frame\"");
        detections_of(*e);
        window.add(r);
      } catch (const std::exception& x) {
        throw ArError(record_where(path, index, *e) + ": " + x.what());
      }
      ++frames;
      return true;
    }
    if (const auto* c = std::get_if<journal::CommandRecord>(&r)) old.final_hash = c->hash;
    window.add(r);
    return true;
  });
  if (frames == 0) throw ArError(path + ": no ar_frame records (nothing to re-track)");
  old.window_button = window.finish();
  return old;
}

/// With a class key: the old journal must be signed under it and intact, or
/// re-signing it would vouch for what a student may have written.
void check_signed_under(const std::string& path, const std::string& key) {
  std::optional<journal::VerifyReport> report;
  try {
    const journal::SqliteJournalReader reader(path);
    journal::VerifyOptions vo;
    vo.key = key;
    report = journal::verify_journal(reader, vo);
  } catch (const std::exception& e) {
    throw ArError(path + ": " + e.what());
  }
  if (!report->keyed)
    throw ArError(path + ": not signed (its chain is plain SHA-256); a signed re-track needs a session signed with the "
                  "class key");
  if (!report->intact)
    throw ArError(path + ": does not verify under the class key (" + report->message +
                  "); a signed re-track needs a session signed with that key");
}

}  // namespace

TrackerOptions retrack_tracker_options(const journal::SessionHeader& old_header, const RetrackOptions& options,
                                       const std::string& old_path) {
  TrackerOptions t;
  const bool recorded = old_header.fields.contains("tracker");
  if (!recorded && !options.current_settings) {
    // Written before the header recorded the tracker: One Euro filters, no search.
    t.filter_model = FilterModel::OneEuro;
    t.search_missed = false;
  }
  if (options.tracker) {
    t = *options.tracker;
  } else if (recorded) {
    const TrackerOptions was = tracker_settings_from_json(old_header.fields["tracker"], old_path + " header: tracker");
    if (options.current_settings) {
      // Today's algorithm on the same setup: the camera mode and the filter
      // switch describe the classroom, not the tracker.
      t.static_camera = was.static_camera;
      t.filter = was.filter;
    } else {
      t = was;
    }
  }
  if (options.static_camera) t.static_camera = *options.static_camera;
  if (options.filter) t.filter = *options.filter;
  return t;
}

RunSummary retrack_journal(const std::string& old_path, const std::string& new_path, const RetrackOptions& options,
                           Construction& construction) {
  if (!std::filesystem::exists(old_path)) throw ArError(old_path + ": no such journal");
  if (std::filesystem::exists(new_path))
    throw ArError("journal " + new_path + " exists (a journal is never overwritten)");
  std::unique_ptr<journal::JournalReader> reader;
  try {
    reader = journal::open_journal_reader(old_path);
  } catch (const std::exception& e) {
    throw ArError(old_path + ": " + e.what());
  }
  if (options.key) check_signed_under(old_path, *options.key);
  const OldSession old = read_old_session(*reader, old_path, options);
  const TrackerOptions tracker_options = retrack_tracker_options(old.header, options, old_path);
  const Rig rig = options.rig ? *options.rig : old.rig;
  // The detections are the old family's ids in the old camera's pixels.
  if (rig.family != old.rig.family)
    throw ArError("the rig's family " + rig.family + " is not the journal's (" + old_path + ": " + old.rig.family +
                  "), whose detections these are");
  if (options.camera && old.header.fields.contains("camera")) {
    const CameraModel was = camera_from_json(old.header.fields["camera"], old_path + " header");
    if (was.width != options.camera->width || was.height != options.camera->height)
      throw ArError("the camera file is for " + std::to_string(options.camera->width) + "x" +
                    std::to_string(options.camera->height) + " images, " + old_path + " has " +
                    std::to_string(was.width) + "x" + std::to_string(was.height));
  }

  const auto& old_fields = old.header.fields;
  const std::string source = old_fields.contains("source") && old_fields["source"].is_string()
                                 ? old_fields["source"].get<std::string>()
                                 : old_path;
  journal::SessionHeader header = ar_session_header(rig, old.camera, source, &tracker_options);
  // Nothing is detected again: the detector that found these tags is the old
  // run's (unknown for a journal that did not record it).
  const auto& old_tracker = old.header.fields.contains("tracker") ? old.header.fields["tracker"] : nlohmann::ordered_json();
  if (old_tracker.is_object() && old_tracker.contains("detector"))
    header.fields["tracker"]["detector"] = old_tracker["detector"];
  else
    header.fields["tracker"].erase("detector");
  for (const char* carried : {"student", "exercise", "given"})
    if (old.header.fields.contains(carried)) header.fields[carried] = old.header.fields[carried];
  nlohmann::ordered_json from;
  from["from"] = old_path;
  from["from_final_hash"] = old.final_hash ? nlohmann::ordered_json(*old.final_hash) : nlohmann::ordered_json();
  from["static_camera"] = tracker_options.static_camera;
  from["filter"] = tracker_options.filter;
  header.fields[kRetrackHeaderKey] = from;
  // Where, when and for whom the session was recorded stays the old
  // header's; the recorder of these records is this program.
  std::optional<journal::RecordingProvenance> provenance;
  try {
    provenance = journal::RecordingProvenance::from_header(old.header);
  } catch (const std::exception& e) {
    throw ArError(old_path + " header: " + e.what());
  }
  if (provenance) {
    provenance->recorder = journal::recorder_name("c3d-ar retrack");
    provenance->to_header(header);
  }

  journal::RecorderOptions ro;
  ro.samples_when_full = journal::FullPolicy::Block;  // not live: lose nothing, the same journal every time
  journal::SqliteJournalOptions store;
  store.key = options.key;
  journal::Recorder recorder(std::make_unique<journal::SqliteJournalWriter>(new_path, store), header, ro);
  RigTracker tracker(rig, old.camera, tracker_options);
  ArSessionOptions session_options = options.session;
  session_options.given = old.given;  // the exercise's objects again, as the first commands
  ArSession session(tracker, construction, [&](const journal::Record& r) { recorder.record(r); }, session_options);
  RunSummary summary;
  summary.timed = false;
  std::size_t frame = 0;
  reader->for_each(0, [&](std::size_t, const journal::Record& r) {
    const auto* e = std::get_if<journal::EventRecord>(&r);
    if (!e || e->key != kFrameRecordKey) return true;
    ButtonInput window;
    window.key = old.window_button.at(frame++);
    const auto out = session.process_detections(detections_of(*e), e->data["frame"].get<int64_t>(), e->t, window);
    ++summary.frames;
    summary.tracked_frames += out.tracked.world_visible;
    return true;
  });
  recorder.close();
  summary.commands = session.layer().command_count();
  summary.final_hash = state_hash(construction);
  return summary;
}

}  // namespace c3d::ar
