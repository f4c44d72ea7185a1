#include "c3d/core/journal/key_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include <openssl/rand.h>

#include "c3d/core/journal/journal_store.h"
#include "c3d/core/journal/record_digest.h"

namespace c3d::journal {

std::string read_key_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw JournalError(path + ": cannot read the key file");
  std::string k((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (!k.empty() && k.back() == '\n') k.pop_back();
  if (!k.empty() && k.back() == '\r') k.pop_back();
  if (k.empty()) throw JournalError(path + ": the key file is empty");
  return k;
}

std::string read_or_create_key_file(const std::string& path, bool* created) {
  if (created) *created = false;
  unsigned char bytes[32];
  if (RAND_bytes(bytes, sizeof bytes) != 1)
    throw JournalError(path + ": no random bytes for a new key");
  const std::string key = to_hex(bytes, sizeof bytes);
  // O_EXCL: a key that exists is never replaced, even by a racing process.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) {
    if (errno == EEXIST) return read_key_file(path);
    throw JournalError(path + ": cannot create the key file: " + std::strerror(errno));
  }
  const std::string text = key + "\n";
  const bool written = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (!written || !synced) {
    ::unlink(path.c_str());
    throw JournalError(path + ": cannot write the key file");
  }
  if (created) *created = true;
  return key;
}

}  // namespace c3d::journal
