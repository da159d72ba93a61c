#!/usr/bin/env bash
# Installs, from Debian's own repositories, everything quadflow needs to build
# Gmsh 4.13.1 with quadflow compiled in, and to run the test suite.
# Safe to run again: apt-get skips what is already installed.
set -euo pipefail

if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi

packages=(
  # toolchain
  build-essential cmake ninja-build ccache git dpkg-dev xz-utils ca-certificates
  # Gmsh's dependencies (system contrib, so no bundled Eigen/ALGLIB/...)
  libeigen3-dev libalglib-dev libann-dev libgmm++-dev voro++-dev libmetis-dev
  liblapack-dev libblas-dev zlib1g-dev libpng-dev libjpeg-dev
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
  libocct-ocaf-dev libocct-data-exchange-dev
  libfltk1.3-dev fluid libglu1-mesa-dev libgl-dev
  libxcursor-dev libxinerama-dev libxft-dev libxfixes-dev libxrender-dev
  # quadflow's core
  catch2 liblbfgspp-dev libboost-graph-dev liblemon-dev
  # the core under sanitizers, and its fuzzers (libFuzzer comes with clang)
  clang
  # tests: Python API, GUI under a virtual X server, screenshots
  python3 python3-matplotlib time xvfb xauth x11-apps xdotool imagemagick libgl1-mesa-dri
  # the Debian package: its check
  lintian
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
echo "install-deps: all ${#packages[@]} packages present"
