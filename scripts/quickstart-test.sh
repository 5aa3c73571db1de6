#!/bin/sh
# From a fresh Debian 12 machine: install, build, run the whole test suite on
# lavapipe. Arguments go to CMake's configure step (scripts/build.sh).
set -eu
cd "$(dirname "$0")/.."
if [ "$(id -u)" -eq 0 ]; then scripts/install-dependencies.sh; fi
scripts/build.sh "$@"
ctest --test-dir build --output-on-failure -j2
