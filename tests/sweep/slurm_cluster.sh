# shellcheck shell=bash
# A real single-node Slurm cluster (slurmctld + slurmd + a private munged) on
# localhost, confined to one state directory.  Meant to be *sourced* by test
# scripts:
#
#   source tests/sweep/slurm_cluster.sh
#   trap 'slurm_cluster_stop "$state"' EXIT
#   slurm_cluster_start "$state"      # exports SLURM_CONF; node is idle on return
#   sbatch ... ; squeue ... ; scontrol ...
#   slurm_cluster_stop "$state"       # idempotent
#
# Everything (munge key/socket/log, slurm.conf, spool/state dirs, pid and log
# files, the job-completion log) lives in <state_dir>; nothing system-wide is
# read or touched (/etc/munge, /etc/slurm, the system munged are not used).
# The daemons run as the invoking user; CI runs this as root (SlurmUser=root).
#
# Requires the Debian 12 packages slurm-wlm (slurmctld, slurmd, slurm-client)
# and munge.  Slurm 22.05.
#
# After slurm_cluster_start these are set (for the caller's information):
#   SLURM_CONF                 <state_dir>/slurm.conf (exported)
#   SLURM_CLUSTER_NODE         the node name (hostname -s)
#   SLURM_CLUSTER_JOBCOMP_LOG  jobcomp/filetxt file: one line per finished job
#                              (array task), with JobState= and ExitCode=
# If SLURM_CLUSTER_EXTRA_CONF is set, its text is appended to slurm.conf.

_slurm_cluster_msg() { echo "slurm_cluster: $*" >&2; }

# Absolute, symlink-free path of a (possibly not yet existing) directory.
_slurm_cluster_dir() {
  local d=$1
  [ -n "$d" ] || { _slurm_cluster_msg "no state_dir given"; return 1; }
  mkdir -p -- "$d" || return 1
  (cd -- "$d" && pwd -P)
}

# Sets _sc_comm, _sc_ppid, _sc_state of pid $1 from /proc/$1/stat (comm may
# contain spaces and parentheses).  Builtins only: this runs for every process.
_slurm_cluster_stat() {
  local st rest
  { read -r st <"/proc/$1/stat"; } 2>/dev/null || return 1
  rest=${st##*) }
  _sc_comm=${st#*(}
  _sc_comm=${_sc_comm%) *}
  _sc_state=${rest%% *}
  rest=${rest#* }
  _sc_ppid=${rest%% *}
}

# Pids of the processes of the cluster in state dir $1, found through /proc
# (so this also catches daemons of an earlier, killed run whose pid files are
# stale or gone):
#  - slurmctld, slurmd, munged whose command line names a file in $1 (they are
#    started with -f $1/slurm.conf resp. --key-file=$1/munge.key);
#  - slurmstepd (job step daemons) and slurmscriptd (slurmctld's helper)
#    whose environment carries SLURM_CONF=$1/slurm.conf (the daemons are
#    started with it exported and pass it on);
#  - job processes: the environment has SLURM_JOB_ID and SLURM_CONF=$1/...,
#    or the command line runs a batch script from the spool dir, or a descendant
#    of a slurmstepd or job process.
# Output lines: "pid kind", kind one of slurmctld slurmd munged slurmstepd job.
# Zombies and kernel threads are skipped.
_slurm_cluster_pids() {
  local dir=$1 p kind e cmd has_conf has_job short=/nonexistent
  [ -s "$dir/short_link" ] && read -r short <"$dir/short_link"
  local -a args envv
  local -A parent=() mark=()
  for p in /proc/[0-9]*; do
    p=${p#/proc/}
    { [ "$p" = "$$" ] || [ "$p" = "$BASHPID" ]; } && continue
    _slurm_cluster_stat "$p" || continue
    case $_sc_state in ''|Z|X) continue ;; esac
    parent[$p]=$_sc_ppid
    { mapfile -d '' -t args <"/proc/$p/cmdline"; } 2>/dev/null || continue
    [ ${#args[@]} -gt 0 ] || continue
    cmd=" ${args[*]} "
    kind=
    case $_sc_comm in
      slurmctld|slurmd|munged)
        case $cmd in
          *" -f $dir/slurm.conf "*|*" --key-file=$dir/munge.key "*) kind=$_sc_comm ;;
        esac ;;
    esac
    if [ -z "$kind" ]; then
      case $cmd in *"$dir/spool/"*|*"$short/d/spool/"*) kind=job ;; esac
    fi
    if [ -z "$kind" ] && { mapfile -d '' -t envv <"/proc/$p/environ"; } 2>/dev/null; then
      has_conf=0 has_job=0
      for e in "${envv[@]}"; do
        case $e in
          "SLURM_CONF=$dir/slurm.conf") has_conf=1 ;;
          SLURM_JOB_ID=*) has_job=1 ;;
        esac
      done
      if [ $has_conf = 1 ]; then
        if [ "$_sc_comm" = slurmstepd ]; then kind=slurmstepd
        elif [ "$_sc_comm" = slurmscriptd ]; then kind=slurmctld
        elif [ $has_job = 1 ]; then kind=job
        fi
      fi
    fi
    [ -n "$kind" ] && mark[$p]=$kind
  done
  # descendants of step daemons and job processes are job processes
  local changed=1
  while [ $changed = 1 ]; do
    changed=0
    for p in "${!parent[@]}"; do
      [ -n "${mark[$p]:-}" ] && continue
      case ${mark[${parent[$p]}]:-} in
        slurmstepd|job) mark[$p]=job; changed=1 ;;
      esac
    done
  done
  for p in "${!mark[@]}"; do echo "$p ${mark[$p]}"; done
}

# True if pid $1 exists and is not a zombie.
_slurm_cluster_alive() {
  _slurm_cluster_stat "$1" || return 1
  case $_sc_state in ''|Z|X) return 1 ;; esac
  return 0
}

# SIGTERM the given pids, wait up to $1 seconds, then SIGKILL survivors and
# wait again (bounded, 5 s).
_slurm_cluster_kill() {
  local bound=$1 p i alive
  shift
  [ $# -gt 0 ] || return 0
  kill -TERM "$@" 2>/dev/null || true
  for ((i = 0; i < bound * 10; i++)); do
    alive=0
    for p in "$@"; do _slurm_cluster_alive "$p" && alive=1; done
    [ $alive = 0 ] && return 0
    sleep 0.1
  done
  for p in "$@"; do
    if _slurm_cluster_alive "$p"; then
      _slurm_cluster_msg "pid $p ($(cat "/proc/$p/comm" 2>/dev/null)) still there after ${bound}s; SIGKILL"
      kill -KILL "$p" 2>/dev/null || true
    fi
  done
  for ((i = 0; i < 50; i++)); do
    alive=0
    for p in "$@"; do _slurm_cluster_alive "$p" && alive=1; done
    [ $alive = 0 ] && return 0
    sleep 0.1
  done
  _slurm_cluster_msg "could not kill: $*"
  return 1
}

# True if TCP port $1 is not in use by any socket (any state, IPv4 or IPv6).
_slurm_cluster_port_free() {
  local hex
  hex=$(printf ':%04X' "$1")
  ! awk 'NR > 1 { print $2 }' /proc/net/tcp /proc/net/tcp6 2>/dev/null | grep -q -- "$hex\$"
}

# Pick two consecutive free ports in 20000..59999.
_slurm_cluster_pick_ports() {
  local i p
  for ((i = 0; i < 200; i++)); do
    p=$((20000 + (RANDOM * 32768 + RANDOM) % 40000))
    if _slurm_cluster_port_free "$p" && _slurm_cluster_port_free $((p + 1)); then
      echo "$p"
      return 0
    fi
  done
  return 1
}

_slurm_cluster_dump_logs() {
  local dir=$1 f
  for f in munged.log slurmctld.log slurmd.log slurmctld.out slurmd.out munged.out; do
    [ -s "$dir/$f" ] || continue
    echo "----- $dir/$f (last 60 lines) -----" >&2
    tail -n 60 "$dir/$f" >&2
  done
  echo "----- end of slurm_cluster logs -----" >&2
}

slurm_cluster_start() {
  local dir host node_line port state
  dir=$(_slurm_cluster_dir "$1") || return 1

  if [ "$(id -u)" != 0 ]; then
    _slurm_cluster_msg "must run as root (SlurmUser=root, slurmd launches jobs)"
    return 1
  fi
  local b
  for b in munged mungekey slurmctld slurmd sinfo scontrol; do
    command -v "$b" >/dev/null 2>&1 || [ -x "/usr/sbin/$b" ] || {
      _slurm_cluster_msg "$b not found (install the Debian packages slurm-wlm and munge)"
      return 1
    }
  done
  case :$PATH: in *:/usr/sbin:*) ;; *) PATH=$PATH:/usr/sbin ;; esac

  # Leftovers of an earlier (possibly killed) run in this state dir: stop its
  # daemons and start from an empty directory.  Only a directory that is empty
  # or was made by us (marker file) is wiped.
  if [ -n "$(ls -A -- "$dir")" ] && [ ! -e "$dir/.slurm_cluster_state" ]; then
    _slurm_cluster_msg "refusing to wipe $dir: not empty and not a slurm_cluster state dir"
    return 1
  fi
  slurm_cluster_stop "$dir" leftover || return 1
  find "$dir" -mindepth 1 -delete || return 1
  : >"$dir/.slurm_cluster_state"
  mkdir -p "$dir/ctld" "$dir/spool" || return 1
  # munged refuses group/other-writable directories for its files.
  chmod 0755 "$dir" "$dir/ctld" "$dir/spool" || return 1

  # UNIX socket paths are limited to 107 bytes.  Two live under state_dir:
  # munged's <sdir>/munge.socket(.lock) and slurmstepd's
  # <sdir>/spool/<node>_<jobid>.<stepid> (batch step id 4294967291; a longer
  # name makes every job step fail).  If state_dir is too long for them, sdir
  # is a short symlink /tmp/slurmc.XXXXXX/d -> state_dir (removed by stop).
  host=$(hostname -s)
  local sdir=$dir
  if ((${#dir} + 7 + ${#host} + 1 + 8 + 1 + 10 > 107 || ${#dir} + 18 > 107)); then
    local short
    if ! short=$(mktemp -d /tmp/slurmc.XXXXXX) || ! chmod 0755 "$short" \
       || ! ln -s "$dir" "$short/d"; then
      _slurm_cluster_msg "cannot make a short symlink for the sockets"; return 1
    fi
    echo "$short" >"$dir/short_link"
    sdir=$short/d
    _slurm_cluster_msg "state dir path is long (${#dir} chars): sockets and spool via $sdir"
  fi

  # --- munge ------------------------------------------------------------------
  mungekey --create --keyfile="$dir/munge.key" >"$dir/munged.out" 2>&1 || {
    _slurm_cluster_msg "mungekey failed"; _slurm_cluster_dump_logs "$dir"; return 1; }
  chmod 0400 "$dir/munge.key"
  # munged daemonizes; it refuses to start if the key is not owned by the user
  # it runs as or is readable by others.  Running as root is accepted.
  munged --key-file="$dir/munge.key" --socket="$sdir/munge.socket" \
         --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" \
         --seed-file="$dir/munged.seed" </dev/null >>"$dir/munged.out" 2>&1 || {
    _slurm_cluster_msg "munged failed to start"; _slurm_cluster_dump_logs "$dir"; return 1; }
  if ! munge -S "$sdir/munge.socket" -n 2>>"$dir/munged.out" \
       | unmunge -S "$sdir/munge.socket" >"$dir/munge_check.out" 2>&1; then
    _slurm_cluster_msg "munge/unmunge round trip through $sdir/munge.socket failed"
    _slurm_cluster_dump_logs "$dir"; return 1
  fi

  # --- slurm.conf -------------------------------------------------------------
  # The node as slurmd detects it, e.g. "NodeName=vm CPUs=2 Boards=1
  # SocketsPerBoard=1 CoresPerSocket=2 ThreadsPerCore=1 RealMemory=24104".
  # CPUs and RealMemory are used as detected, but every CPU is declared a core
  # (1 socket, ThreadsPerCore=1): with CR_Core a hyper-threaded 2-vCPU machine
  # (1 core x 2 threads, common for cloud CI runners) would otherwise run one
  # 1-CPU task at a time.  slurmctld only requires the registered totals of
  # CPUs and sockets*cores*threads to be >= the configured ones, so this is
  # accepted (on such a machine slurmd logs "Node configuration differs from
  # hardware", which is harmless).
  local hw cpus mem
  hw=$(env -u SLURM_CONF slurmd -C 2>/dev/null | grep '^NodeName=') || {
    _slurm_cluster_msg "slurmd -C failed"; return 1; }
  cpus=$(grep -o ' CPUs=[0-9]*' <<<"$hw" | cut -d= -f2)
  mem=$(grep -o ' RealMemory=[0-9]*' <<<"$hw" | cut -d= -f2)
  if [ -z "$cpus" ] || [ -z "$mem" ]; then
    _slurm_cluster_msg "cannot parse 'slurmd -C' output: $hw"; return 1
  fi
  node_line="CPUs=$cpus Boards=1 SocketsPerBoard=1 CoresPerSocket=$cpus ThreadsPerCore=1 RealMemory=$mem"
  port=$(_slurm_cluster_pick_ports) || { _slurm_cluster_msg "no free TCP port pair found"; return 1; }

  : >"$dir/plugstack.conf"
  # Slurm 22.05 slurmd always initializes a cgroup plugin (slurmd.c calls
  # cgroup_g_init() unconditionally), and the default CgroupPlugin=autodetect
  # fails without a cgroup mount and, on a cgroup v2 host, picks cgroup/v2,
  # whose init() needs a writable, delegated hierarchy (systemd/dbus or
  # IgnoreSystemd).  cgroup/v1's init() touches nothing, and with task/none,
  # proctrack/linuxproc and jobacct_gather/none no other cgroup call is made,
  # so the cluster works whatever cgroup hierarchy the container has.
  # ("CgroupPlugin=disabled" does not exist in 22.05.)
  echo "CgroupPlugin=cgroup/v1" >"$dir/cgroup.conf"
  cat >"$dir/slurm.conf" <<EOF
# Generated by tests/sweep/slurm_cluster.sh for a throw-away single-node cluster.
ClusterName=odoritest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sdir/munge.socket
StateSaveLocation=$dir/ctld
SlurmdSpoolDir=$sdir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$dir/plugstack.conf
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobContainerType=job_container/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/jobcomp.log
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
MinJobAge=600
KillWait=5
InactiveLimit=0
NodeName=$host NodeAddr=127.0.0.1 NodeHostname=$host $node_line State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
${SLURM_CLUSTER_EXTRA_CONF:-}
EOF
  export SLURM_CONF="$dir/slurm.conf"
  export SLURM_CLUSTER_NODE=$host
  export SLURM_CLUSTER_JOBCOMP_LOG=$dir/jobcomp.log

  # --- daemons ----------------------------------------------------------------
  # Both daemonize and write their pid files; -f puts the state dir on their
  # command line (see _slurm_cluster_pids).  slurmctld -c: ignore saved state.
  slurmctld -c -f "$SLURM_CONF" </dev/null >"$dir/slurmctld.out" 2>&1 || {
    _slurm_cluster_msg "slurmctld failed to start"; _slurm_cluster_dump_logs "$dir"; return 1; }
  slurmd -f "$SLURM_CONF" </dev/null >"$dir/slurmd.out" 2>&1 || {
    _slurm_cluster_msg "slurmd failed to start"; _slurm_cluster_dump_logs "$dir"; return 1; }

  local t0=$SECONDS procs n=0
  while ((SECONDS - t0 < 60)); do
    state=$(timeout 10 sinfo -h -n "$host" -o %T 2>/dev/null)
    [ "$state" = idle ] && return 0
    # after 3 s, check about once a second that all daemons are still there
    if ((SECONDS - t0 >= 3 && n++ % 4 == 0)); then
      procs=$(_slurm_cluster_pids "$dir")
      for b in slurmctld slurmd munged; do
        grep -q " $b\$" <<<"$procs" || { _slurm_cluster_msg "$b died during start-up"; break 2; }
      done
    fi
    sleep 0.25
  done
  _slurm_cluster_msg "node $host not idle (state '${state}') after $((SECONDS - t0)) s"
  sinfo -N -l >&2 2>&1
  _slurm_cluster_dump_logs "$dir"
  return 1
}

# slurm_cluster_stop <state_dir> [leftover]
# Cancels all jobs, stops slurmd (and any step daemons / job processes left),
# slurmctld and munged; SIGTERM, then SIGKILL after a bound.  Idempotent; a
# no-op for a state dir without daemons.  Non-zero if something survives.
slurm_cluster_stop() {
  local dir leftover=${2:-} rc=0 i kind procs
  local -a pids
  [ -n "${1:-}" ] || { _slurm_cluster_msg "no state_dir given"; return 1; }
  [ -d "$1" ] || return 0
  dir=$(cd -- "$1" && pwd -P) || return 1
  procs=$(_slurm_cluster_pids "$dir")

  # Cancel all jobs first so that no job outlives slurmd, and give them a
  # bounded time to finish (KillWait=5 s between SIGTERM and SIGKILL).
  if grep -q ' slurmctld$' <<<"$procs" && grep -q ' slurmd$' <<<"$procs"; then
    SLURM_CONF=$dir/slurm.conf timeout 15 scancel --quiet --user="$(id -un)" >/dev/null 2>&1 || true
    for ((i = 0; i < 150; i++)); do
      SLURM_CONF=$dir/slurm.conf timeout 5 squeue -h -t PD,R,CG,CF,S -o %A 2>/dev/null \
        | grep -q . || break
      sleep 0.1
    done
  fi

  # slurmd first, then whatever jobs and step daemons are left (slurmstepd
  # ignores SIGTERM: SIGKILL), then slurmctld, then munged (the others use
  # it up to the end).
  for kind in slurmd 'slurmstepd|job' slurmctld munged; do
    mapfile -t pids < <(_slurm_cluster_pids "$dir" | grep -E " ($kind)\$" | cut -d' ' -f1)
    [ ${#pids[@]} -gt 0 ] || continue
    [ -n "$leftover" ] && _slurm_cluster_msg "stopping leftover $kind of $dir: ${pids[*]}"
    if [ "$kind" = 'slurmstepd|job' ]; then
      kill -KILL "${pids[@]}" 2>/dev/null || true
      _slurm_cluster_kill 1 "${pids[@]}" || rc=1
    else
      _slurm_cluster_kill 15 "${pids[@]}" || rc=1
    fi
  done
  rm -f "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munged.pid"
  if [ -s "$dir/short_link" ]; then
    local short
    read -r short <"$dir/short_link"
    case $short in /tmp/slurmc.*) rm -f "$short/d"; rmdir "$short" 2>/dev/null || true ;; esac
    rm -f "$dir/short_link"
  fi

  procs=$(_slurm_cluster_pids "$dir")
  if [ -n "$procs" ]; then
    _slurm_cluster_msg "still running after stop: ${procs//$'\n'/, }"
    rc=1
  fi
  return $rc
}
