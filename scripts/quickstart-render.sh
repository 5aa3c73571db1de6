#!/bin/sh
# From a fresh Debian 12 machine: install, build, render the default scene to
# default.png. Arguments go to CMake's configure step (scripts/build.sh).
set -eu
cd "$(dirname "$0")/.."
if [ "$(id -u)" -eq 0 ]; then scripts/install-dependencies.sh; fi
scripts/build.sh "$@"
# Without a GPU, Mesa's lavapipe renders on the CPU.
./build/bin/reflect-render -o default.png
