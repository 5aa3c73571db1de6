#!/bin/sh
# The test suite under AddressSanitizer, LeakSanitizer and
# UndefinedBehaviorSanitizer: builds build-sanitize (-DREFLECT_SANITIZE=ON:
# everything, so the CLI and viewer tests run sanitized programs too) and
# runs every test there but the soak and the farm's (which test scripts and
# schedulers; the frames they render are the sequence tests'), with the
# settings of scripts/sanitizer-env.sh. Any report fails the test it
# happens in.
#
#   scripts/sanitized-tests.sh [CTEST ARGUMENTS...]     e.g. -R RenderCli
set -eu
cd "$(dirname "$0")/.."
. scripts/sanitizer-env.sh
build=build-sanitize
cmake -S . -B "$build" -G Ninja -DREFLECT_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_COMPILE_WARNING_AS_ERROR=ON >/dev/null
# The build runs each test program to list its tests: without the leak
# check, which may not be possible here (sanitizer_environment finds out).
ASAN_OPTIONS=detect_leaks=0 cmake --build "$build"
sanitizer_environment "$build/tests/cpu_tests" --gtest_list_tests
ctest --test-dir "$build" --output-on-failure -j2 -LE "soak|farm" "$@"
