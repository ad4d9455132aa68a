#!/usr/bin/env bash
# README command B: set up, build, and run the whole test suite with CTest, then again under
# the sanitizers (scripts/test-sanitizers.sh), then the fuzz targets where clang is installed
# (scripts/test-fuzz.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
jobs="$(nproc 2>/dev/null || echo 2)"
# Tests run two at a time, each with OpenMP threads: passive waiting keeps idle threads from
# spinning against the other test process.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-PASSIVE}"
ctest --test-dir "$root/build" --output-on-failure -j "$jobs"
"$root/scripts/test-sanitizers.sh"
"$root/scripts/test-fuzz.sh"
