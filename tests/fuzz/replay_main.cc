// The replay driver: a main() for a libFuzzer harness in the everyday build
// (no libFuzzer, any compiler). It feeds every file under the directories
// given to LLVMFuzzerTestOneInput, in sorted order, printing each name first
// so a failing input is named in the test log.
//
//   fuzz_<harness>_replay SEED_DIR... [--optional DIR]...
//
// A SEED_DIR must exist and hold at least one file (the committed minimal
// seeds, so the test can never pass on zero inputs); an --optional DIR (the
// regressions folder, empty until a fuzzer finds something) may be absent.
// Files named README* and dotfiles are skipped. Exit 0 when every input ran;
// a finding aborts (or throws out of) the harness, which fails the test.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

namespace fs = std::filesystem;

bool Skipped(const fs::path& file) {
  const std::string name = file.filename().string();
  return name.empty() || name[0] == '.' || name.rfind("README", 0) == 0;
}

// Every regular file under `dir`, sorted; false when `dir` is not a directory.
bool ListInputs(const fs::path& dir, std::vector<fs::path>* files) {
  if (!fs::is_directory(dir)) return false;
  std::vector<fs::path> found;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() && !Skipped(entry.path())) found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());
  files->insert(files->end(), found.begin(), found.end());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--optional") {
      if (++i == argc) {
        std::fprintf(stderr, "replay: --optional needs a directory\n");
        return 2;
      }
      if (!ListInputs(argv[i], &files)) std::printf("replay: %s absent, skipped\n", argv[i]);
      continue;
    }
    const size_t before = files.size();
    if (!ListInputs(arg, &files) || files.size() == before) {
      std::fprintf(stderr, "replay: seed directory %s is missing or holds no input\n", arg.c_str());
      return 1;
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "replay: no inputs ran (usage: %s SEED_DIR... [--optional DIR]...)\n", argv[0]);
    return 1;
  }
  for (const fs::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "replay: cannot read %s\n", file.c_str());
      return 1;
    }
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::printf("replay: %s (%zu bytes)\n", file.c_str(), bytes.size());
    std::fflush(stdout);
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("replay: %zu inputs ran\n", files.size());
  return 0;
}
