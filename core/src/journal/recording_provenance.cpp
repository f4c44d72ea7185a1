#include "c3d/core/journal/recording_provenance.h"

#include <ctime>

#include "c3d/core/journal/journal_store.h"

#ifndef C3D_VERSION
#error "C3D_VERSION is set by core/CMakeLists.txt for this file"
#endif

namespace c3d::journal {

namespace {

constexpr std::size_t kMaxFieldBytes = 256;

/// A header string field, or nullopt when absent. Present fields must be
/// non-empty strings of at most 256 bytes without control characters: they
/// are shown to teachers in reports.
std::optional<std::string> text_field(const SessionHeader& h, const char* name) {
  if (!h.fields.contains(name)) return std::nullopt;
  const auto& v = h.fields[name];
  const std::string where = std::string("the session header's \"") + name + "\"";
  if (!v.is_string()) throw JournalError(where + " is not a string");
  std::string s = v.get<std::string>();
  if (s.empty()) throw JournalError(where + " is empty");
  if (s.size() > kMaxFieldBytes)
    throw JournalError(where + " is longer than " + std::to_string(kMaxFieldBytes) + " bytes");
  for (unsigned char c : s)
    if (c < 0x20 || c == 0x7f) throw JournalError(where + " holds a control character");
  return s;
}

bool digits(std::string_view s, std::size_t at, std::size_t n, int& value) {
  if (at + n > s.size()) return false;
  value = 0;
  for (std::size_t i = at; i < at + n; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
    value = value * 10 + (s[i] - '0');
  }
  return true;
}

int days_in_month(int year, int month) {
  static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  return month == 2 && leap ? 29 : kDays[month - 1];
}

}  // namespace

void RecordingProvenance::to_header(SessionHeader& header) const {
  header.fields["recorder"] = recorder;
  header.fields["place"] = place;
  header.fields["start_time"] = start_time;
  if (student) header.fields["student"] = *student;
}

std::optional<RecordingProvenance> RecordingProvenance::from_header(const SessionHeader& header) {
  auto recorder = text_field(header, "recorder");
  if (!recorder) return std::nullopt;
  RecordingProvenance p;
  p.recorder = std::move(*recorder);
  auto place = text_field(header, "place");
  if (!place) throw JournalError("the session header names a recorder but no \"place\"");
  p.place = std::move(*place);
  auto start = text_field(header, "start_time");
  if (!start) throw JournalError("the session header names a recorder but no \"start_time\"");
  if (!is_utc_time(*start))
    throw JournalError("the session header's \"start_time\" '" + *start +
                       "' is not an ISO 8601 UTC time such as 2026-12-18T11:52:13Z");
  p.start_time = std::move(*start);
  p.student = text_field(header, "student");
  return p;
}

std::string recorder_name(std::string_view program) { return std::string(program) + " " + C3D_VERSION; }

std::string format_utc_time(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

bool is_utc_time(std::string_view s) {
  int year, month, day, hour, minute, second;
  if (!digits(s, 0, 4, year) || s.size() < 20 || s[4] != '-' || !digits(s, 5, 2, month) || s[7] != '-' ||
      !digits(s, 8, 2, day) || s[10] != 'T' || !digits(s, 11, 2, hour) || s[13] != ':' ||
      !digits(s, 14, 2, minute) || s[16] != ':' || !digits(s, 17, 2, second))
    return false;
  if (month < 1 || month > 12 || day < 1 || day > days_in_month(year, month)) return false;
  if (hour > 23 || minute > 59 || second > 60) return false;  // 60: a leap second
  std::size_t i = 19;
  if (s[i] == '.') {
    const std::size_t first = ++i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    if (i == first || i - first > 9) return false;
  }
  return i + 1 == s.size() && s[i] == 'Z';
}

}  // namespace c3d::journal
