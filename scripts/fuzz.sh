#!/usr/bin/env bash
# Runs each libFuzzer target for a bounded time from its seeds (tests/fuzz/seeds/<target>) and
# the inputs of crashes already fixed (tests/fuzz/regressions/<target>). Exits non-zero on the
# first crash, leak, timeout or sanitizer report, leaving the input beside the build.
# usage: scripts/fuzz.sh BUILD_FOLDER SECONDS_PER_TARGET
set -euo pipefail
build=${1:-build-san}
seconds=${2:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
for target in config packing stl; do
  corpus="$build/fuzz-corpus/$target"
  mkdir -p "$corpus"
  echo "fuzz: $target for ${seconds}s"
  (cd "$build" && ./fuzz_$target -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=8192 -print_final_stats=1 -artifact_prefix="fuzz-$target-" \
    "fuzz-corpus/$target" "$root/tests/fuzz/seeds/$target" "$root/tests/fuzz/regressions/$target" \
    > "fuzz-$target.log" 2>&1) || { tail -40 "$build/fuzz-$target.log"; exit 1; }
  grep -E "stat::number_of_executed_units|stat::new_units_added" "$build/fuzz-$target.log" | tr '\n' ' '
  echo
done
