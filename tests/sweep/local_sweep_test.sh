#!/usr/bin/env bash
# odori sweep, local backend, on tests/sweep/tiny_grid.yaml (8 cells: the
# demo's first second x velocity x torque, and 4 cells that fail to run):
#  1. the sweep completes every cell it can and records the others (exit 1),
#     sweep.csv has one row per cell, the heatmap and both indexes exist;
#  2. a rerun skips the finished cells (their results untouched) and reruns
#     only the failed ones; --set changes the command line, so it reruns all;
#  3. a sweep file with an error, and a --set on a grid key, fail with exit 2
#     before any cell runs; a folder odori did not write is refused.
# Usage: local_sweep_test.sh ODORI SCRATCH_DIR   (run from the source root)
set -uo pipefail
odori=$1
scratch=$2
rm -rf "$scratch" && mkdir -p "$scratch"
out=$scratch/tiny
fail() { echo "FAIL: $*" >&2; exit 1; }

"$odori" sweep tests/sweep/tiny_grid.yaml --quick --no-render -j 2 --out "$out" 2>"$scratch/run1.err"
code=$?
cat "$scratch/run1.err"
[ "$code" -eq 1 ] || fail "first sweep: exit $code, expected 1 (4 cells cannot run)"
csv=$out/sweep.csv
[ -f "$csv" ] || fail "no $csv"
[ "$(tail -n +2 "$csv" | wc -l)" -eq 8 ] || fail "sweep.csv has $(tail -n +2 "$csv" | wc -l) rows, expected 8"
/usr/bin/python3 - "$csv" <<'PY' || exit 1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
demo = [r for r in rows if r["experiment"] == "demo"]
bad = [r for r in rows if r["experiment"] == "unknown_joint"]
assert len(demo) == 4 and len(bad) == 4, rows
for r in demo:
    assert r["status"] in ("pass", "fail") and r["verdict"] == r["status"], r
    assert float(r["rms_error_rad"]) > 0 and float(r["time_total_s"]) > 0, r
    assert r["velocity_ratio"] and float(r["velocity_ratio"]) <= 1 + 1e-9, r
for r in bad:
    assert r["status"] == "error" and r["exit_status"] == "2", r
    assert "NOT_A_JOINT" in r["message"], r
# the grid columns carry each cell's values, the last axis fastest
assert [r["fit.limits.torque.scale"] for r in demo] == ["null", "0.9", "null", "0.9"], demo
assert [r["fit.limits.velocity.scale"] for r in demo] == ["0.8", "0.8", "1.0", "1.0"], demo
assert all(r["torque_ratio"] == "" for r in demo if r["fit.limits.torque.scale"] == "null"), demo
print("sweep.csv: 4 verdicts, 4 recorded errors")
PY
for f in heatmap.png index.html index.md; do [ -s "$out/$f" ] || fail "no $out/$f"; done
[ "$(head -c 8 "$out/heatmap.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "heatmap.png is not a PNG"
grep -q "NOT_A_JOINT" "$out/index.html" || fail "index.html does not list the cells that failed to run"
first=$out/demo__velocity.scale=0.8__torque.scale=null
[ -f "$first/summary.json" ] || fail "no $first/summary.json"
stamp=$(stat -c %Y.%i "$first/summary.json")

# 2. resume: the 4 finished cells are skipped, the 4 failed ones run again
sleep 1
"$odori" sweep tests/sweep/tiny_grid.yaml --quick --no-render -j 2 --out "$out" 2>"$scratch/run2.err"
code=$?
cat "$scratch/run2.err"
[ "$code" -eq 1 ] || fail "rerun: exit $code, expected 1"
grep -q "4 finished before, 4 to run" "$scratch/run2.err" || fail "rerun did not skip the 4 finished cells"
[ "$(stat -c %Y.%i "$first/summary.json")" = "$stamp" ] || fail "rerun rewrote a finished cell"
"$odori" sweep tests/sweep/tiny_grid.yaml --quick --no-render --set replay.physics_dt_s=0.001 -j 2 --out "$out" \
  2>"$scratch/run3.err"
grep -q "0 finished before, 8 to run" "$scratch/run3.err" || { cat "$scratch/run3.err"; fail "a new --set did not rerun every cell"; }

# --collect only reads: same rows again
"$odori" sweep tests/sweep/tiny_grid.yaml --quick --no-render --set replay.physics_dt_s=0.001 --collect --out "$out" \
  2>"$scratch/collect.err"
[ $? -eq 1 ] || fail "--collect: expected exit 1 (4 cells without a verdict)"
grep -q "4 of 8 cells have a verdict" "$scratch/collect.err" || { cat "$scratch/collect.err"; fail "--collect summary"; }

# 3. bad input: exit 2 before any cell, one message naming the file or key
expect_2() {
  local what=$1 needle=$2; shift 2
  "$@" >"$scratch/bad.out" 2>"$scratch/bad.err"
  local code=$?
  [ "$code" -eq 2 ] || { cat "$scratch/bad.err"; fail "$what: exit $code, expected 2"; }
  grep -q -- "$needle" "$scratch/bad.err" || { cat "$scratch/bad.err"; fail "$what: message lacks '$needle'"; }
  [ "$(wc -l <"$scratch/bad.err")" -eq 1 ] || { cat "$scratch/bad.err"; fail "$what: more than one line"; }
}
printf 'experiments: [%s/experiments/demo.yaml]\ngrid: {fit.limits.velocity.scal: [0.8]}\n' "$PWD" >"$scratch/typo.yaml"
expect_2 "unknown grid key" "unknown key fit.limits.velocity.scal" "$odori" sweep "$scratch/typo.yaml" --out "$scratch/t1"
printf 'experiments: [%s/experiments/demo.yaml]\ngrid: {fit.limits.velocity.scale: [0.8, -1]}\n' "$PWD" >"$scratch/range.yaml"
expect_2 "out-of-range grid value" "velocity.scale=-1" "$odori" sweep "$scratch/range.yaml" --out "$scratch/t2"
printf 'experiments: [missing.yaml]\n' >"$scratch/nofile.yaml"
expect_2 "missing experiment" "nofile.yaml:1: experiments: missing.yaml is not a file" \
  "$odori" sweep "$scratch/nofile.yaml" --out "$scratch/t3"
printf 'experiment: [a.yaml]\n' >"$scratch/key.yaml"
expect_2 "unknown sweep key" "unknown key experiment" "$odori" sweep "$scratch/key.yaml" --out "$scratch/t4"
expect_2 "--set on a grid key" "is a grid key" \
  "$odori" sweep tests/sweep/tiny_grid.yaml --set fit.limits.velocity.scale=0.5 --out "$scratch/t5"
mkdir -p "$scratch/mine" && echo precious >"$scratch/mine/notes.txt"
expect_2 "a folder odori did not write" "is not a sweep folder" \
  "$odori" sweep tests/sweep/tiny_grid.yaml --quick --no-render --out "$scratch/mine"
[ "$(cat "$scratch/mine/notes.txt")" = precious ] || fail "the user's file changed"
for t in t1 t2 t3 t4 t5; do [ ! -e "$scratch/$t" ] || fail "$t: a bad sweep created its folder"; done

# the thesis grid: every one of its 18 cells' configs is valid, and the
# Slurm script for it is valid bash with one array task per cell
"$odori" sweep experiments/sweeps/thesis_grid.yaml --backend slurm --dry-run --out "$scratch/thesis" \
  >"$scratch/thesis.sbatch" 2>"$scratch/thesis.err" || { cat "$scratch/thesis.err"; fail "thesis grid dry run"; }
grep -q "^#SBATCH --array=0-17$" "$scratch/thesis.sbatch" || fail "thesis grid: not 18 array tasks"
bash -n "$scratch/thesis.sbatch" || fail "thesis grid: the sbatch script is not valid bash"
[ ! -e "$scratch/thesis" ] || fail "--dry-run created the sweep folder"
echo "PASS: local sweep"
