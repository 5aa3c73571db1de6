# Sourced by the CI scripts.
#
# `step NAME COMMAND...` runs COMMAND and says how long it took; a failing
# step fails the script (set -e) after saying so.
# COMMAND runs in a subshell with set -e of its own: inside `if` or `||`, sh
# ignores set -e, and a function would then fail only by its last command.
step() {
  step_name=$1
  shift
  step_start=$(date +%s)
  echo "ci: --- $step_name" >&2
  set +e
  (set -e; "$@")
  step_status=$?
  set -e
  if [ "$step_status" -eq 0 ]; then
    echo "ci: --- $step_name: done in $(( $(date +%s) - step_start )) s" >&2
  else
    echo "ci: --- $step_name: FAILED (exit $step_status) after $(( $(date +%s) - step_start )) s" >&2
    return "$step_status"
  fi
}

# `no_cmake_warnings LOG` fails, showing them, when what a configure printed
# (in LOG) has CMake warnings or errors.
no_cmake_warnings() {
  if grep -n "CMake Warning\|CMake Deprecation Warning\|CMake Error" "$1"; then
    echo "ci: configure printed CMake warnings (above)" >&2
    return 1
  fi
}
