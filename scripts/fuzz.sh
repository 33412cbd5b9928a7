#!/usr/bin/env bash
# Builds the libFuzzer targets (clang 14, ASan + UBSan, build-fuzz/) and runs each for SECONDS
# (default 60) on its seed corpus test/fuzz/corpus/fuzz_<name>/. Usage:
#   scripts/fuzz.sh [seconds] [target...]      e.g. scripts/fuzz.sh 1800 fuzz_image
# New inputs go to build-fuzz/corpus/fuzz_<name>/ (the repo's seeds stay small); crashes to
# build-fuzz/crashes/fuzz_<name>/, each of which becomes a test in test/fuzz/regressions_test.cpp.
# Logs: build-fuzz/logs/fuzz_<name>.log (the last "#N ... cov: ... ft: ..." line is the summary).
# Environment: HVG_FUZZ_BUILD_DIR, HVG_FUZZ_JOBS (targets run at a time, default 1),
# HVG_FUZZ_RSS_MB (libFuzzer's -rss_limit_mb and -malloc_limit_mb, default 2048),
# HVG_FUZZ_KEEP_GOING=1 (fork mode: keep fuzzing after a crash, for long unattended runs).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HVG_FUZZ_BUILD_DIR:-$ROOT/build-fuzz}"
SECONDS_EACH="${1:-60}"
shift || true
JOBS="${HVG_FUZZ_JOBS:-1}"
RSS="${HVG_FUZZ_RSS_MB:-2048}"
EXTRA=()
if [ "${HVG_FUZZ_KEEP_GOING:-0}" = 1 ]; then
  EXTRA=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1)
fi

if [ ! -f "$BUILD/build.ninja" ]; then
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DHVG_FUZZ=ON \
    -DHVG_BUILD_OMPL=OFF -DHVG_BUILD_TESTS=OFF -DHVG_BUILD_DEMOS=OFF -DHVG_BUILD_BENCH=OFF \
    ${CCACHE_DIR:+-DCMAKE_CXX_COMPILER_LAUNCHER=ccache}
fi
if [ "$#" -gt 0 ]; then
  targets=("$@")
else
  mapfile -t targets < <(cd "$ROOT/test/fuzz" && ls fuzz_*.cpp | sed 's/\.cpp$//')
fi
cmake --build "$BUILD" --parallel "$(nproc)" --target "${targets[@]}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
mkdir -p "$BUILD/logs"
run() {
  local t="$1"
  mkdir -p "$BUILD/corpus/$t" "$BUILD/crashes/$t"
  echo "fuzz: $t for ${SECONDS_EACH}s (log $BUILD/logs/$t.log)"
  local rc=0
  "$BUILD/bin/$t" -max_total_time="$SECONDS_EACH" -rss_limit_mb="$RSS" -malloc_limit_mb="$RSS" \
    -timeout=25 -print_final_stats=1 "${EXTRA[@]}" -artifact_prefix="$BUILD/crashes/$t/" \
    "$BUILD/corpus/$t" "$ROOT/test/fuzz/corpus/$t" >"$BUILD/logs/$t.log" 2>&1 || rc=$?
  echo "fuzz: $t exit $rc: $(grep -E '^#[0-9]+' "$BUILD/logs/$t.log" | tail -1)"
  return "$rc"
}
status=0
pids=()
for t in "${targets[@]}"; do
  run "$t" &
  pids+=("$!")
  if [ "${#pids[@]}" -ge "$JOBS" ]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
if [ "$status" -ne 0 ]; then echo "fuzz: a target failed; see $BUILD/crashes/ and the logs"; fi
exit "$status"
