// A main for the fuzz targets without libFuzzer (the g++ release build, `make test`): feeds a target its
// seed corpus, then a deterministic stream of mutations of it (bit flips, interesting integers, byte
// runs inserted, erased or repeated, seeds spliced, numbers and markers typed in), so every build checks
// each reader on a few thousand inputs in seconds. The same seed gives the same inputs on every machine.
//
//   replay_<target> [--mutations N] [--seed S] [--max-len L] CORPUS_DIR_OR_FILE...
//
// An exception escaping the target, or a crash, fails the run; the input is saved to
// replay-failure.bin in the working folder so that it can be replayed alone (or with the libFuzzer
// build: fuzz_<target> replay-failure.bin).

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_target.hpp"

namespace {

using Input = std::vector<std::uint8_t>;

// The input being run, for the crash handler (which may only call async-signal-safe functions).
const Input* g_current = nullptr;
constexpr const char* failure_file = "replay-failure.bin";

void save(const Input& in) {
  const int fd = ::open(failure_file, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  std::size_t done = 0;
  while (done < in.size()) {
    const ssize_t n = ::write(fd, in.data() + done, in.size() - done);
    if (n <= 0) break;
    done += std::size_t(n);
  }
  ::close(fd);
}

extern "C" void on_crash(int sig) {
  if (g_current) save(*g_current);
  constexpr char msg[] = "replay: crashed; the input is in replay-failure.bin\n";
  (void)!::write(2, msg, sizeof msg - 1);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

Input read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return Input(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<Input> load_corpus(const std::vector<std::string>& paths) {
  std::vector<std::filesystem::path> files;
  for (const std::string& p : paths) {
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::recursive_directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
    } else {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());  // directory order differs between machines
  std::vector<Input> corpus;
  for (const auto& f : files) corpus.push_back(read_file(f));
  return corpus;
}

// Mutations in the spirit of libFuzzer's, driven by one seeded generator.
class Mutator {
 public:
  Mutator(std::uint64_t seed, const std::vector<Input>& corpus, std::size_t max_len)
      : m_rng(seed), m_corpus(corpus), m_max_len(max_len) {}

  Input next() {
    Input in = m_corpus[pick(m_corpus.size())];
    const int ops = 1 + int(pick(4));
    for (int i = 0; i < ops; ++i) mutate(in);
    if (in.size() > m_max_len) in.resize(m_max_len);
    return in;
  }

 private:
  std::size_t pick(std::size_t n) { return n == 0 ? 0 : std::size_t(m_rng() % n); }

  void mutate(Input& in) {
    static constexpr std::uint64_t interesting[] = {
        0,          1,          2,          3,           4,      8,          12,
        16,         0x7f,       0x80,       0xff,        0x7fff, 0x8000,     0xffff,
        0x7fffffff, 0x80000000, 0xffffffff, 0x100000000, ~0ull,  1ull << 36, 1ull << 62};
    static constexpr std::string_view tokens[] = {"0",
                                                  "-1",
                                                  "1e308",
                                                  "-1e308",
                                                  "nan",
                                                  "inf",
                                                  "-0",
                                                  "4294967336",
                                                  "9223372036854775807",
                                                  "99999999",
                                                  "1e-320",
                                                  "0x1p-1074",
                                                  "*",
                                                  "1000000000*1",
                                                  ",",
                                                  "\n",
                                                  "\r\n",
                                                  " ",
                                                  "#",
                                                  "\"",
                                                  "'",
                                                  "[",
                                                  "]",
                                                  "{",
                                                  "}",
                                                  "=",
                                                  ".",
                                                  "\n%%file grid.xyz\n",
                                                  "\n%%file aero.csv\n",
                                                  "\n%%file damping.csv\n",
                                                  "\n%%file inc.toml\n"};
    const std::size_t n = in.size();
    switch (pick(9)) {
      case 0:  // flip a bit
        if (n) in[pick(n)] ^= std::uint8_t(1u << pick(8));
        break;
      case 1:  // a random byte
        if (n) in[pick(n)] = std::uint8_t(m_rng());
        break;
      case 2: {  // an interesting integer of 1, 2, 4 or 8 bytes, either byte order
        const std::size_t width = std::size_t(1) << pick(4);
        if (n < width) break;
        std::uint64_t v = interesting[pick(std::size(interesting))];
        if (pick(2)) v = ~v + 1;
        const std::size_t at = pick(n - width + 1);
        const bool big = pick(2);
        for (std::size_t b = 0; b < width; ++b)
          in[at + (big ? width - 1 - b : b)] = std::uint8_t(v >> (8 * b));
        break;
      }
      case 3: {  // erase a run
        if (!n) break;
        const std::size_t at = pick(n), len = 1 + pick(std::min<std::size_t>(n - at, 64));
        in.erase(in.begin() + std::ptrdiff_t(at), in.begin() + std::ptrdiff_t(at + len));
        break;
      }
      case 4: {  // insert random bytes
        const std::size_t at = pick(n + 1), len = 1 + pick(16);
        Input bytes(len);
        for (auto& b : bytes) b = std::uint8_t(m_rng());
        in.insert(in.begin() + std::ptrdiff_t(at), bytes.begin(), bytes.end());
        break;
      }
      case 5: {  // repeat a run
        if (!n) break;
        const std::size_t at = pick(n), len = 1 + pick(std::min<std::size_t>(n - at, 256));
        const Input run(in.begin() + std::ptrdiff_t(at), in.begin() + std::ptrdiff_t(at + len));
        in.insert(in.begin() + std::ptrdiff_t(pick(n + 1)), run.begin(), run.end());
        break;
      }
      case 6: {  // splice with another seed
        const Input& other = m_corpus[pick(m_corpus.size())];
        const std::size_t cut = pick(n + 1), from = pick(other.size() + 1);
        in.resize(cut);
        in.insert(in.end(), other.begin() + std::ptrdiff_t(from), other.end());
        break;
      }
      case 7: {  // type a token over or into the text
        const std::string_view t = tokens[pick(std::size(tokens))];
        const std::size_t at = pick(n + 1);
        if (pick(2) && at + t.size() <= n)
          std::copy(t.begin(), t.end(), in.begin() + std::ptrdiff_t(at));
        else
          in.insert(in.begin() + std::ptrdiff_t(at), t.begin(), t.end());
        break;
      }
      case 8:  // truncate
        if (n) in.resize(pick(n));
        break;
    }
  }

  std::mt19937_64 m_rng;
  const std::vector<Input>& m_corpus;
  std::size_t m_max_len;
};

bool run_one(const Input& in) {
  g_current = &in;
  try {
    LLVMFuzzerTestOneInput(in.data(), in.size());
  } catch (const std::exception& e) {
    save(in);
    std::fprintf(stderr, "replay: an exception escaped the target: %s\nthe input is in %s\n", e.what(),
                 failure_file);
    return false;
  } catch (...) {
    save(in);
    std::fprintf(stderr, "replay: a non-standard exception escaped the target; the input is in %s\n",
                 failure_file);
    return false;
  }
  g_current = nullptr;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  long mutations = 2000;
  std::uint64_t seed = 1;
  std::size_t max_len = 1 << 16;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--mutations" && i + 1 < argc)
      mutations = std::stol(argv[++i]);
    else if (a == "--seed" && i + 1 < argc)
      seed = std::stoull(argv[++i]);
    else if (a == "--max-len" && i + 1 < argc)
      max_len = std::stoul(argv[++i]);
    else if (a.starts_with("--")) {
      std::fprintf(stderr, "usage: %s [--mutations N] [--seed S] [--max-len L] CORPUS...\n", argv[0]);
      return 2;
    } else
      paths.emplace_back(a);
  }
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, on_crash);

  const std::vector<Input> corpus = load_corpus(paths);
  if (corpus.empty()) {
    std::fprintf(stderr, "replay: no seed inputs in the paths given\n");
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  for (const Input& in : corpus)
    if (!run_one(in)) return 1;
  Mutator mutator(seed, corpus, max_len);
  for (long m = 0; m < mutations; ++m)
    if (!run_one(mutator.next())) return 1;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("replay: %zu seeds and %ld mutations (seed %llu), no finding, %.2f s\n", corpus.size(),
              mutations, static_cast<unsigned long long>(seed), s);
  return 0;
}
