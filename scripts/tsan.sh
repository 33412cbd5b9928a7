#!/usr/bin/env bash
# ThreadSanitizer: builds the thread pool, engine, plugin and concurrency tests (build-tsan/, -O1)
# and runs them with halt_on_error. scripts/test.sh (CI) calls it; docs/testing.md quotes its
# last clean run. Environment: HVG_TSAN_BUILD_DIR, HVG_TSAN_LOG (a copy of ctest's output).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HVG_TSAN_BUILD_DIR:-$ROOT/build-tsan}"
LOG="${HVG_TSAN_LOG:-$BUILD/tsan.log}"
TARGETS=(thread_pool_test hvg_test shared_grid_test shared_engine_test pool_lifetime_test
         shared_search_test hvg_path_simplifier_test grid_hvg_planner_test grid_validity_test
         plan_many_test)

if [ ! -f "$BUILD/build.ninja" ]; then
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DHVG_TSAN=ON \
    -DHVG_BUILD_BENCH=OFF -DHVG_BUILD_DEMOS=OFF \
    ${HVG_SHARED_MAPS_DIR:+-DHVG_SHARED_MAPS_DIR="$HVG_SHARED_MAPS_DIR"}
fi
mkdir -p "$(dirname "$LOG")"
if ! cmake --build "$BUILD" --parallel "$(nproc)" --target "${TARGETS[@]}"; then
  echo "TSan build failed" >"$LOG"
  exit 1
fi
# Only the targets above are built; the others' tests show up as *_NOT_BUILT and are skipped.
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
cd "$BUILD"
# The docs' programs, doxygen and the install round trip are not built (or not threaded) here;
# the "resource" tests set address-space limits that the TSan runtime cannot live with.
ctest --output-on-failure --parallel "$(nproc)" --timeout 900 \
  -E 'NOT_BUILT|^example_|^doc$|^outside_projects$' -LE resource 2>&1 | tee "$LOG"
