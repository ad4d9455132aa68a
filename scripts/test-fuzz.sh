#!/usr/bin/env bash
# The fuzz stage of scripts/test.sh, where clang is installed (elsewhere it says so and stops):
# a clang build in ./build-fuzz of the libFuzzer targets of the parsers only (tests/fuzz;
# -DGRANOO_FUZZ=ON with AddressSanitizer and UndefinedBehaviorSanitizer; the coverage
# instrumentation slows the whole suite ~10x, so the suite itself runs in the GCC sanitizer
# build), then each target for GRANOO_FUZZ_SECONDS (60) from its seed corpus, and the inputs
# of its past findings (CTest label fuzz). GRANOO_FUZZ_BUILD_ONLY=1: build only.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-fuzz"
jobs="$(nproc 2>/dev/null || echo 2)"
if ! command -v clang++ >/dev/null 2>&1 || ! command -v clang >/dev/null 2>&1; then
  echo "test-fuzz: clang is not installed: the fuzz stage is skipped (apt-get install clang)"
  exit 0
fi
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DGRANOO_FUZZ=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DGRANOO_SANITIZE=address,undefined -DGRANOO_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "$jobs" --target fuzz_input fuzz_sample fuzz_command_line
[ -z "${GRANOO_FUZZ_BUILD_ONLY:-}" ] || exit 0
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
ctest --test-dir "$build" --output-on-failure -j "$jobs" -L fuzz
