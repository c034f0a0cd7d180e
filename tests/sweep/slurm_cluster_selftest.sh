#!/usr/bin/env bash
# Self-test of tests/sweep/slurm_cluster.sh against a real single-node Slurm:
# start the cluster, run a 4-task job array, check every task's output file
# and exit status, check that the failure detection itself works (a second
# array in which one task exits 1 must be reported), stop the cluster.
#
# Usage: slurm_cluster_selftest.sh [STATE_DIR] [--fail-task N]
#   STATE_DIR     scratch directory (wiped); default ./slurm_selftest_state
#   --fail-task N make task N of the main array exit 1: the self-test must
#                 then FAIL (used to show that failures are caught)
# Exit status 0 on success, 1 on any failure (with a "FAIL:" message).
# Must run as root (CI does).
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
state=
fail_task=-1
while [ $# -gt 0 ]; do
  case $1 in
    --fail-task) fail_task=$2; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) state=$1; shift ;;
  esac
done
state=${state:-$PWD/slurm_selftest_state}

# shellcheck source=slurm_cluster.sh
source "$here/slurm_cluster.sh"

msg() { echo "slurm_cluster_selftest: $*" >&2; }
fail() {
  msg "FAIL: $*"
  exit 1
}
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }

# shellcheck disable=SC2317  # invoked by the EXIT trap
finish() {
  local rc=$? t
  t=$(now)
  if ! slurm_cluster_stop "$state"; then
    msg "FAIL: slurm_cluster_stop left processes running"
    rc=1
  fi
  msg "stop took $(elapsed "$t" "$(now)") s"
  if [ "$rc" = 0 ]; then msg "PASS (total $(elapsed "$t_begin" "$(now)") s)"; fi
  exit "$rc"
}
t_begin=$(now)
trap finish EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# --- start -------------------------------------------------------------------
t=$(now)
slurm_cluster_start "$state" || fail "the Slurm cluster did not start (logs above)"
msg "cluster up in $(elapsed "$t" "$(now)") s: node $SLURM_CLUSTER_NODE idle, SLURM_CONF=$SLURM_CONF"

work=$state/work
mkdir -p "$work"
cat >"$work/task.sh" <<'EOF'
#!/bin/bash
# one array task: record task id + host, and start/end time
t=$SLURM_ARRAY_TASK_ID
d=$SELFTEST_OUT
start=$(date +%s.%N)
sleep 2
echo "$t $(hostname)" >"$d/task_$t.txt"
echo "$SLURM_ARRAY_JOB_ID $start $(date +%s.%N)" >"$d/time_$t.txt"
if [ "$t" = "$SELFTEST_FAIL_TASK" ]; then exit 1; fi
exit 0
EOF
chmod +x "$work/task.sh"

# submit_array <outdir> <failing task or -1>  -> prints the array job id
submit_array() {
  mkdir -p "$1"
  SELFTEST_OUT=$1 SELFTEST_FAIL_TASK=$2 \
    sbatch --parsable --array=0-3 --time=5 --job-name=selftest \
           --chdir="$1" --output="$1/slurm-%A_%a.out" "$work/task.sh"
}

# wait_array <id>: poll squeue until no task of the array is pending/running
# (bounded: 90 s)
wait_array() {
  local id=$1 t0=$SECONDS out
  while :; do
    out=$(squeue -h -j "$id" -t PD,R,CG,CF,S -o '%i %T' 2>&1) ||
      { msg "squeue failed: $out"; return 1; }
    [ -z "$out" ] && return 0
    if ((SECONDS - t0 > 90)); then
      msg "array $id not finished after 90 s:"; echo "$out" >&2
      return 1
    fi
    sleep 0.5
  done
}

# check_array <id> <outdir>: all 4 tasks wrote the right file and ended with
# JobState=COMPLETED ExitCode=0:0, according to both the controller
# (scontrol show job, records kept MinJobAge=600 s) and the job-completion log
# (jobcomp/filetxt).  Prints what is wrong; returns non-zero if anything is.
check_array() {
  local id=$1 dir=$2 bad=0 i line task js ec host n
  host=$(hostname)
  for i in 0 1 2 3; do
    if [ ! -f "$dir/task_$i.txt" ]; then
      msg "task $i of $id: no output file $dir/task_$i.txt"; bad=1
    elif [ "$(cat "$dir/task_$i.txt")" != "$i $host" ]; then
      msg "task $i of $id: $dir/task_$i.txt is '$(cat "$dir/task_$i.txt")', want '$i $host'"; bad=1
    fi
  done

  # controller view: one line per array task
  local -A seen=()
  n=0
  while read -r line; do
    [ -n "$line" ] || continue
    task=$(grep -o ' ArrayTaskId=[^ ]*' <<<"$line" | cut -d= -f2)
    js=$(grep -o ' JobState=[^ ]*' <<<"$line" | cut -d= -f2)
    ec=$(grep -o ' ExitCode=[^ ]*' <<<"$line" | cut -d= -f2)
    n=$((n + 1)); seen[$task]=1
    if [ "$js" != COMPLETED ] || [ "$ec" != 0:0 ]; then
      msg "task $task of $id: scontrol says JobState=$js ExitCode=$ec"; bad=1
    fi
  done < <(scontrol -o show job "$id" 2>&1)
  for i in 0 1 2 3; do
    [ -n "${seen[$i]:-}" ] || { msg "task $i of $id: not in 'scontrol show job $id'"; bad=1; }
  done
  [ $n = 4 ] || { msg "array $id: scontrol shows $n task records, want 4"; bad=1; }

  # job-completion log: written by slurmctld when each task ends (give it a
  # moment in case the last record is not flushed yet)
  for ((i = 0; i < 20; i++)); do
    [ "$(grep -c " ArrayJobId=$id " "$SLURM_CLUSTER_JOBCOMP_LOG" 2>/dev/null)" -ge 4 ] && break
    sleep 0.25
  done
  for i in 0 1 2 3; do
    line=$(grep " ArrayJobId=$id ArrayTaskId=$i " "$SLURM_CLUSTER_JOBCOMP_LOG" 2>/dev/null)
    if [ -z "$line" ]; then
      msg "task $i of $id: no record in $SLURM_CLUSTER_JOBCOMP_LOG"; bad=1; continue
    fi
    js=$(grep -o ' JobState=[^ ]*' <<<"$line" | cut -d= -f2)
    ec=$(grep -o ' ExitCode=[^ ]*' <<<"$line" | cut -d= -f2)
    if [ "$js" != COMPLETED ] || [ "$ec" != 0:0 ]; then
      msg "task $i of $id: jobcomp log says JobState=$js ExitCode=$ec"; bad=1
    fi
  done
  return $bad
}

# max_overlap <outdir>: how many tasks ran at the same time (from time_*.txt)
max_overlap() {
  cat "$1"/time_*.txt 2>/dev/null | awk '
    { s[NR] = $2; e[NR] = $3 }
    END { m = 0
          for (i = 1; i <= NR; i++) { c = 0
            for (j = 1; j <= NR; j++) if (s[j] <= s[i] && s[i] < e[j]) c++
            if (c > m) m = c }
          print m }'
}

show_task_logs() {
  local f
  for f in "$1"/slurm-*.out; do
    [ -s "$f" ] && { echo "--- $f"; cat "$f"; } >&2
  done
  echo "--- slurmd.log (tail)" >&2
  tail -n 20 "$state/slurmd.log" >&2
}

# --- main array: all four tasks must succeed -------------------------------------
t=$(now)
id=$(submit_array "$work/ok" "$fail_task") || fail "sbatch failed: $id"
msg "submitted array job $id (4 tasks)"
wait_array "$id" || { show_task_logs "$work/ok"; fail "array $id did not finish"; }
msg "array $id finished in $(elapsed "$t" "$(now)") s"
if ! check_array "$id" "$work/ok"; then
  show_task_logs "$work/ok"
  fail "array $id: some task did not produce its file or did not exit 0 (see above)"
fi
ov=$(max_overlap "$work/ok")
[ "$ov" -ge 2 ] || fail "array $id: tasks ran one at a time (max overlap $ov); expected 2 at once on $(nproc) cores"
msg "array $id: 4 files correct, 4 tasks COMPLETED with exit code 0, up to $ov ran at once"

# --- the checker must catch a failing task ---------------------------------------
t=$(now)
id2=$(submit_array "$work/bad" 2) || fail "sbatch failed: $id2"
wait_array "$id2" || { show_task_logs "$work/bad"; fail "array $id2 did not finish"; }
if check_array "$id2" "$work/bad" 2>"$work/bad/check.err"; then
  fail "array $id2: task 2 exited 1 but check_array reported success"
fi
if ! grep -q "task 2 of $id2: scontrol says JobState=FAILED ExitCode=1:0" "$work/bad/check.err" ||
   ! grep -q "task 2 of $id2: jobcomp log says JobState=FAILED ExitCode=1:0" "$work/bad/check.err"; then
  cat "$work/bad/check.err" >&2
  fail "array $id2: the failing task 2 was not reported as expected"
fi
if [ "$(grep -c . "$work/bad/check.err")" != 2 ]; then
  cat "$work/bad/check.err" >&2
  fail "array $id2: tasks other than 2 were reported as failed"
fi
msg "array $id2 with a failing task 2: detected ($(elapsed "$t" "$(now)") s)"
exit 0
