#!/bin/bash
# Renders an animation on a real Slurm cluster through
# scripts/farm/slurm-render.sh and checks that the frames are the ones a
# single reflect-render process makes.
#
#   tests/farm/slurm_test.sh REFLECT_RENDER SOURCE_DIR        (as root)
#
# The cluster is private to the test: a munged with a key made for it, a
# slurmctld and a slurmd (this machine, with its CPUs, as the only node), all
# with their sockets, ports, state and logs in a temporary folder, so that
# the test can run beside a system Slurm or beside itself. It runs in a PID
# namespace of its own where unshare allows, so that every daemon, and every
# job step they started, dies with the test however it ends; the EXIT trap
# stops them too (and is the only cleanup where unshare does not work).
#
# What it checks:
#  1. 48 frames of the default scene in 4 array tasks of 12 (the brace
#     pattern and a folder with a space in its name passed through sbatch)
#     are 48 files, byte-identical to one sequential run of the same frames,
#     and every task ended COMPLETED with exit code 0.
#  2. The retry policy, with a stand-in for reflect-render (--render) that
#     fails on purpose, in 4 tasks of 2 frames with --max-requeue 1: a chunk
#     that writes one frame and then exits 4 is requeued once and resumes
#     (its second run skips the frame the first wrote); a chunk that always
#     exits 4 is requeued once and then fails with 4; a chunk that exits 1
#     fails at once, never requeued; and the frames written equal the
#     sequential run's.
#
# Exit status: 0 passed; 1 failed (with the daemons' log tails); 77 skipped,
# with one line saying why, where Slurm cannot run here (not root, packages
# missing, a daemon that does not come up, a node that never becomes idle).
set -u

name=slurm_test
skip() { printf '%s: SKIP: %s\n' "$name" "$*"; exit 77; }

[ $# -eq 2 ] || { echo "usage: $0 REFLECT_RENDER SOURCE_DIR" >&2; exit 2; }
render=$1 source_dir=$2
case $render in /*) ;; *) render="$(pwd)/$render" ;; esac
case $source_dir in /*) ;; *) source_dir="$(pwd)/$source_dir" ;; esac
[ -x "$render" ] || { echo "$name: $render is not executable" >&2; exit 1; }
submit="$source_dir/scripts/farm/slurm-render.sh"
[ -x "$submit" ] || { echo "$name: $submit is not executable" >&2; exit 1; }

[ "$(id -u)" -eq 0 ] || skip "needs root (slurmd runs jobs as their users)"
for tool in munged munge unmunge slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v "$tool" >/dev/null 2>&1 ||
    skip "$tool not found (install the Debian packages munge slurmctld slurmd slurm-client)"
done

# Into a PID namespace of our own, where the kernel kills everything left in
# it when the test ends; once.
if [ -z "${FARM_TEST_IN_NAMESPACE:-}" ] && command -v unshare >/dev/null 2>&1 &&
  unshare --pid --fork --kill-child --mount-proc true 2>/dev/null; then
  FARM_TEST_IN_NAMESPACE=1 exec unshare --pid --fork --kill-child --mount-proc "$0" "$@"
fi

# A Slurm job (CI on a cluster) or the user's shell must not steer ours.
for variable in $(env | sed -n 's/^\(SLURM_[A-Za-z0-9_]*\|SBATCH_[A-Za-z0-9_]*\|SQUEUE_[A-Za-z0-9_]*\)=.*/\1/p'); do
  unset "$variable"
done
export VK_DRIVER_FILES=${VK_DRIVER_FILES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}

# munged wants every folder above its socket searchable by all.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/farm-slurm.XXXXXX") || exit 1
chmod 711 "$tmp"
pids=()   # the daemons, in start order
job_ids=()

stop_daemons() {
  local pid index
  # Jobs first, while the controller can still end them.
  if [ ${#job_ids[@]} -gt 0 ] && [ ${#pids[@]} -ge 2 ]; then
    timeout 10 scancel "${job_ids[@]}" >/dev/null 2>&1
  fi
  for ((index = ${#pids[@]} - 1; index >= 0; index--)); do
    pid=${pids[index]}
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
  done
  pids=()
}
cleanup() {
  local status=$?
  trap - EXIT INT TERM
  stop_daemons
  if [ -n "${FARM_TEST_KEEP:-}" ]; then
    echo "$name: kept $tmp" >&2
  else
    rm -rf "$tmp"
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

show_logs() {
  local file
  for file in "$tmp"/log/munged.log "$tmp"/log/slurmctld.log "$tmp"/log/slurmd.log "$tmp"/log/munged.out \
    "$tmp"/log/slurmctld.out "$tmp"/log/slurmd.out "$tmp"/log/submit.out "$tmp"/jobs/slurm-*.out; do
    [ -s "$file" ] || continue
    echo "---- ${file#"$tmp"/} (last 30 lines)"
    tail -n 30 "$file"
  done
}
fail() {
  printf '%s: FAIL: %s\n' "$name" "$*"
  show_logs
  exit 1
}
# The last line of a log that says what went wrong, for a skip message.
last_error() {
  local line
  line=$(grep -ihE 'error|fatal|denied|unable' "$@" 2>/dev/null | tail -n 1)
  [ -n "$line" ] || line=$(tail -q -n 1 "$@" 2>/dev/null | tail -n 1)
  printf '%s' "${line:-no log}"
}

# A TCP port that nothing on this machine uses now (in any state), from a
# random draw, so that two runs at once or a system Slurm do not meet.
free_port() {
  local port hex
  for _ in $(seq 100); do
    port=$((20000 + RANDOM % 40000))
    hex=$(printf '%04X' "$port")
    grep -qE "^ *[0-9]+: [0-9A-F]+:$hex " /proc/net/tcp /proc/net/tcp6 2>/dev/null || { echo "$port"; return; }
  done
  echo 0
}

# ---- The reference: the same frames in one process.
render_options=(--width 160 --height 90 --aa none)
mkdir -p "$tmp/sequential" "$tmp/log" "$tmp/jobs"
started=$(date +%s)
"$render" --frames 1-48 "${render_options[@]}" -o "$tmp/sequential/frame_{frame:04}.png" \
  >"$tmp/log/sequential.out" 2>&1 || fail "the sequential run failed"
echo "$name: sequential run of 48 frames: $(($(date +%s) - started)) s"

# ---- munged, on a private socket with a key of its own.
mkdir -m 755 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$tmp/munge/munge.key"
socket="$tmp/munge/munge.socket"
munged --foreground --key-file="$tmp/munge/munge.key" --socket="$socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/log/munged.log" --seed-file="$tmp/munge/munged.seed" \
  >"$tmp/log/munged.out" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 50); do
  if [ -S "$socket" ] && munge -n -S "$socket" 2>/dev/null | unmunge -S "$socket" >/dev/null 2>&1; then up=1; break; fi
  kill -0 "${pids[0]}" 2>/dev/null || break
  sleep 0.2
done
[ "$up" -eq 1 ] || skip "munged did not come up: $(last_error "$tmp/log/munged.log" "$tmp/log/munged.out")"

# ---- The cluster: this machine as its one node, under its short name.
host=$(uname -n)
host=${host%%.*}
# The node's CPUs, sockets and cores as slurmd sees them (its memory left
# out: a node that reports less than configured is drained).
hardware=$(slurmd -C 2>/dev/null | sed -n 's/^NodeName=[^ ]* //p' | sed 's/ *RealMemory=[0-9]*//; s/ *UpTime=.*//' | head -n 1)
[ -n "$hardware" ] || hardware="CPUs=$(nproc)"
conf="$tmp/slurm.conf"
export SLURM_CONF="$conf"

write_conf() {
  cat >"$conf" <<EOF
# A private single-node cluster for $name.
ClusterName=farmtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$1
SlurmdPort=$2
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
MailProg=/bin/true
ReturnToService=2
KillWait=5
# Scheduled within a second or two, rather than the default minute.
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=1,bf_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
NodeName=$host NodeAddr=127.0.0.1 $hardware State=UNKNOWN
PartitionName=farm Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
}

# The ports are free when drawn, not reserved: a daemon that lost the race
# for one is started again on others.
cluster_up=0
for _ in 1 2 3; do
  rm -rf "$tmp/state" "$tmp/spool"
  mkdir -p "$tmp/state" "$tmp/spool"
  : >"$tmp/log/slurmctld.log"
  : >"$tmp/log/slurmd.log"
  ctld_port=$(free_port)
  slurmd_port=$(free_port)
  [ "$ctld_port" != 0 ] && [ "$slurmd_port" != 0 ] && [ "$ctld_port" != "$slurmd_port" ] || continue
  write_conf "$ctld_port" "$slurmd_port"

  slurmctld -D -f "$conf" >"$tmp/log/slurmctld.out" 2>&1 &
  ctld_pid=$!
  ctld_up=0
  for _ in $(seq 100); do
    kill -0 "$ctld_pid" 2>/dev/null || break
    if scontrol ping 2>/dev/null | grep -q 'is UP'; then ctld_up=1; break; fi
    sleep 0.2
  done
  if [ "$ctld_up" -ne 1 ]; then
    kill -KILL "$ctld_pid" 2>/dev/null; wait "$ctld_pid" 2>/dev/null
    grep -q 'in use' "$tmp/log/slurmctld.log" "$tmp/log/slurmctld.out" 2>/dev/null && continue
    skip "slurmctld did not come up: $(last_error "$tmp/log/slurmctld.log" "$tmp/log/slurmctld.out")"
  fi
  pids+=("$ctld_pid")

  slurmd -D -f "$conf" -N "$host" >"$tmp/log/slurmd.out" 2>&1 &
  slurmd_pid=$!
  state=
  for _ in $(seq 150); do
    kill -0 "$slurmd_pid" 2>/dev/null || break
    state=$(sinfo -h -n "$host" -o %T 2>/dev/null)
    [ "$state" = idle ] && break
    sleep 0.2
  done
  if [ "$state" = idle ]; then
    pids+=("$slurmd_pid")
    cluster_up=1
    break
  fi
  kill -KILL "$slurmd_pid" 2>/dev/null; wait "$slurmd_pid" 2>/dev/null
  if grep -q 'in use' "$tmp/log/slurmd.log" "$tmp/log/slurmd.out" 2>/dev/null; then
    kill -TERM "$ctld_pid" 2>/dev/null; wait "$ctld_pid" 2>/dev/null
    pids=("${pids[0]}")
    continue
  fi
  skip "node $host never became idle (state '${state:-none}'): $(last_error "$tmp/log/slurmd.log" "$tmp/log/slurmd.out")"
done
[ "$cluster_up" -eq 1 ] || skip "no free ports for slurmctld and slurmd after 3 tries"
echo "$name: cluster up (slurmctld on port $ctld_port, slurmd on $slurmd_port, node $host: $hardware)"

# Runs slurm-render.sh from the jobs folder (where the tasks' logs go) and
# sets job to the id it prints; the job is cancelled at exit if still there.
submit_job() {
  local output
  output=$(cd "$tmp/jobs" && "$submit" "$@" 2>"$tmp/log/submit.out") ||
    fail "slurm-render.sh failed: $(cat "$tmp/log/submit.out")"
  job=${output%%;*}
  case $job in '' | *[!0-9]*) fail "slurm-render.sh printed '$output', not a job id" ;; esac
  job_ids+=("$job")
}

# Waits, bounded, until job $1 has left the queue. Slurm holds a requeued
# task for about two minutes before it may start again, long enough for the
# node to have let go of its last run (a launch in the same second as the
# requeue is refused, "Job credential revoked", and fails the task); the
# test, as an operator could, lets such a task start 5 s after its requeue
# (its submit time).
wait_job() {
  local id=$1 limit=$2 waited=0 task reason submitted
  while [ -n "$(squeue -h -j "$id" -o %i 2>/dev/null)" ]; do
    squeue -h -j "$id" -t PD -o '%i %r %V' 2>/dev/null | while read -r task reason submitted; do
      [ "$reason" = BeginTime ] || continue
      submitted=$(date -d "$submitted" +%s 2>/dev/null || date +%s)
      [ $(($(date +%s) - submitted)) -ge 5 ] && scontrol update JobId="$task" StartTime=now >/dev/null 2>&1
    done
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null || fail "a daemon (pid $pid) died while job $id ran"; done
    [ "$waited" -lt "$limit" ] || { squeue -j "$id" 2>&1; fail "job $id still queued or running after $limit s"; }
    sleep 1
    waited=$((waited + 1))
  done
}

# The final record of array task $2 of job $1, one line: JobState=...
task_record() {
  scontrol -o show job "$1" 2>/dev/null | grep -E "(^| )ArrayJobId=$1 " | grep -E " ArrayTaskId=$2 "
}
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<"$2"; }

# Checks task $2 of job $1 ended in state $3 with exit code $4 after $5 restarts.
expect_task() {
  local record state code restarts
  record=$(task_record "$1" "$2")
  [ -n "$record" ] || fail "job $1: no record of array task $2"
  state=$(field JobState "$record") code=$(field ExitCode "$record") restarts=$(field Restarts "$record")
  [ "$state" = "$3" ] && [ "$code" = "$4" ] && [ "$restarts" = "$5" ] ||
    fail "job $1 task $2: JobState=$state ExitCode=$code Restarts=$restarts, expected $3, $4, $5"
}

# Checks that folder $1 holds exactly the frames listed after it, each the
# same bytes as the sequential run's.
expect_frames() {
  local folder=$1 frame file count
  shift
  for frame in "$@"; do
    file=$(printf 'frame_%04d.png' "$frame")
    [ -f "$folder/$file" ] || fail "$folder/$file is missing"
    cmp -s "$folder/$file" "$tmp/sequential/$file" || fail "$folder/$file differs from the sequential run's"
  done
  count=$(find "$folder" -mindepth 1 | wc -l)
  [ "$count" -eq $# ] || { ls -la "$folder"; fail "$folder holds $count entries, expected $#"; }
}

# ---- 1. 48 frames in 4 chunks.
out="$tmp/farm out"
mkdir -p "$out"
started=$(date +%s)
submit_job --frames 1-48 --chunk 12 --render "$render" -- -o "$out/frame_{frame:04}.png" "${render_options[@]}"
wait_job "$job" 180
for task in 0 1 2 3; do expect_task "$job" "$task" COMPLETED 0:0 0; done
[ -z "$(task_record "$job" 4)" ] || fail "job $job has a fifth array task"
expect_frames "$out" $(seq 48)
echo "$name: job $job: 48 frames in 4 array tasks, identical to the sequential run: $(($(date +%s) - started)) s"

# ---- 2. Requeue on 4, and only on 4.
flaky="$tmp/flaky-render"
cat >"$flaky" <<EOF
#!/bin/sh
# Stands in for reflect-render, failing by the chunk it is given (the value
# of --frames, which slurm-render.sh puts after the user's options).
frames=
previous=
for arg in "\$@"; do
  [ "\$previous" = --frames ] && frames=\$arg
  previous=\$arg
done
echo "\$frames" >>'$tmp/runs'
case \$frames in
  1-2)  # writes frame 1, then fails as a lost device would; once
    if [ ! -e '$tmp/failed-once' ]; then
      : >'$tmp/failed-once'
      '$render' "\$@" --frames 1 || exit
      exit 4
    fi ;;
  3-4) exit 4 ;;  # fails every time
  5-6) exit 1 ;;  # bad input: must not be retried
esac
exec '$render' "\$@"
EOF
chmod +x "$flaky"
retry_out="$tmp/retry out"
mkdir -p "$retry_out"
started=$(date +%s)
submit_job --frames 1-8 --chunk 2 --render "$flaky" --max-requeue 1 \
  -- -o "$retry_out/frame_{frame:04}.png" "${render_options[@]}"
wait_job "$job" 180
expect_task "$job" 0 COMPLETED 0:0 1
expect_task "$job" 1 FAILED 4:0 1
expect_task "$job" 2 FAILED 1:0 0
expect_task "$job" 3 COMPLETED 0:0 0
runs=$(sort "$tmp/runs" | uniq -c | sed 's/^ *//' | tr '\n' ' ')
[ "$runs" = "2 1-2 2 3-4 1 5-6 1 7-8 " ] || fail "runs per chunk (count, frames): '$runs', expected '2 1-2 2 3-4 1 5-6 1 7-8 '"
grep -q '1 frame(s) rendered, 1 skipped' "$tmp/jobs/slurm-${job}_0.out" ||
  fail "the requeued chunk 1-2 did not skip the frame its first run wrote"
expect_frames "$retry_out" 1 2 7 8
echo "$name: job $job: requeued on 4 (once, resumed; bounded by --max-requeue), not on 1: $(($(date +%s) - started)) s"
echo "$name: passed"
