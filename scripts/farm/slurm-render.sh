#!/bin/bash
# Renders a reflect-render sequence on a Slurm cluster, as one array job with
# one array task per chunk of frames.
#
#   scripts/farm/slurm-render.sh --frames FIRST-LAST[:STEP] --chunk N
#       [--render PATH] [--max-requeue N] [--parallel N] [--sbatch ARG]...
#       [--dry-run]
#       -- [SCENE] [reflect-render options...]
#
# For example, 240 frames in 24 tasks of 10, at most 8 running at once:
#
#   scripts/farm/slurm-render.sh --frames 1-240 --chunk 10 --parallel 8 \
#       --sbatch --partition=gpu --sbatch --gres=gpu:1 \
#       -- "shots/shot 010.glb" -o 'out/{scene}_{frame:04}.png' --width 1920 --height 1080
#
# What it does: it submits itself with `sbatch --parsable --array=0-(K-1)`,
# K = the number of chunks, and prints what sbatch prints: the job id (and
# ";cluster" on a multi-cluster setup), so that scripts can go on with
# `squeue -j`, `scontrol show job`, `sacct -j` or `--dependency=afterok:ID`.
# Each array task takes chunk SLURM_ARRAY_TASK_ID: frames FIRST + id*N*STEP
# up to N frames on, at most LAST, and runs
#
#   reflect-render [SCENE] [options...] --frames A-B[:STEP] --skip-existing
#
# in the directory sbatch was run from (unless --sbatch --chdir=... says
# otherwise), so relative scene and output paths mean what they meant here.
# Its log is sbatch's (slurm-JOBID_TASK.out by default), appended to rather
# than overwritten when a task runs again.
#
# Why --skip-existing: a task that runs again (requeued after a failure, a
# node that died, a preempted job) renders only the frames its earlier run
# did not finish. reflect-render writes each image under a temporary name and
# renames it into place, so a file that exists is a whole frame, never a torn
# one; and frame n is byte-identical whichever process renders it, so a
# resumed chunk gives the same images as an uninterrupted one.
#
# Why requeue only on exit status 4: reflect-render exits 4 when the machine
# failed (a lost device, memory exhausted, a full disk), which another run,
# perhaps on another node, may not meet. 1 (bad input), 2 (usage) and 3
# (validation messages) would fail the same way every time, so retrying only
# wastes the cluster. On 4 the task requeues itself (`scontrol requeue`) at
# most --max-requeue times (default 3, counted by Slurm's SLURM_RESTART_COUNT,
# which every restart of the task raises). Slurm holds a requeued task for
# about two minutes before it may start again, which also gives a troubled
# node time to recover. Every other status, and 4 once the requeues are
# spent, is the task's own exit status, so that squeue, sacct and
# `scontrol show job` show which chunks failed and why.
#
# Options:
#   --frames FIRST-LAST[:STEP]  the frames (frame n is at n / --fps seconds);
#                         a single frame N is N-N
#   --chunk N             frames per array task (the last may have fewer)
#   --render PATH         the reflect-render to run (default: $REFLECT_RENDER,
#                         else reflect-render on PATH); made absolute here, so
#                         the compute nodes must see it at the same path
#   --max-requeue N       requeues of a task that exits 4 (default 3; 0: none)
#   --parallel N          at most N tasks at once (sbatch --array=...%N)
#   --sbatch ARG          one more argument for sbatch, repeatable
#                         (--sbatch --partition=gpu --sbatch --time=1:00:00);
#                         sbatch's own SBATCH_* environment variables
#                         (SBATCH_PARTITION, SBATCH_TIMELIMIT, ...) work too
#   --dry-run             print the sbatch command instead of running it
#   -h, --help            this text
# Everything after -- goes to reflect-render as given: the scene (none: the
# default scene) and options such as -o, --width, --fps, --aa. --frames and
# --skip-existing are this script's to set. -o must hold {frame} or
# {frame:04}, and quote it here: the braces are reflect-render's, not the
# shell's.
#
# Exit status: sbatch's (0: submitted); 2 for a bad argument, with one line
# saying which. An array task exits with reflect-render's status (4 after a
# requeue, which ends that run).
set -eu

program=slurm-render.sh

usage_error() {
  printf '%s: %s\n' "$program" "$1" >&2
  exit 2
}

# A non-negative integer of at most 9 digits, so that the arithmetic below
# cannot overflow.
is_count() {
  case $1 in '' | *[!0-9]*) return 1 ;; esac
  [ ${#1} -le 9 ]
}

# ---------------------------------------------------------------------------
# The array task: --task FIRST LAST STEP CHUNK MAX_REQUEUE RENDER -- ARGS
# (what the submission below passes; not meant to be typed).
run_task() {
  [ $# -ge 7 ] && [ "$7" = "--" ] || usage_error "--task: expected FIRST LAST STEP CHUNK MAX_REQUEUE RENDER -- ARGS"
  local first_frame=$1 last_frame=$2 step=$3 chunk=$4 max_requeue=$5 render=$6
  shift 7
  local id=${SLURM_ARRAY_TASK_ID:-}
  is_count "$id" || usage_error "--task runs inside a Slurm array job (SLURM_ARRAY_TASK_ID is '${id}')"

  local first=$((first_frame + id * chunk * step))
  [ "$first" -le "$last_frame" ] || usage_error "array task $id is past the last chunk (frames end at $last_frame)"
  local last=$((first + (chunk - 1) * step))
  [ "$last" -le "$last_frame" ] || last=$last_frame
  local frames="$first-$last"
  [ "$step" -eq 1 ] || frames="$frames:$step"

  local restarts=${SLURM_RESTART_COUNT:-0}
  is_count "$restarts" || restarts=0
  printf '%s: chunk %s: frames %s on %s (run %s)\n' "$program" "$id" "$frames" "$(uname -n)" "$((restarts + 1))" >&2

  local status=0
  "$render" "$@" --frames "$frames" --skip-existing || status=$?

  if [ "$status" -eq 4 ]; then
    if [ "$restarts" -lt "$max_requeue" ]; then
      # The requeue ends this run with SIGTERM: let it wait until this
      # script has said what it did.
      trap '' TERM
      if scontrol requeue "${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"; then
        printf '%s: chunk %s: exit 4 (a failure of the machine), requeued (%s of %s)\n' \
          "$program" "$id" "$((restarts + 1))" "$max_requeue" >&2
      else
        printf '%s: chunk %s: exit 4, and scontrol requeue failed\n' "$program" "$id" >&2
      fi
    else
      printf '%s: chunk %s: exit 4 after %s requeue(s); giving up\n' "$program" "$id" "$restarts" >&2
    fi
  elif [ "$status" -ne 0 ]; then
    printf '%s: chunk %s: reflect-render exited %s; not retried\n' "$program" "$id" "$status" >&2
  fi
  exit "$status"
}

if [ "${1:-}" = "--task" ]; then
  shift
  run_task "$@"
fi

# ---------------------------------------------------------------------------
# The submission.
print_help() {
  sed -n '2,/^set -eu$/{/^set -eu$/d;s/^# \{0,1\}//;p}' "$0"
}

frames='' chunk='' render=${REFLECT_RENDER:-} max_requeue=3 parallel='' dry_run=0
sbatch_args=()
need_value() { [ $# -ge 2 ] || usage_error "$1 needs a value"; }
while [ $# -gt 0 ]; do
  case $1 in
    --frames) need_value "$@"; frames=$2; shift 2 ;;
    --chunk) need_value "$@"; chunk=$2; shift 2 ;;
    --render) need_value "$@"; render=$2; shift 2 ;;
    --max-requeue) need_value "$@"; max_requeue=$2; shift 2 ;;
    --parallel) need_value "$@"; parallel=$2; shift 2 ;;
    --sbatch) need_value "$@"; sbatch_args+=("$2"); shift 2 ;;
    --dry-run) dry_run=1; shift ;;
    -h | --help) print_help; exit 0 ;;
    --) shift; break ;;
    *) usage_error "unknown option '$1' (reflect-render's options go after --; see --help)" ;;
  esac
done

[ -n "$frames" ] || usage_error "--frames FIRST-LAST is required"
[ -n "$chunk" ] || usage_error "--chunk N is required"

# FIRST-LAST[:STEP], or a single frame.
step=1
case $frames in
  *:*) step=${frames##*:}; range=${frames%:*} ;;
  *) range=$frames ;;
esac
case $range in
  *-*) first_frame=${range%%-*}; last_frame=${range#*-} ;;
  *) first_frame=$range; last_frame=$range ;;
esac
if ! is_count "$first_frame" || ! is_count "$last_frame" || ! is_count "$step" || [ "$step" -lt 1 ]; then
  usage_error "--frames '$frames': expected FIRST-LAST or FIRST-LAST:STEP (whole numbers, STEP at least 1)"
fi
first_frame=$((10#$first_frame)) last_frame=$((10#$last_frame)) step=$((10#$step))
[ "$first_frame" -le "$last_frame" ] || usage_error "--frames '$frames': FIRST is after LAST"
[ "$last_frame" -le 10000000 ] || usage_error "--frames '$frames': frames go up to 10000000"
is_count "$chunk" && [ "$((10#$chunk))" -ge 1 ] || usage_error "--chunk '$chunk': expected a whole number of frames, at least 1"
chunk=$((10#$chunk))
is_count "$max_requeue" || usage_error "--max-requeue '$max_requeue': expected a whole number"
max_requeue=$((10#$max_requeue))
if [ -n "$parallel" ]; then
  is_count "$parallel" && [ "$((10#$parallel))" -ge 1 ] || usage_error "--parallel '$parallel': expected a whole number, at least 1"
  parallel=$((10#$parallel))
fi

# reflect-render's own options: the ones this script sets, and an output
# pattern that every frame of the chunk would overwrite, are refused here
# rather than in every task.
chdir_given=0
for arg in ${sbatch_args[@]+"${sbatch_args[@]}"}; do
  case $arg in
    -a | -a* | --array | --array=*) usage_error "--sbatch $arg: the array is this script's (see --chunk, --parallel)" ;;
    -D | -D* | --chdir | --chdir=*) chdir_given=1 ;;
  esac
done
previous=
for arg in "$@"; do
  case $arg in
    --frames | --frames=*) usage_error "$arg after --: the frames are given with --frames before --" ;;
    --video | --video=*) usage_error "$arg after --: a video holds every frame, which no chunk has" ;;
  esac
  if [ "$previous" = "-o" ] || [ "$previous" = "--output" ]; then
    case $arg in
      *'{frame}'* | *'{frame:0'[1-9]'}'*) ;;
      *) usage_error "$previous '$arg': the output pattern must hold {frame} or {frame:04}, or every frame overwrites the last" ;;
    esac
    case $arg in
      */*) folder=${arg%/*} ;;
      *) folder=. ;;
    esac
    case $folder in
      *'{'*) ;;  # made per scene or camera: reflect-render checks it
      *) [ "$chdir_given" -eq 1 ] || [ -z "$folder" ] || [ -d "$folder" ] ||
           usage_error "$previous '$arg': the folder '$folder' does not exist" ;;
    esac
  fi
  previous=$arg
done
case $previous in -o | --output) usage_error "$previous needs a value" ;; esac

# The renderer, as an absolute path: the task runs on another machine, from
# a copy of this script.
if [ -z "$render" ]; then
  render=$(command -v reflect-render) || usage_error "no reflect-render on PATH; give --render PATH or set REFLECT_RENDER"
fi
case $render in
  /*) ;;
  */*) render="$(pwd)/$render" ;;
  *) found=$(command -v -- "$render") || usage_error "--render '$render': not found on PATH"
     render=$found ;;
esac
[ -f "$render" ] && [ -x "$render" ] || usage_error "--render '$render': not an executable file"

frame_count=$(((last_frame - first_frame) / step + 1))
chunks=$(((frame_count + chunk - 1) / chunk))
array="0-$((chunks - 1))"
[ -z "$parallel" ] || array="$array%$parallel"

self="$(cd "$(dirname "$0")" && pwd)/$(basename "$0")"

# Defaults first, so that the user's --sbatch arguments override them.
command=(sbatch --parsable --array="$array" --job-name=reflect-render --requeue --open-mode=append
  ${sbatch_args[@]+"${sbatch_args[@]}"}
  "$self" --task "$first_frame" "$last_frame" "$step" "$chunk" "$max_requeue" "$render" -- "$@")

if [ "$dry_run" -eq 1 ]; then
  printf '%q ' "${command[@]}"
  printf '\n'
  exit 0
fi
command -v sbatch >/dev/null 2>&1 || { printf '%s: sbatch not found (is Slurm installed here?)\n' "$program" >&2; exit 1; }
printf '%s: %s frame(s) in %s chunk(s) of up to %s\n' "$program" "$frame_count" "$chunks" "$chunk" >&2
exec "${command[@]}"
