// The fuzz targets without libFuzzer: one program holding every target, each compiled with its
// LLVMFuzzerTestOneInput renamed (tests/fuzz/CMakeLists.txt), that feeds every file of the corpus
// folders (or files) named on the command line to the named target once. Built with the ordinary
// compiler in the ordinary build (GAITOPT_FUZZ_REPLAY), so that every target compiles with every
// change and its seed corpus in tests/fuzz/corpus/ runs as a regression test: a broken promise
// aborts (fuzz::Fail), as under libFuzzer.
//
//   fuzz_corpus_replay TARGET PATH...
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#define GAITOPT_FUZZ_TARGET(name) extern "C" int gaitopt_fuzz_##name(const uint8_t*, size_t);
#include "fuzz_targets.inc"
#undef GAITOPT_FUZZ_TARGET

namespace {

struct Target {
  const char* name;
  int (*run)(const uint8_t*, size_t);
};

const Target kTargets[] = {
#define GAITOPT_FUZZ_TARGET(name) {#name, gaitopt_fuzz_##name},
#include "fuzz_targets.inc"
#undef GAITOPT_FUZZ_TARGET
};

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const Target* target = nullptr;
  if (argc >= 2)
    for (const auto& t : kTargets)
      if (std::strcmp(t.name, argv[1]) == 0) target = &t;
  if (target == nullptr) {
    std::string names;
    for (const auto& t : kTargets) names += std::string(names.empty() ? "" : ", ") + t.name;
    std::fprintf(stderr, "fuzz_corpus_replay: unknown target '%s': expected one of %s\n",
                 argc >= 2 ? argv[1] : "", names.c_str());
    return 2;
  }
  std::vector<fs::path> inputs;
  for (int i = 2; i < argc; ++i) {
    const fs::path p(argv[i]);
    if (fs::is_directory(p)) {
      for (const auto& entry : fs::directory_iterator(p))
        if (entry.is_regular_file()) inputs.push_back(entry.path());
    } else if (fs::is_regular_file(p)) {
      inputs.push_back(p);
    } else {
      std::fprintf(stderr, "fuzz_corpus_replay: '%s' is neither a file nor a folder\n", argv[i]);
      return 2;
    }
  }
  std::sort(inputs.begin(), inputs.end());
  if (inputs.empty()) {
    std::fprintf(stderr, "fuzz_corpus_replay: no input for %s (expected corpus files or folders)\n",
                 target->name);
    return 2;
  }
  for (const auto& p : inputs) {
    std::ifstream in(p, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
    target->run(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("fuzz_corpus_replay %s: %zu inputs, no finding\n", target->name, inputs.size());
  return 0;
}
