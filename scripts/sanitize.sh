#!/usr/bin/env bash
# Builds the whole suite with clang, AddressSanitizer and UBSan in build-asan/
# (ODORI_FUZZ=ON: the same build also holds the libFuzzer harnesses, so CI
# compiles once for both) and runs ctest there with the sanitizers halting on
# the first error. Installs clang, the compiler-rt runtimes and llvm (the
# symbolizer) when missing, like scripts/setup.sh (run that first: it
# installs the project's own Debian packages).
#
# Usage: scripts/sanitize.sh [CTEST_ARGS...]
#   default CTEST_ARGS: the unit tests, -LE '^(experiments|fuzz)$' -E '^RealClipFitTest[.]'
#   (too slow under ASan: the experiments label runs whole pipeline configs,
#   and tests/fit/real_clip_fit_test.cc's four fits of real clips take
#   70-360 s each under ASan, 880 CPU s, about 8 min at -j 2 on top of the
#   rest's 4 min; fuzz runs the fuzzers:
#   ctest --test-dir build-asan -L '^fuzz$').
#   ODORI_SANITIZE_BUILD_ONLY=1 builds and stops; ODORI_SANITIZE_TARGETS="a b"
#   builds only those targets (scripts/fuzz.sh); ODORI_JOBS (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=build-asan
jobs=${ODORI_JOBS:-2}

# the compiler and tools of the sanitized build, installed when missing
source scripts/install_missing.sh
install_missing sanitize clang libclang-rt-14-dev llvm cmake pkg-config

# the sanitizers' run-time settings, also for the test discovery at build time
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:check_initialization_order=1
export LSAN_OPTIONS=suppressions=$root/tests/fuzz/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
if command -v llvm-symbolizer >/dev/null; then export ASAN_SYMBOLIZER_PATH=$(command -v llvm-symbolizer); fi

# configure once with clang (a build-asan/ from another compiler is an error)
if [ -f "$build/CMakeCache.txt" ]; then
  if ! grep -q '^CMAKE_CXX_COMPILER:.*clang' "$build/CMakeCache.txt"; then
    echo "sanitize: $build/ was configured with another compiler; remove it" >&2
    exit 2
  fi
else
  CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DODORI_FUZZ=ON -DODORI_BUILD_BENCH=OFF >/dev/null
fi
start=$(date +%s)
targets=()
for t in ${ODORI_SANITIZE_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build" -j "$jobs" "${targets[@]}"
echo "sanitize: build took $(( $(date +%s) - start )) s"
if [ "${ODORI_SANITIZE_BUILD_ONLY:-0}" = 1 ]; then exit 0; fi

if [ $# -eq 0 ]; then set -- -LE '^(experiments|fuzz)$' -E '^RealClipFitTest[.]'; fi
start=$(date +%s)
status=0
ctest --test-dir "$build" --output-on-failure -j "$jobs" "$@" || status=$?
echo "sanitize: ctest took $(( $(date +%s) - start )) s"
exit $status
