#!/bin/sh
# Configures and builds into ./build (Release unless a build type is given).
# Arguments go to CMake's configure step, e.g. -DREFLECT_BUILD_VIEWER=OFF.
set -eu
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja "$@"
cmake --build build
