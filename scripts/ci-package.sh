#!/bin/sh
# CI, inside a second fresh Debian 12 root, with the packages that
# scripts/ci-newcomer.sh made in /src/artifacts:
#   - the programs' package alone installs with apt and renders the default
#     scene, as PNG and through the image module as TIFF (its dependencies
#     are complete);
#   - with the -dev package, a project of the user's builds against /usr
#     and renders;
#   - the project itself configures without GoogleTest, GLFW or Dear ImGui
#     (tests and viewer off) and builds with the default generator (Unix
#     Makefiles), and what it builds renders.
set -eu
cd "$(dirname "$0")/.."
. scripts/ci-steps.sh
export DEBIAN_FRONTEND=noninteractive

install_programs() {
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends /src/artifacts/reflect_*.deb
  reflect-render -o /tmp/packaged.png
  [ -s /tmp/packaged.png ]
  # TIFF goes through the packaged image module (OpenImageIO).
  reflect-render -o /tmp/packaged.tif --width 64 --height 36
  [ -s /tmp/packaged.tif ]
  reflect-viewer --version
  reflect-normalmap --help >/dev/null
  # The ray-traced reference needs no device; reflect-compare measures against it.
  reflect-render --raytrace --spp 1 --width 64 --height 36 -o /tmp/traced.png
  reflect-render --width 64 --height 36 -o /tmp/raster.png --reference /tmp/traced.png --reference-threshold 255
  reflect-compare /tmp/raster.png /tmp/traced.png --threshold 255 >/dev/null
}

consumer_against_the_package() {
  apt-get install -y -qq --no-install-recommends /src/artifacts/reflect-dev_*.deb cmake g++ make
  cmake -S examples/render_png -B /tmp/consumer
  cmake --build /tmp/consumer -j2
  /tmp/consumer/render_png /usr/share/reflect/scenes/default/default.gltf /tmp/consumer.png
  [ -s /tmp/consumer.png ]
  # The user's program finds the packaged image module too.
  /tmp/consumer/render_png /usr/share/reflect/scenes/default/default.gltf /tmp/consumer.tif
  [ -s /tmp/consumer.tif ]
}

minimal_build_with_makefiles() {
  # Beyond what reflect-dev brings: what only the build needs (the Draco
  # module links libdraco statically; reflect-render encodes video with
  # FFmpeg's libraries, found through pkg-config).
  apt-get install -y -qq --no-install-recommends glslang-tools libopenimageio-dev openimageio-tools libdraco-dev \
    pkg-config libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  cmake -S . -B /tmp/build-make -DREFLECT_BUILD_TESTS=OFF -DREFLECT_BUILD_VIEWER=OFF \
    -DCMAKE_COMPILE_WARNING_AS_ERROR=ON >/tmp/configure.log 2>&1 || { cat /tmp/configure.log; return 1; }
  cat /tmp/configure.log
  no_cmake_warnings /tmp/configure.log
  cmake --build /tmp/build-make -j2
  /tmp/build-make/bin/reflect-render -o /tmp/make.png
  [ -s /tmp/make.png ]
}

step "the reflect package alone: apt install, render" install_programs
step "reflect-dev: a project of the user's against /usr" consumer_against_the_package
step "tests and viewer off, Unix Makefiles: build and render" minimal_build_with_makefiles
