// A stand-in for libFuzzer's main() where the compiler has none: runs a fuzz
// target on every file of the given corpus files or directories, then on
// seeded pseudo-random mutations of them (bit flips, byte changes, inserted
// and deleted runs, truncations, splices), so that ctest -L long exercises
// the targets with any compiler.
//
//   fuzz_TARGET [--mutations N] [--seed S] CORPUS...
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "c3d/core/seeded_random.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size);

namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

using Rng = c3d::SeededRandom;

std::string mutate(const std::string& in, const std::vector<std::string>& corpus, Rng& rng) {
  std::string s = in;
  const int steps = 1 + static_cast<int>(rng.below(4));
  for (int k = 0; k < steps; ++k) {
    const std::size_t at = rng.below(s.size() + 1);
    switch (rng.below(7)) {
      case 0:
        if (!s.empty()) s[rng.below(s.size())] ^= static_cast<char>(1u << rng.below(8));
        break;
      case 1:
        if (!s.empty()) s[rng.below(s.size())] = static_cast<char>(rng.next());
        break;
      case 2: {
        static const char* tokens[] = {"{", "}", "[", "]", ",", ":", "\"", "\n", "0", "-1", "1e308",
                                       "null", "\"t\":", "\"sample\":", "\"command\":", "\\u0000",
                                       "\xff", "NaN", "99999999999999999999"};
        s.insert(at, tokens[rng.below(sizeof tokens / sizeof *tokens)]);
        break;
      }
      case 3:
        s.erase(at, 1 + rng.below(16));
        break;
      case 4:
        s.resize(rng.below(s.size() + 1));
        break;
      case 5: {
        const std::string& other = corpus[rng.below(corpus.size())];
        const std::size_t from = rng.below(other.size() + 1);
        s.insert(at, other.substr(from, 1 + rng.below(64)));
        break;
      }
      case 6:
        if (!s.empty()) {
          // Overwrite a 4- or 8-byte run (lengths, counts, page numbers).
          for (std::size_t i = 0, n = rng.below(2) ? 4 : 8; i < n && at + i < s.size(); ++i)
            s[at + i] = static_cast<char>(rng.next());
        }
        break;
    }
  }
  return s;
}

void run(const std::string& s) {
  LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(s.data()), s.size());
}

}  // namespace

int main(int argc, char** argv) {
  long mutations = 0;
  uint64_t seed = 1;
  std::vector<std::string> corpus;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--mutations" && i + 1 < argc) {
      mutations = std::atol(argv[++i]);
    } else if (a == "--seed" && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (std::filesystem::is_directory(a)) {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(a))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) corpus.push_back(read(f));
    } else {
      corpus.push_back(read(a));
    }
  }
  if (corpus.empty()) {
    std::fprintf(stderr, "usage: %s [--mutations N] [--seed S] CORPUS...\n", argv[0]);
    return 2;
  }
  for (const auto& c : corpus) run(c);
  Rng rng(seed);
  for (long i = 0; i < mutations; ++i) run(mutate(corpus[rng.below(corpus.size())], corpus, rng));
  std::printf("%zu corpus inputs and %ld mutations: no crash\n", corpus.size(), mutations);
  return 0;
}
