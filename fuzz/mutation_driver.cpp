// A deterministic stand-in for libFuzzer where it is not available: each seed is mutated
// (bit flips, byte changes, truncation, duplication, insertion of special bytes) N times
// and fed to the target. Run under the sanitizer build it finds the same class of bugs,
// only less deep. Usage: TARGET_replay [iterations] | TARGET_replay --write-seeds DIR
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>

#include "fuzz_target.h"

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--write-seeds") == 0) {  // a corpus for libFuzzer
    int n = 0;
    for (const std::string& s : fuzz_seeds())
      std::ofstream(std::string(argv[2]) + "/seed" + std::to_string(n++), std::ios::binary) << s;
    return 0;
  }
  const int iterations = argc > 1 ? std::atoi(argv[1]) : 1000;
  std::mt19937_64 rng(20050509);
  const std::vector<std::string> seeds = fuzz_seeds();
  const std::string specials[] = {"\0", "\xff", "{", "}", "[", "]", "\"", ",", ":", "-1e309", "nan", "1e400",
                                  "99999999999999999999", "null", "'shape': (", ")", "\x93NUMPY"};
  for (int it = 0; it < iterations; ++it) {
    std::string s = seeds[rng() % seeds.size()];
    const int edits = 1 + static_cast<int>(rng() % 8);
    for (int e = 0; e < edits && !s.empty(); ++e) {
      const std::size_t at = rng() % s.size();
      switch (rng() % 6) {
        case 0: s[at] = static_cast<char>(s[at] ^ (1 << (rng() % 8))); break;
        case 1: s[at] = static_cast<char>(rng() % 256); break;
        case 2: s.resize(at); break;
        case 3: s.insert(at, s.substr(at, rng() % 16)); break;
        case 4: s.insert(at, specials[rng() % std::size(specials)]); break;
        case 5: s.erase(at, rng() % 8); break;
      }
    }
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  }
  for (const std::string& s : seeds) LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  std::printf("%d mutated inputs and %zu seeds: no crash\n", iterations, seeds.size());
  return 0;
}
