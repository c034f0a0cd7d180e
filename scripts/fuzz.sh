#!/usr/bin/env bash
# Fuzzes every libFuzzer harness of tests/fuzz for SECONDS each and prints a
# summary table (executions, coverage cov: and features ft: of libFuzzer's
# last stats line). Builds build-asan/ with clang, ASan, UBSan and
# ODORI_FUZZ=ON when needed (scripts/sanitize.sh), generates the seed corpora
# into build-asan/fuzz-corpus/<harness>/ (tests/fuzz/gen_corpus.py) and keeps
# crash inputs in build-asan/fuzz-artifacts/<harness>/.
#
# Usage: scripts/fuzz.sh [SECONDS] [HARNESS...]
#   SECONDS default $ODORI_FUZZ_SECONDS, else 60; harnesses: bvh retarget config dialect.
# Exit status: nonzero when any harness found a crash (or could not run).
# A found crash becomes a regression test: minimize it
#   build-asan/tests/fuzz/fuzz_<h> -minimize_crash=1 -runs=10000 -exact_artifact_path=MIN ARTIFACT
# and copy MIN to tests/fuzz/regressions/<h>/<what-it-breaks> (see tests/fuzz/README.md).
set -uo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-${ODORI_FUZZ_SECONDS:-60}}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(bvh retarget config dialect)
build=build-asan

targets=""
for h in "${harnesses[@]}"; do targets+=" fuzz_$h"; done
ODORI_SANITIZE_BUILD_ONLY=1 ODORI_SANITIZE_TARGETS="$targets" bash scripts/sanitize.sh || exit 2

failed=0
rows=()
for h in "${harnesses[@]}"; do
  bash tests/fuzz/run_fuzzer.sh "$build/tests/fuzz/fuzz_$h" "$h" "$build" "$seconds" || failed=1
  rows+=("$(cat "$build/fuzz-logs/$h.summary" 2>/dev/null || echo "$h ? ? ? NO-RUN")")
done

echo
echo "fuzz summary (${seconds} s per harness; logs in $build/fuzz-logs/)"
printf '%-10s %12s %8s %8s  %s\n' harness execs cov ft result
for row in "${rows[@]}"; do
  read -r h execs cov ft result <<<"$row"
  printf '%-10s %12s %8s %8s  %s\n' "$h" "$execs" "$cov" "$ft" "$result"
  if [ "$result" != ok ]; then
    sed -nE 's/.*Test unit written to (.*)/           artifact: \1/p' "$build/fuzz-logs/$h.log" 2>/dev/null
  fi
done
exit $failed
