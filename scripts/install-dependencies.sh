#!/bin/sh
# Installs what building, testing and packaging need (file and dpkg-dev are
# what cpack -G DEB uses; Slurm and munge what the farm test starts a
# cluster with), from Debian 12's packages. Run as root.
set -eu
export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends \
  build-essential cmake ninja-build pkg-config file \
  libvulkan-dev vulkan-validationlayers mesa-vulkan-drivers glslang-tools \
  libglm-dev libtinygltf-dev libdraco-dev libmeshoptimizer-dev libembree-dev libpng-dev libjpeg-dev libopenimageio-dev openimageio-tools libgtest-dev \
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev \
  libglfw3-dev libx11-dev libxext-dev libimgui-dev xvfb xauth \
  munge slurmctld slurmd slurm-client python3-yaml
