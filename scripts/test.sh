#!/usr/bin/env bash
# Runs quadflow's whole test suite: installs what is missing, builds (Gmsh with quadflow
# compiled in, the core and its tests), then runs every test with ctest.
#
#   bash scripts/test.sh [BUILD_DIR]       (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}

bash scripts/build.sh "$build"
ctest --test-dir "$build" --output-on-failure -j 2
