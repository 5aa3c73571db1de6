#!/bin/sh
# The loader fuzzer (tests/fuzz/load_scene_fuzzer.cpp) for SECONDS (default
# 60) on JOBS processes (default 1): builds build-fuzz with clang and
# -DREFLECT_FUZZ=ON (libFuzzer, ASan, UBSan; Debian's clang and
# libclang-rt-14-dev), writes the seed corpus, then fuzzes from it and from
# the corpus earlier runs grew (build-fuzz/fuzz-corpus), with the glTF
# dictionary. Prints libFuzzer's final figures; exits non-zero on any
# finding (a crash, a sanitizer report, an input slower than 5 s or above
# 2 GiB), whose input is left in build-fuzz/fuzz-findings/ to become a
# regression test, and whose report ends build-fuzz/fuzz.log.
#
#   scripts/fuzz.sh [SECONDS] [JOBS]
#
# FUZZ_SEED and FUZZ_RUNS, when set, fix libFuzzer's random seed and stop
# after that many inputs: nearly the same run every time, as CI wants.
# The sanitizers' settings are scripts/sanitizer-env.sh's: leaks count as
# findings where LeakSanitizer can run.
set -eu
cd "$(dirname "$0")/.."
seconds=${1:-60}
jobs=${2:-1}
build=build-fuzz
cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DREFLECT_FUZZ=ON -DREFLECT_BUILD_VIEWER=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" --target load_scene_fuzzer make_fuzz_seeds
seeds="$build/fuzz-seeds"
rm -rf "$seeds"
mkdir -p "$build/fuzz-corpus" "$build/fuzz-findings"
"$build/tests/fuzz/make_fuzz_seeds" "$seeds"
. scripts/sanitizer-env.sh
: >"$build/empty-input"
sanitizer_environment "$build/tests/fuzz/load_scene_fuzzer" "$build/empty-input"
options=""
[ "$jobs" -gt 1 ] && options="-fork=$jobs"
[ -n "${FUZZ_SEED:-}" ] && options="$options -seed=$FUZZ_SEED"
[ -n "${FUZZ_RUNS:-}" ] && options="$options -runs=$FUZZ_RUNS"
status=0
# shellcheck disable=SC2086
"$build/tests/fuzz/load_scene_fuzzer" $options -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 \
  -dict=tests/fuzz/gltf.dict -artifact_prefix="$build/fuzz-findings/" -print_final_stats=1 \
  "$build/fuzz-corpus" "$seeds" >"$build/fuzz.log" 2>&1 || status=$?
if [ "$status" -ne 0 ]; then
  # The report, from its first line.
  sed -n '/ERROR: \|runtime error/,$p' "$build/fuzz.log" | head -n 80
  echo "fuzz: finding (exit $status); its input is in $build/fuzz-findings/" >&2
  exit "$status"
fi
grep -E "^#[0-9]+[[:space:]]+(INITED|DONE)|^stat::" "$build/fuzz.log"
