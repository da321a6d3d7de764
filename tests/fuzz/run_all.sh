#!/usr/bin/env bash
# Runs every libFuzzer target (one per tests/fuzz/corpus/<target>/) for DURATION seconds (default 60) from its seed corpus and fails
# on the first crash, leak, timeout or out-of-memory.
#   tests/fuzz/run_all.sh [DURATION]          (after: cmake --preset fuzz && cmake --build --preset fuzz)
# New inputs that reach new code go to build/fuzz/corpus/<target>/ (the seeds stay as they are);
# a crash is written to build/fuzz/crashes/<target>/ and should become a file under
# tests/fuzz/regressions/<target>/ (FuzzReplayTests replays those in every build) with its fix.
# Prints, per target, the executions run. Environment: FUZZ_BUILD (default build/fuzz),
# FUZZ_JOBS (parallel workers per target, default 1).
set -euo pipefail
cd "$(dirname "$0")/../.."
duration=${1:-60}
build=${FUZZ_BUILD:-build/fuzz}
status=0
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=1:halt_on_error=1"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:+$UBSAN_OPTIONS:}print_stacktrace=1:halt_on_error=1"
# Every seed-corpus folder is a target (tests/fuzz/CMakeLists.txt builds fuzz-<folder> for each).
for dir in tests/fuzz/corpus/*/; do
    target=$(basename "$dir")
    bin="$build/tests/fuzz/fuzz-$target"
    [ -x "$bin" ] || { echo "missing $bin: cmake --preset fuzz && cmake --build --preset fuzz" >&2; exit 2; }
    work="$build/corpus/$target"
    crashes="$build/crashes/$target"
    mkdir -p "$work" "$crashes"
    log="$build/fuzz-$target.log"
    echo "== fuzz-$target for ${duration}s"
    # -max_len: scripts and PNG headers are small; a 10 MB line is covered by the unit tests.
    # -timeout: one input that takes longer than 10 s is a hang.
    if "$bin" "$work" "tests/fuzz/corpus/$target" -max_total_time="$duration" -max_len=8192 \
          -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$crashes/" \
          ${FUZZ_JOBS:+-fork=$FUZZ_JOBS} >"$log" 2>&1; then
        echo "   $(grep -E '^stat::number_of_executed_units' "$log" | tail -1 | awk '{print $2}') executions, no crash"
    else
        status=1
        echo "   CRASH: see $log and $crashes/" >&2
        tail -40 "$log" >&2
    fi
done
exit $status
