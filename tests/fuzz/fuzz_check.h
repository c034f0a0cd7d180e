// FUZZ_CHECK: the harnesses' invariant check. A broken invariant prints the
// condition and aborts, which libFuzzer (and the replay driver's ctest)
// reports as a crash with the input that caused it.
#pragma once

#include <cstdio>
#include <cstdlib>

#define FUZZ_CHECK(cond, ...)                                                \
  do {                                                                       \
    if (!(cond)) {                                                           \
      std::fprintf(stderr, "%s:%d: FUZZ_CHECK(%s) failed: ", __FILE__, __LINE__, #cond); \
      std::fprintf(stderr, __VA_ARGS__);                                     \
      std::fprintf(stderr, "\n");                                            \
      std::abort();                                                          \
    }                                                                        \
  } while (0)

// An expected rejection; with ODORI_FUZZ_VERBOSE=1 in the environment its
// message is printed (to see whether a seed is accepted or rejected, and why).
inline int FuzzRejected(const char* what) {
  static const bool verbose = std::getenv("ODORI_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "rejected: %s\n", what);
  return 0;
}
