// The header's provenance (docs/journal.md "Provenance"): written and read
// back exactly, absent when no recorder is named, refused with the field's
// name when malformed (a header is untrusted), and UTC times checked and
// formatted in closed form.
#include <gtest/gtest.h>

#include <chrono>

#include "c3d/core/journal/journal_store.h"
#include "c3d/core/journal/recording_provenance.h"

namespace c3d::journal {
namespace {

RecordingProvenance example() {
  RecordingProvenance p;
  p.recorder = recorder_name("c3d-ar run");
  p.place = "room 2.14";
  p.student = "ann";
  p.start_time = "2026-12-18T11:52:13Z";
  return p;
}

std::string error_of(const SessionHeader& h) {
  try {
    RecordingProvenance::from_header(h);
  } catch (const JournalError& e) {
    return e.what();
  }
  return "";
}

TEST(RecordingProvenance, RoundTripsThroughTheHeaderBesideOtherFields) {
  SessionHeader h;
  h.fields["program"] = "c3d-ar";
  example().to_header(h);
  EXPECT_EQ(h.fields["program"], "c3d-ar");
  EXPECT_EQ(h.fields["recorder"], recorder_name("c3d-ar run"));
  EXPECT_EQ(recorder_name("c3d-ar run").rfind("c3d-ar run ", 0), 0u);
  EXPECT_GT(recorder_name("c3d-ar run").size(), std::string("c3d-ar run ").size());
  EXPECT_EQ(h.fields["student"], "ann");
  const auto p = RecordingProvenance::from_header(h);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->recorder, recorder_name("c3d-ar run"));
  EXPECT_EQ(p->place, "room 2.14");
  EXPECT_EQ(p->student, "ann");
  EXPECT_EQ(p->start_time, "2026-12-18T11:52:13Z");
}

TEST(RecordingProvenance, ARoomOfSeveralUsersHasNoStudent) {
  RecordingProvenance room = example();
  room.student.reset();
  SessionHeader h;
  h.fields["users"] = {"ann", "bob"};
  room.to_header(h);
  EXPECT_FALSE(h.fields.contains("student"));
  const auto p = RecordingProvenance::from_header(h);
  ASSERT_TRUE(p);
  EXPECT_FALSE(p->student);
}

TEST(RecordingProvenance, AHeaderWithoutARecorderHasNone) {
  SessionHeader h;
  h.fields["student"] = "ann";
  h.fields["generator"] = "c3d-sim synth";
  EXPECT_FALSE(RecordingProvenance::from_header(h));
}

TEST(RecordingProvenance, MalformedFieldsAreRefusedByName) {
  auto with = [](const char* key, nlohmann::ordered_json value) {
    SessionHeader h;
    example().to_header(h);
    if (value.is_null()) h.fields.erase(key);
    else h.fields[key] = value;
    return h;
  };
  EXPECT_NE(error_of(with("recorder", 7)).find("\"recorder\" is not a string"), std::string::npos);
  EXPECT_NE(error_of(with("recorder", "")).find("\"recorder\" is empty"), std::string::npos);
  EXPECT_NE(error_of(with("place", std::string(300, 'x'))).find("\"place\" is longer than 256 bytes"),
            std::string::npos);
  EXPECT_NE(error_of(with("student", "a\nb")).find("\"student\" holds a control character"), std::string::npos);
  EXPECT_NE(error_of(with("place", nullptr)).find("no \"place\""), std::string::npos);
  EXPECT_NE(error_of(with("start_time", nullptr)).find("no \"start_time\""), std::string::npos);
  EXPECT_NE(error_of(with("start_time", "yesterday")).find("'yesterday' is not an ISO 8601 UTC time"),
            std::string::npos);
}

TEST(RecordingProvenance, UtcTimesAreCheckedAndFormattedInClosedForm) {
  for (const char* good : {"2026-12-18T11:52:13Z", "2000-02-29T00:00:00Z", "2026-12-18T11:52:13.125Z",
                           "2016-12-31T23:59:60Z"})
    EXPECT_TRUE(is_utc_time(good)) << good;
  for (const char* bad : {"", "2026-12-18", "2026-12-18T11:52:13", "2026-12-18T11:52:13+01:00",
                          "2026-13-01T00:00:00Z", "2026-02-29T00:00:00Z", "1900-02-29T00:00:00Z",
                          "2026-12-18T24:00:00Z", "2026-12-18T11:60:00Z", "2026-12-18T11:52:13.Z",
                          "2026-12-18T11:52:13Zjunk", "2026-12-18 11:52:13Z"})
    EXPECT_FALSE(is_utc_time(bad)) << bad;
  using std::chrono::seconds;
  using std::chrono::system_clock;
  EXPECT_EQ(format_utc_time(system_clock::time_point(seconds(0))), "1970-01-01T00:00:00Z");
  EXPECT_EQ(format_utc_time(system_clock::time_point(seconds(951782400))), "2000-02-29T00:00:00Z");
  EXPECT_EQ(format_utc_time(system_clock::time_point(seconds(1797594733))), "2026-12-18T11:52:13Z");
  EXPECT_TRUE(is_utc_time(format_utc_time(system_clock::now())));
}

}  // namespace
}  // namespace c3d::journal
