# Sourced by the CI scripts: `step NAME COMMAND...` runs COMMAND and says how
# long it took; a failing step fails the script (set -e) after saying so.
step() {
  step_name=$1
  shift
  step_start=$(date +%s)
  echo "ci: --- $step_name" >&2
  if "$@"; then
    echo "ci: --- $step_name: done in $(( $(date +%s) - step_start )) s" >&2
  else
    step_status=$?
    echo "ci: --- $step_name: FAILED (exit $step_status) after $(( $(date +%s) - step_start )) s" >&2
    return "$step_status"
  fi
}
