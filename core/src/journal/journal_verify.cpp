#include "c3d/core/journal/journal_verify.h"

#include <map>
#include <set>
#include <sstream>

namespace c3d::journal {

namespace {

std::string describe(std::size_t index, const Record& r) {
  std::ostringstream s;
  s << "record " << index << " (";
  if (const auto* x = std::get_if<Sample>(&r)) s << "a sample of " << x->device;
  else if (const auto* c = std::get_if<CommandRecord>(&r)) s << "command " << c->seq;
  else s << "a \"" << std::get<EventRecord>(r).key << "\" record";
  s << " at t = " << time_of(r) << " s)";
  return s.str();
}

bool is_resume_record(const Record& r, std::size_t index) {
  const auto* e = std::get_if<EventRecord>(&r);
  if (!e || e->key != kResumedEventKey || !e->data.is_object()) return false;
  const auto it = e->data.find("records");
  return it != e->data.end() && it->is_number_unsigned() && it->get<std::size_t>() == index;
}

}  // namespace

VerifyReport verify_journal(const SqliteJournalReader& reader, const VerifyOptions& options) {
  VerifyReport rep;
  rep.records = reader.record_count();
  rep.keyed = reader.digest_algorithm() == "hmac-sha-256";
  if (rep.keyed && !options.key) {
    rep.key_missing = true;
    rep.message = "the journal's chain is keyed (HMAC-SHA256): give the teacher's key to verify it";
    return rep;
  }
  if (!rep.keyed && options.key) {
    rep.message = "the journal is not keyed: it was recorded without a teacher's key, so its "
                  "chain proves nothing against someone who recomputed it";
    return rep;
  }
  const DigestChain chain(options.key);
  auto fail = [&](std::optional<std::size_t> record, std::string message) {
    rep.first_bad_record = record;
    rep.message = std::move(message);
    return rep;
  };

  std::vector<ChainMark> marks;
  try {
    marks = reader.chain_marks();
  } catch (const JournalError& e) {
    return fail(0, e.what());
  }
  // A closing link may be followed by more records only where the journal
  // was resumed (SqliteJournalWriter::resume): the record at the seam must be
  // the resume record, which the chain covers like any other.
  std::set<std::size_t> seams;
  for (std::size_t k = 0; k < marks.size(); ++k) {
    if (k > 0 && marks[k].records < marks[k - 1].records)
      return fail(marks[k].records, "the chain's links are out of order (links were changed)");
    if (marks[k].closed && (k + 1 < marks.size() || marks[k].records < rep.records))
      seams.insert(marks[k].records);
  }

  Digest d = chain.of_header(reader.header());
  if (d != reader.header_digest())
    return fail(std::nullopt, "the session header was changed (its digest does not match)");
  std::size_t mark = 0;
  while (mark < marks.size() && marks[mark].records == 0) {
    if (marks[mark].digest != d) return fail(0, "the chain's first link does not match the header");
    ++mark;
  }

  std::map<int64_t, Digest> command_digests;
  std::string bytes;
  std::optional<std::size_t> bad;
  std::string why;
  try {
    reader.for_each_stored(0, [&](std::size_t i, const Record& r, const StoredDigest& stored) {
      bytes.clear();
      append_canonical(bytes, r);
      d = chain.next(d, bytes);
      if (!stored.matches(d)) {
        bad = i;
        why = describe(i, r) +
              " does not match its digest: it was changed, or a record before it was removed "
              "or inserted";
        return false;
      }
      if (seams.count(i) && !is_resume_record(r, i)) {
        bad = i;
        why = "records from " + std::to_string(i) +
              " on come after the journal was closed: they were inserted";
        return false;
      }
      if (const auto* c = std::get_if<CommandRecord>(&r)) command_digests[c->seq] = d;
      rep.verified = i + 1;
      for (; mark < marks.size() && marks[mark].records == i + 1; ++mark) {
        if (marks[mark].digest != d) {
          bad = i;
          why = "the chain's link after " + describe(i, r) +
                " does not match: a record of that batch was changed";
          return false;
        }
      }
      return true;
    });
  } catch (const JournalError& e) {
    bad = rep.verified;
    why = std::string("record ") + std::to_string(rep.verified) + ": " + e.what();
  }
  if (bad) return fail(bad, why);

  rep.cut = mark < marks.size();
  if (rep.cut)
    return fail(rep.records, "the chain says " + std::to_string(marks.back().records) +
                                 " records were written but the journal holds " +
                                 std::to_string(rep.records) + ": records were removed from the end");
  // A closed journal's last link covers every record (records after it are
  // seams, checked above); after a crash the records since the last link are
  // checked by their own digests only.

  try {
    reader.for_each_checkpoint([&](const Checkpoint& cp, const Digest& stored) {
      if (rep.bad_checkpoint) return;
      auto it = command_digests.find(cp.seq);
      bytes.clear();
      append_canonical(bytes, cp);
      if (it == command_digests.end() || chain.next(it->second, bytes) != stored) {
        rep.bad_checkpoint = cp.seq;
        rep.message = "the checkpoint of command " + std::to_string(cp.seq) +
                      " does not match its digest: it was changed or inserted";
      }
    });
  } catch (const JournalError& e) {
    rep.bad_checkpoint = 0;
    rep.message = e.what();
  }
  if (rep.bad_checkpoint) return rep;

  rep.intact = true;
  rep.closed = !marks.empty() && marks.back().closed && marks.back().records == rep.records;
  rep.message = "intact: " + std::to_string(rep.records) + " records and " +
                std::to_string(command_digests.size()) + " commands match their digests" +
                (rep.closed ? "" : "; the recording was not closed (it stopped without closing, "
                                   "or its end was cut off)");
  return rep;
}

}  // namespace c3d::journal
