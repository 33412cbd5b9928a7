#!/usr/bin/env bash
# The README's test command, and all that CI (.ci/run) does. In order:
#   1. installs what is missing, builds everything (Release, build/) and runs the whole suite;
#   2. AddressSanitizer + UndefinedBehaviorSanitizer: builds only the tests and bin/hvg (build-asan/,
#      -O1) and runs the suite, minus the tests named in SANITIZER_SKIP below and those labelled
#      "resource" (they set address-space limits that a sanitizer runtime cannot live with);
#   3. ThreadSanitizer on the thread pool, engine, plugin and concurrency tests (scripts/tsan.sh);
#   4. the static checks (scripts/check.sh: clang-format and clang-tidy).
# Prints every suite's ctest summary and exits non-zero if any step failed (all steps run).
# Environment: HVG_BUILD_DIR, HVG_ASAN_BUILD_DIR, HVG_TSAN_BUILD_DIR (build folders);
# HVG_TEST_QUICK=1 runs step 1 only. See docs/testing.md.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HVG_BUILD_DIR:-$ROOT/build}"
ASAN_BUILD="${HVG_ASAN_BUILD_DIR:-$ROOT/build-asan}"
JOBS="$(nproc)"
LOGS="$BUILD/test-logs"
# Too slow under ASan for CI (docs/testing.md has their times); the Release suite runs them.
SANITIZER_SKIP='SharedMaps|^outside_projects$|^doc$'

bash "$ROOT/scripts/install-deps.sh"
start=$SECONDS
stamp() { echo "hvg test: $1 ($(((SECONDS - start) / 60)) min $(((SECONDS - start) % 60)) s)"; }
failed=()

bash "$ROOT/scripts/build.sh"
mkdir -p "$LOGS"
stamp "Release build done"
(cd "$BUILD" && ctest --output-on-failure --parallel "$JOBS" --timeout 900) 2>&1 |
  tee "$LOGS/release.log" || failed+=("Release suite")
# The pytest suite ran as the ctest python_tests: its closing line, for the summary.
grep -E '^[0-9]+ (passed|failed).* in [0-9.]+s' "$BUILD/Testing/Temporary/LastTest.log" |
  tail -1 >"$LOGS/python.log" || true
stamp "Release suite done"
if [ "${HVG_TEST_QUICK:-0}" = 1 ]; then
  [ "${#failed[@]}" -eq 0 ] || exit 1
  exit 0
fi

# ASan + UBSan. Only what the suite runs is built: the test executables, bin/hvg (the CLI
# tests run it) and the Python module (python_tests preloads the runtime); no benchmark, no demo.
if [ ! -f "$ASAN_BUILD/build.ninja" ]; then
  cmake -S "$ROOT" -B "$ASAN_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DHVG_SANITIZE=ON -DHVG_BUILD_BENCH=OFF \
    ${HVG_SHARED_MAPS_DIR:+-DHVG_SHARED_MAPS_DIR="$HVG_SHARED_MAPS_DIR"}
fi
mapfile -t asan_targets < <(ninja -C "$ASAN_BUILD" -t targets all |
  sed -n -E 's/^([A-Za-z0-9_]+_test|example_[a-z_]+|hvg_cli|hvg_python): phony$/\1/p' | grep -v '^cmake_')
asan_ok=1
cmake --build "$ASAN_BUILD" --parallel "$JOBS" --target "${asan_targets[@]}" || asan_ok=0
stamp "ASan+UBSan build done"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$ROOT/test/sanitizers/lsan.supp:print_suppressions=0"
if [ "$asan_ok" = 1 ]; then
  (cd "$ASAN_BUILD" && ctest --output-on-failure --parallel "$JOBS" --timeout 900 \
    -E "$SANITIZER_SKIP" -LE resource) 2>&1 | tee "$LOGS/asan.log" || failed+=("ASan+UBSan suite")
else
  echo "ASan+UBSan build failed" >"$LOGS/asan.log"
  failed+=("ASan+UBSan build")
fi
stamp "ASan+UBSan suite done"
unset ASAN_OPTIONS UBSAN_OPTIONS LSAN_OPTIONS

HVG_TSAN_LOG="$LOGS/tsan.log" bash "$ROOT/scripts/tsan.sh" || failed+=("TSan suite")
stamp "TSan suite done"

bash "$ROOT/scripts/check.sh" 2>&1 | tee "$LOGS/check.log" || failed+=("static checks")
stamp "static checks done"

summary() {
  local tail
  tail="$(grep -E 'tests passed|failed out of' "$2" | tail -1 || true)"
  echo "  $1: ${tail:-no ctest summary (see $2)}"
}
echo "hvg test summary:"
summary "Release     " "$LOGS/release.log"
summary "ASan+UBSan  " "$LOGS/asan.log"
summary "TSan        " "$LOGS/tsan.log"
echo "  Python (pytest, in the Release suite): $(cat "$LOGS/python.log" 2>/dev/null || true)"
echo "  static checks: $(tail -1 "$LOGS/check.log")"
if [ "${#failed[@]}" -ne 0 ]; then
  printf 'hvg test: FAILED: %s\n' "${failed[@]}"
  exit 1
fi
echo "hvg test: all passed"
