#!/bin/sh
# From a fresh Debian 12 machine: install, build, render the default scene to default.png.
set -eu
cd "$(dirname "$0")/.."
if [ "$(id -u)" -eq 0 ]; then scripts/install-dependencies.sh; fi
scripts/build.sh
# Without a GPU, Mesa's lavapipe renders on the CPU.
./build/tools/render -o default.png
