#!/usr/bin/env bash
# Installs what is missing and builds everything: Gmsh 4.13.1 with quadflow compiled in, the
# core and the tests.
#
#   bash scripts/build.sh [BUILD_DIR]      (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}

bash scripts/install-deps.sh
cmake -S . -B "$build" -G Ninja
cmake --build "$build"
