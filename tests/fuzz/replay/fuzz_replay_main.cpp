// Replays inputs through a fuzz target's LLVMFuzzerTestOneInput without
// libFuzzer, so the normal build (any compiler, CI) runs every committed
// corpus and crash input through the same target code, and fuzzes it for a
// while with InputMutator. Usage:
//   fuzz_replay_<target> FILE_OR_FOLDER...
//   fuzz_replay_<target> --mutate-for SECONDS [--seed N] FILE_OR_FOLDER...
// A folder is replayed file by file, in name order. A finding shows as the
// target's crash or an escaping exception (the file being replayed is named
// on stderr first; a mutated input that crashes is written to
// fuzz-crash-<seed> in the working folder); an unreadable or empty argument
// is an error, exit 2.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

#include "input_mutator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

// The files an argument names: itself, or a folder's regular files sorted.
std::vector<fs::path> inputs_of(const fs::path& arg) {
  std::error_code ec;
  if (!fs::is_directory(arg, ec)) return {arg};
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(arg, ec)) {
    if (e.is_regular_file(ec)) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool read_whole(const fs::path& path, std::string& bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

void run_target(const std::string& bytes) {
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

struct Options {
  double mutate_for = 0;  // seconds; 0: replay only
  std::uint64_t seed = 1;
  std::vector<std::string> inputs;
};

bool parse_number(const char* text, double& value) {
  char* end = nullptr;
  value = std::strtod(text, &end);
  return end != text && *end == '\0' && value >= 0 && value < 1e6;
}

bool parse(int argc, char** argv, Options& options) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    double value = 0;
    if ((arg == "--mutate-for" || arg == "--seed") && i + 1 < argc && parse_number(argv[i + 1], value)) {
      if (arg == "--seed") options.seed = static_cast<std::uint64_t>(value);
      if (arg == "--mutate-for") options.mutate_for = value;
      ++i;
    } else if (arg.starts_with("--")) {
      std::fprintf(stderr, "fuzz replay: bad option %s (--mutate-for SECONDS, --seed N)\n", arg.c_str());
      return false;
    } else {
      options.inputs.push_back(arg);
    }
  }
  return !options.inputs.empty();
}

// The mutated input being run, for the crash handler: it writes the input out
// so the finding can be replayed and committed to the corpus.
const std::string* g_current = nullptr;
char g_crash_path[64];

extern "C" void save_crashing_input(int sig) {
  if (g_current != nullptr) {
    const int fd = ::open(g_crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      [[maybe_unused]] const auto n = ::write(fd, g_current->data(), g_current->size());
      ::close(fd);
    }
    const char note[] = "fuzz mutate: finding; the input is in the working folder as ";
    [[maybe_unused]] auto a = ::write(2, note, sizeof note - 1);
    [[maybe_unused]] auto b = ::write(2, g_crash_path, std::strlen(g_crash_path));
    [[maybe_unused]] auto c = ::write(2, "\n", 1);
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

std::size_t mutate(std::vector<std::string> corpus, const Options& options) {
  std::snprintf(g_crash_path, sizeof g_crash_path, "fuzz-crash-%llu",
                static_cast<unsigned long long>(options.seed));
  for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, save_crashing_input);
  covernet::fuzz::InputMutator mutator(std::move(corpus), options.seed);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(options.mutate_for);
  std::size_t runs = 0;
  while (std::chrono::steady_clock::now() < end) {
    const std::string input = mutator.next();
    g_current = &input;
    run_target(input);
    g_current = nullptr;
    ++runs;
  }
  return runs;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (!parse(argc, argv, options)) {
    std::fprintf(stderr, "usage: %s [--mutate-for SECONDS [--seed N]] FILE_OR_FOLDER...\n", argv[0]);
    return 2;
  }
  std::vector<std::string> corpus;
  for (const std::string& arg : options.inputs) {
    const std::vector<fs::path> files = inputs_of(arg);
    if (files.empty()) {
      std::fprintf(stderr, "fuzz replay: %s holds no input files\n", arg.c_str());
      return 2;
    }
    for (const fs::path& file : files) {
      std::string bytes;
      if (!read_whole(file, bytes)) {
        std::fprintf(stderr, "fuzz replay: cannot read %s\n", file.c_str());
        return 2;
      }
      std::fprintf(stderr, "replay %s (%zu bytes)\n", file.c_str(), bytes.size());
      run_target(bytes);
      corpus.push_back(std::move(bytes));
    }
  }
  std::printf("fuzz replay: %zu input(s), no finding\n", corpus.size());
  if (options.mutate_for > 0) {
    const std::size_t runs = mutate(std::move(corpus), options);
    std::printf("fuzz mutate: %zu mutated input(s) in %g s, seed %llu, no finding\n", runs,
                options.mutate_for, static_cast<unsigned long long>(options.seed));
  }
  return 0;
}
