#pragma once
// A plain mutational fuzzer for the normal build: new inputs made from the
// committed corpus by libFuzzer's kinds of mutation (bytes erased, inserted,
// changed, copied; bits flipped; a corpus input spliced in; a token of the
// corpus or a value that breaks readers put in place of another). It has no
// coverage feedback, so it finds less per input than libFuzzer, but it needs
// no clang build, which lets CI fuzz every target on every run.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace covernet::fuzz {

class InputMutator {
 public:
  InputMutator(std::vector<std::string> corpus, std::uint64_t seed);
  /// The next input: a corpus entry after one to eight mutations.
  std::string next();

 private:
  void mutate_once(std::string& bytes);
  void put_token(std::string& bytes, const std::string& token);
  std::size_t below(std::size_t n);  // uniform in [0, n), n > 0

  std::vector<std::string> corpus_;
  std::vector<std::string> tokens_;  // the corpus's words and punctuation, and hostile values
  std::mt19937_64 random_;
  static constexpr std::size_t kMaxLength = 4096;  // as run_fuzz.sh's -max_len
};

}  // namespace covernet::fuzz
