#!/bin/sh
# CI, inside a fresh Debian 12 root (scripts/ci-fresh-root.sh --artifacts DIR):
# the README's two commands as a newcomer runs them, with warnings as errors
# and a configure that must print no CMake warning; the tests under the
# sanitizers; the loader fuzzer; then the Debian packages,
# left in /src/artifacts for scripts/ci-package.sh to install in a root of
# their own. Each step says how long it took.
set -eu
cd "$(dirname "$0")/.."
. scripts/ci-steps.sh

# The quick start's output, kept for the configure check; sh has no pipefail.
quickstart_render() {
  { scripts/quickstart-render.sh -DCMAKE_COMPILE_WARNING_AS_ERROR=ON 2>&1; echo $? >/tmp/quickstart.rc; } |
    tee /tmp/quickstart.log
  [ "$(cat /tmp/quickstart.rc)" -eq 0 ]
  [ -s default.png ] || { echo "ci: the quick start wrote no default.png" >&2; return 1; }
  no_cmake_warnings /tmp/quickstart.log
}

# The whole suite but the soak under AddressSanitizer, LeakSanitizer and
# UndefinedBehaviorSanitizer (scripts/sanitized-tests.sh): the CPU library's,
# the render tests on lavapipe, the tools and the viewer, each program built
# sanitized; any report fails the step. llvm-symbolizer (llvm-14) makes the
# reports readable.
sanitized_tests() {
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends llvm-14 >/dev/null
  scripts/sanitized-tests.sh
}

# The loader fuzzer from its seed corpus (scripts/fuzz.sh), with clang and
# its libFuzzer runtime, which the quick start does not need. A fixed seed
# and count of inputs make it nearly the same run every time: CI fails on a
# change, not on the luck of the draw.
fuzzed_loader() {
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev llvm-14 \
    >/dev/null
  FUZZ_SEED=1 FUZZ_RUNS=20000 scripts/fuzz.sh 120
}

make_packages() {
  (cd build && cpack -G DEB)
  cp build/reflect_*.deb build/reflect-dev_*.deb /src/artifacts/
  for deb in /src/artifacts/*.deb; do dpkg-deb --field "$deb" Package Depends; done
}

step "quick start: install, build, render (scripts/quickstart-render.sh)" quickstart_render
step "quick start: the test suite (scripts/quickstart-test.sh)" scripts/quickstart-test.sh
step "sanitizers: the tests under ASan, LSan and UBSan (scripts/sanitized-tests.sh)" sanitized_tests
step "fuzzer: the loader, 20,000 inputs from seed 1 (scripts/fuzz.sh)" fuzzed_loader
step "Debian packages (cpack -G DEB)" make_packages
