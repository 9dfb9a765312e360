#include "input_mutator.hpp"

#include <algorithm>
#include <cctype>
#include <set>

namespace covernet::fuzz {

namespace {

// Values that have broken readers before: numbers past double, NaN, huge or
// negative counts, YAML aliases and flow syntax, a NUL, a torn line.
const std::vector<std::string> kHostile = {"1e400",      "-1e400",
                                           "1e308",      "nan",
                                           ".nan",       "inf",
                                           "-.inf",      "-1",
                                           "0",          "18446744073709551616",
                                           "4294967296", "&a",
                                           "*a",         "<<: *a",
                                           "[",          "]",
                                           "{",          "}",
                                           ":",          "- ",
                                           "\n",         "\t",
                                           "\"",         "'",
                                           "#",          std::string(1, '\0'),
                                           ",",          "\\u0000",
                                           "null",       "~",
                                           "true",       "0x7fffffff",
                                           "1e-320"};

// Runs of letters, digits and '_' / '.', and single punctuation characters.
std::set<std::string> words_of(const std::string& text) {
  std::set<std::string> words;
  std::string word;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '_' || c == '.') {
      word += c;
      continue;
    }
    if (!word.empty()) words.insert(word);
    word.clear();
    if (std::ispunct(u)) words.insert(std::string(1, c));
  }
  if (!word.empty()) words.insert(word);
  return words;
}

}  // namespace

InputMutator::InputMutator(std::vector<std::string> corpus, std::uint64_t seed)
    : corpus_(std::move(corpus)), random_(seed) {
  std::set<std::string> words;
  for (const std::string& input : corpus_) words.merge(words_of(input));
  tokens_.assign(words.begin(), words.end());
  tokens_.insert(tokens_.end(), kHostile.begin(), kHostile.end());
}

std::size_t InputMutator::below(std::size_t n) {
  return std::uniform_int_distribution<std::size_t>(0, n - 1)(random_);
}

std::string InputMutator::next() {
  std::string bytes = corpus_[below(corpus_.size())];
  const std::size_t mutations = 1 + below(8);
  for (std::size_t i = 0; i < mutations; ++i) mutate_once(bytes);
  if (bytes.size() > kMaxLength) bytes.resize(kMaxLength);
  return bytes;
}

void InputMutator::put_token(std::string& bytes, const std::string& token) {
  const std::size_t at = below(bytes.size() + 1);
  if (at < bytes.size() && below(2) == 0) {
    // Replace the word starting here, as a changed key or value would.
    std::size_t end = at;
    while (end < bytes.size() && std::isalnum(static_cast<unsigned char>(bytes[end]))) ++end;
    bytes.replace(at, std::max<std::size_t>(end - at, 1), token);
  } else {
    bytes.insert(at, token);
  }
}

void InputMutator::mutate_once(std::string& bytes) {
  const std::size_t kind = below(8);
  if (bytes.empty() && kind < 5) {
    bytes = tokens_[below(tokens_.size())];
    return;
  }
  switch (kind) {
    case 0: {  // erase a run
      const std::size_t at = below(bytes.size());
      bytes.erase(at, 1 + below(std::min<std::size_t>(bytes.size() - at, 16)));
      break;
    }
    case 1:  // change a byte
      bytes[below(bytes.size())] = static_cast<char>(below(256));
      break;
    case 2:  // flip a bit
      bytes[below(bytes.size())] ^= static_cast<char>(1u << below(8));
      break;
    case 3: {  // copy a run elsewhere
      const std::size_t from = below(bytes.size());
      const std::string run = bytes.substr(from, 1 + below(std::min<std::size_t>(bytes.size() - from, 64)));
      bytes.insert(below(bytes.size() + 1), run);
      break;
    }
    case 4: {  // repeat a byte
      const std::size_t at = below(bytes.size());
      bytes.insert(at, 1 + below(32), bytes[at]);
      break;
    }
    case 5: {  // splice in part of another corpus input
      const std::string& other = corpus_[below(corpus_.size())];
      if (other.empty()) break;
      const std::size_t from = below(other.size());
      bytes.insert(below(bytes.size() + 1), other.substr(from, 1 + below(other.size() - from)));
      break;
    }
    default:  // a token of the corpus or a hostile value
      put_token(bytes, tokens_[below(tokens_.size())]);
      break;
  }
}

}  // namespace covernet::fuzz
