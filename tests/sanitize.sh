#!/usr/bin/env bash
# The core under AddressSanitizer and UndefinedBehaviorSanitizer: builds it with clang into
# BUILD_DIR, runs every core test, then runs each libFuzzer target over its corpus in
# fuzz/corpus/ (seeds and every crash found so far, kept as regression inputs) and for
# SECONDS more seconds of fuzzing. A crash fails the run and leaves the input in
# BUILD_DIR/crashes/, to be added to fuzz/corpus/<target>/ with the fix.
#
#   bash tests/sanitize.sh BUILD_DIR [SECONDS]      (default 20)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build=$1
seconds=${2:-20}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
export CCACHE_BASEDIR="$root"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" \
  -DQUADFLOW_BUILD_GMSH=OFF -DQUADFLOW_SANITIZE=ON -DQUADFLOW_FUZZ=ON >/dev/null
cmake --build "$build" --target test_core fuzz_pattern_reader fuzz_parity_solver \
  fuzz_chord_quantizer
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
echo "sanitize: core tests under ASan + UBSan"
"$build/tests/test_core"
mkdir -p "$build/crashes"
for target in pattern_reader parity_solver chord_quantizer; do
  corpus="$root/fuzz/corpus/$target"
  work="$build/corpus/$target"
  mkdir -p "$work"
  echo "sanitize: fuzz_$target, $(ls "$corpus" | wc -l) corpus inputs, then ${seconds} s"
  # the kept inputs first, one by one: a regression fails here
  "$build/fuzz/fuzz_$target" -runs=0 "$corpus" 2>&1 | tail -2
  "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -max_len=4096 -timeout=10 \
    -artifact_prefix="$build/crashes/$target-" -print_final_stats=1 "$work" "$corpus" 2>&1 |
    grep -E "stat::number_of_executed_units|stat::new_units_added|ERROR|SUMMARY|invariant" || true
  if ls "$build/crashes/$target-"* >/dev/null 2>&1; then
    echo "sanitize: fuzz_$target found a crash: $(ls "$build/crashes/$target-"*)"
    exit 1
  fi
done
echo "sanitize: no sanitizer report, no crash"
