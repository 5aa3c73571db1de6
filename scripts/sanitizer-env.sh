# Sourced by scripts/sanitized-tests.sh and scripts/fuzz.sh.
#
# `sanitizer_environment COMMAND...` exports the sanitizers' settings for
# the programs of a sanitized build (COMMAND runs one of them doing nothing,
# to see whether leaks can be checked here):
# - reports exit with 86, which no test expects of a program (a refusal is 1);
# - leaks are checked where LeakSanitizer can stop the process's threads (it
#   needs ptrace), the driver stack's suppressed (tests/sanitizers/leaks.supp);
#   where it cannot, this says so and leaves them unchecked;
# - llvm-symbolizer makes the reports readable, where Debian's llvm-14 has it.
sanitizer_environment() {
  if ! command -v llvm-symbolizer >/dev/null && [ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]; then
    export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
  fi
  leaks=1
  if ASAN_OPTIONS=detect_leaks=1 "$@" 2>&1 | grep -q "LeakSanitizer has encountered a fatal error"; then
    echo "$(basename "$0"): LeakSanitizer cannot run here (it needs ptrace): leaks are not checked" >&2
    leaks=0
  fi
  # Settings already in the environment come last, and so win.
  export ASAN_OPTIONS="detect_leaks=$leaks:exitcode=86:strict_string_checks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
  export LSAN_OPTIONS="suppressions=$(pwd)/tests/sanitizers/leaks.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:exitcode=86${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
}
