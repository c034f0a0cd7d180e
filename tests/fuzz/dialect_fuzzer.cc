// libFuzzer harness: LoadDialectFile on arbitrary text. The loader takes a
// path, so each input is written to one temporary file per process
// (/tmp/odori-fuzz-dialect-<pid>.yaml, removed after each input).
// MotionInputError is the expected rejection; any other exception (a YAML exception included),
// a sanitizer report or an accepted dialect with bad axes is a finding.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "fuzz_check.h"
#include "motion/skeleton_dialect.h"

namespace {

const std::string& TempPath() {
  static const std::string path = "/tmp/odori-fuzz-dialect-" + std::to_string(getpid()) + ".yaml";
  return path;
}

// Removes the temporary file when the input is done (libFuzzer may end the
// process with _Exit, so atexit would leave it behind); only a crash inside
// the loader leaves it, and libFuzzer saves that input anyway.
struct RemoveOnExit {
  ~RemoveOnExit() { std::remove(TempPath().c_str()); }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = TempPath();
  const RemoveOnExit remove_after_this_input;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  FUZZ_CHECK(file != nullptr, "cannot write %s", path.c_str());
  FUZZ_CHECK(std::fwrite(data, 1, size, file) == size && std::fclose(file) == 0, "cannot write %s", path.c_str());

  odori::SkeletonDialect dialect;
  try {
    dialect = odori::LoadDialectFile(path);
  } catch (const odori::MotionInputError& e) {
    return FuzzRejected(e.what());  // the expected outcome for a bad file
  }
  // what skeleton_dialect.h promises of an accepted dialect
  FUZZ_CHECK(dialect.name == path, "name %s", dialect.name.c_str());
  for (int s = 0; s < odori::kNumSegments; ++s) FUZZ_CHECK(!dialect.joints[s].empty(), "segment %d has no joint", s);
  for (int s = 0; s < odori::kNumTrunkSegments; ++s) {
    FUZZ_CHECK(std::abs(dialect.up[s].norm() - 1.0) < 1e-12 && std::abs(dialect.left[s].norm() - 1.0) < 1e-12,
               "segment %d axes not unit", s);
    FUZZ_CHECK(std::abs(dialect.up[s].dot(dialect.left[s])) < 1e-12, "segment %d up and left not orthogonal", s);
  }
  return 0;
}
