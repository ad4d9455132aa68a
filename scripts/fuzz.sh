#!/usr/bin/env bash
# Long fuzzing runs of the parsers' libFuzzer targets (tests/fuzz), one after the other, each
# for SECONDS (default 3600), in the clang build that scripts/test-fuzz.sh makes (built here if
# missing). Each target's corpus grows in build-fuzz/tests/fuzz/fuzz-<target>/corpus, so a second run goes on from the
# first's; crashes, leaks and timeouts are left there as crash-*, leak-*, timeout-*.
# Prints, per target: executions, coverage (libFuzzer's cov and ft), corpus size and findings.
#   scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-fuzz"
seconds="${1:-3600}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_input fuzz_sample fuzz_command_line)
if [ ! -x "$build/tests/fuzz/${targets[0]}" ]; then
  GRANOO_FUZZ_BUILD_ONLY=1 "$root/scripts/test-fuzz.sh"
fi
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
for target in "${targets[@]}"; do
  work="$build/tests/fuzz/fuzz-$target"
  log="$work/long-run.log"
  rc=0
  (cd "$work" && "$build/tests/fuzz/$target" -max_total_time="$seconds" -timeout=20 \
     -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/" corpus seeds) \
     >"$log" 2>&1 || rc=$?
  executions="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)"
  coverage="$(grep -E '^#[0-9]+' "$log" | tail -1 | grep -oE 'cov: [0-9]+ ft: [0-9]+' || true)"
  findings="$(find "$work" -maxdepth 1 -name 'crash-*' -o -maxdepth 1 -name 'leak-*' \
              -o -maxdepth 1 -name 'timeout-*' | wc -l)"
  printf '%s: %s s, %s executions, %s, corpus %s inputs, %s findings, exit %s\n' "$target" \
    "$seconds" "${executions:-?}" "${coverage:-cov ?}" "$(ls "$work/corpus" | wc -l)" \
    "$findings" "$rc"
  [ "$rc" -eq 0 ] || status=1
done
exit "$status"
