#!/usr/bin/env bash
# On a fresh Debian 12 machine: installs what is missing, builds Gmsh 4.13.1 with quadflow
# compiled in, and meshes a real CAD model from the Gmsh source (MAMBO's s34) with quadflow.
#
#   bash scripts/setup.sh [BUILD_DIR]      (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}

bash scripts/build.sh "$build"
model="$build/gmsh-4.13.1/benchmarks/step/mambo_s34.step"
"$build/gmsh-build/gmsh" "$model" -2 -algo quadflow -o mambo_s34.msh
echo "setup: wrote mambo_s34.msh; run $build/gmsh-build/gmsh mambo_s34.msh to look at it"
