#pragma once
// The checks every journal applies to a record before storing it and after
// reading it from an untrusted file (docs/journal.md "Validity"): finite
// numbers, unit quaternions, device names and event keys of a restricted
// alphabet, sizes within bounds. Each throws JournalError with a sentence.
#include <cstddef>
#include <string_view>

#include "c3d/core/journal/journal_store.h"
#include "c3d/core/journal/records.h"

namespace c3d::journal {

/// A device name: a letter, then letters, digits or '_' ("pen0", "marker7").
inline constexpr std::size_t kMaxDeviceNameBytes = 64;
/// An event key: a letter or '_', then letters, digits, '_', '.' or '-'; not
/// one of the keys the interchange reserves (t, sample, command, seq, hash,
/// user, checkpoint, format, version).
inline constexpr std::size_t kMaxEventKeyBytes = 64;
/// A state hash or checkpoint hash: letters, digits and "_:+/=-".
inline constexpr std::size_t kMaxHashBytes = 128;
/// A rotation is accepted when | |q| - 1 | <= this; it is kept verbatim, not
/// renormalized (float trackers deliver |q| - 1 of about 1e-7).
inline constexpr double kQuaternionNormTolerance = 1e-3;
/// A command or event payload, as JSON text, and a checkpoint's state.
inline constexpr std::size_t kMaxPayloadBytes = std::size_t{1} << 20;     // 1 MiB
inline constexpr std::size_t kMaxCheckpointBytes = std::size_t{64} << 20;  // 64 MiB
/// Users are numbered from 0.
inline constexpr int64_t kMaxUser = (int64_t{1} << 31) - 1;

bool is_valid_device_name(std::string_view name);
bool is_valid_event_key(std::string_view key);
bool is_valid_hash(std::string_view hash);

/// Throws JournalError naming what is wrong. `where` prefixes the message
/// ("record 12", "line 7") and may be empty.
void validate_sample(const Sample& s, std::string_view where = {});
/// Checks the command's shape (an object, user in range, hash alphabet); the
/// sequence number is the journal's business (it must be the position).
void validate_command(const CommandRecord& c, std::string_view where = {});
void validate_event(const EventRecord& e, std::string_view where = {});
void validate_checkpoint(const Checkpoint& c, std::string_view where = {});
void validate_record(const Record& r, std::string_view where = {});

/// The time a journal stores for `t`: -0 becomes +0 (SQLite's REAL columns do
/// not keep the sign of zero, so every store maps it the same way).
inline double stored_time(double t) { return t == 0 ? 0.0 : t; }

}  // namespace c3d::journal
