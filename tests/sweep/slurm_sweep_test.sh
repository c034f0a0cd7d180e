#!/usr/bin/env bash
# odori sweep --backend slurm against a real single-node Slurm (slurmctld,
# slurmd and munged on this machine, started and stopped here by
# tests/sweep/slurm_cluster.sh) on tests/sweep/tiny_grid.yaml:
#  1. --dry-run prints the job-array script (8 tasks) and creates nothing;
#  2. the sweep submits one job array, Slurm runs the 8 cells, --collect
#     gathers them: 4 verdicts and 4 recorded errors (exit 1);
#  3. a cell run by Slurm gives the same spline.json bytes as the same
#     `odori run` on this machine;
#  4. while the job runs, a second run of its cells is refused (exit 2);
#     after it, a resubmission sends only the 4 cells without a verdict.
# Usage: slurm_sweep_test.sh ODORI SCRATCH_DIR   (run from the source root)
set -uo pipefail
odori=$(realpath "$1")
scratch=$2
rm -rf "$scratch" && mkdir -p "$scratch"
scratch=$(realpath "$scratch")
out=$scratch/tiny
fail() { echo "FAIL: $*" >&2; exit 1; }
flags=(--quick --no-render)

# 1. the dry run needs no cluster
"$odori" sweep tests/sweep/tiny_grid.yaml --backend slurm --dry-run "${flags[@]}" --out "$out" >"$scratch/dry.sbatch" \
  || fail "--dry-run failed"
grep -q "^#SBATCH --array=0-7$" "$scratch/dry.sbatch" || fail "--dry-run: not 8 array tasks"
bash -n "$scratch/dry.sbatch" || fail "--dry-run: the script is not valid bash"
[ ! -e "$out" ] || fail "--dry-run created $out"

source tests/sweep/slurm_cluster.sh
state=$scratch/cluster
trap 'slurm_cluster_stop "$state"' EXIT
slurm_cluster_start "$state" || fail "the Slurm cluster did not start"

wait_for_job() {
  local job=$1
  for _ in $(seq 600); do
    [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && return 0
    sleep 0.5
  done
  squeue; fail "job $job still queued or running after 300 s"
}

# 2. submit, wait, collect
"$odori" sweep tests/sweep/tiny_grid.yaml --backend slurm "${flags[@]}" --out "$out" 2>"$scratch/submit.err" \
  || { cat "$scratch/submit.err"; fail "submission failed"; }
cat "$scratch/submit.err"
job=$(cat "$out/slurm/job_id")
grep -q "submitted Slurm job $job (8 of 8 cells" "$scratch/submit.err" || fail "submission message"
# while the job is on the cluster, no second run of its cells: exit 2 naming the job
if [ -n "$(squeue -h -j "$job")" ]; then
  "$odori" sweep tests/sweep/tiny_grid.yaml --backend slurm "${flags[@]}" --out "$out" 2>"$scratch/busy.err"
  code=$?
  [ "$code" -eq 2 ] && grep -q "Slurm job $job of this sweep is still queued or running" "$scratch/busy.err" \
    || { cat "$scratch/busy.err"; fail "a resubmission during job $job: exit $code, expected 2 naming the job"; }
  "$odori" sweep tests/sweep/tiny_grid.yaml -j 2 "${flags[@]}" --out "$out" 2>"$scratch/busy.err"
  [ $? -eq 2 ] || { cat "$scratch/busy.err"; fail "a local run during job $job was not refused"; }
  [ "$(cat "$out/slurm/job_id")" = "$job" ] || fail "the refused resubmission replaced the job id"
else
  fail "job $job (8 cells of seconds each) ended before the busy check: squeue does not see it"
fi
wait_for_job "$job"
"$odori" sweep tests/sweep/tiny_grid.yaml --collect "${flags[@]}" --out "$out" 2>"$scratch/collect.err"
code=$?
cat "$scratch/collect.err"
[ "$code" -eq 1 ] || fail "--collect: exit $code, expected 1 (4 cells cannot run)"
grep -q "4 of 8 cells have a verdict (4 pass)" "$scratch/collect.err" || fail "--collect: not 4 verdicts"
[ "$(tail -n +2 "$out/sweep.csv" | wc -l)" -eq 8 ] || fail "sweep.csv rows"
[ "$(grep -c ',error,2,' "$out/sweep.csv")" -eq 4 ] || fail "sweep.csv: not 4 recorded errors"
grep -q "NOT_A_JOINT" "$out/sweep.csv" || fail "sweep.csv: the errors lack their message"
for f in heatmap.png index.html; do [ -s "$out/$f" ] || fail "no $out/$f"; done
ls "$out"/logs/slurm-"$job"_*.out >/dev/null 2>&1 || fail "no Slurm task output files for job $job"

# 3. the cluster ran exactly the cell's command
cell=demo__velocity.scale=0.8__torque.scale=0.9
"$odori" run experiments/demo.yaml --out "$scratch/direct" --set motion.duration_s=1 --set refine.levels=1 \
  --set fit.limits.velocity.scale=0.8 --set fit.limits.torque.scale=0.9 "${flags[@]}" >/dev/null 2>&1
cmp "$scratch/direct/spline.json" "$out/$cell/spline.json" || fail "$cell: Slurm's spline.json differs from a direct run"

# 4. resubmission: only the cells without a verdict
"$odori" sweep tests/sweep/tiny_grid.yaml --backend slurm "${flags[@]}" --out "$out" 2>"$scratch/resubmit.err" \
  || { cat "$scratch/resubmit.err"; fail "resubmission failed"; }
grep -q "(4 of 8 cells; 4 finished before)" "$scratch/resubmit.err" || { cat "$scratch/resubmit.err"; fail "resubmission"; }
grep -q "^#SBATCH --array=0-3$" "$out/slurm/sweep.sbatch" || fail "resubmission: not 4 array tasks"
wait_for_job "$(cat "$out/slurm/job_id")"
echo "PASS: slurm sweep (job $job)"
