#!/usr/bin/env bash
# The suite under AddressSanitizer and UndefinedBehaviorSanitizer (run by scripts/test.sh after
# the Release suite): a second build in ./build-sanitize (-O1, -fsanitize=address,undefined,
# any report fatal), then every test but the long end-to-end runs (labels examples, docs and
# slow: at a few times their Release cost they would double the stage, and shorter tests run
# the same code). Without MPI: Open MPI's own allocations would be reported as leaks; the
# Release stage runs the MPI tests.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-sanitize"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DGRANOO_SANITIZE=address,undefined -DGRANOO_BUILD_BENCHMARKS=OFF -DGRANOO_MPI=OFF >/dev/null
cmake --build "$build" -j "$jobs"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-PASSIVE}"
# Labels mark whole test programs; these long GoogleTest cases (100,000 steps of the
# integrator, two helical springs of beams, the cooker run four times) run code that shorter
# cases run under the sanitizers too.
long_cases="HundredThousandSteps|HelicalSpring|SameSeedGivesTheSameFileWhateverTheThreads"
ctest --test-dir "$build" --output-on-failure -j "$jobs" -LE "examples|docs|slow" -E "$long_cases"
