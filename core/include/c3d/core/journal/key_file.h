#pragma once
// A class key in a file (docs/journal.md "Digest chain"): the secret under
// which recorders sign journals (HMAC-SHA256) and the grader verifies them.
// The file holds the key as text; one trailing newline is not part of it.
#include <string>

namespace c3d::journal {

/// The key held in `path`. Throws JournalError naming the file when it cannot
/// be read or holds no key.
std::string read_key_file(const std::string& path);

/// The key in `path`; when the file does not exist it is made first with a
/// fresh key (32 random bytes as 64 hexadecimal digits, from OpenSSL's
/// generator), readable and writable by its owner only (mode 0600), and
/// `created`, if given, is set. Throws JournalError naming the file.
std::string read_or_create_key_file(const std::string& path, bool* created = nullptr);

}  // namespace c3d::journal
