#!/usr/bin/env bash
# Static checks on the project's own code (docs/testing.md): clang-format-14 in check mode on every
# tracked C/C++ file (each file finds its own .clang-format), then clang-tidy-14 with the root
# .clang-tidy over the translation units of build/compile_commands.json, run in parallel.
# Usage: scripts/check.sh [--all | file...]
#   default  clang-format on every file, clang-tidy on the shipped code (src/, plugins/, demos/)
#   --all    clang-tidy on the tests and benchmarks too (about 2.5x longer; docs/testing.md)
#   file...  both checks on those files only
# A clang-tidy finding fails the check unless its file is listed in scripts/tidy-pending.txt
# (findings in files other engineers own, reported to them; printed, not fatal).
# Environment: HVG_BUILD_DIR (for compile_commands.json), HVG_TIDY_JOBS (default nproc).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HVG_BUILD_DIR:-$ROOT/build}"
JOBS="${HVG_TIDY_JOBS:-$(nproc)}"
cd "$ROOT"
status=0

all=0
if [ "${1:-}" = "--all" ]; then
  all=1
  shift
fi
tidy_scope='^(src|plugins|apps|demos)/'
if [ "$#" -gt 0 ]; then
  files=("$@")
  tidy_scope='.'
else
  mapfile -t files < <(git ls-files '*.cpp' '*.h')
  if [ "$all" = 1 ]; then tidy_scope='.'; fi
fi

# 1. clang-format (a file may be a symlink's target style: bench/ompl, demos/ompl -> plugins/).
fmt_bad=()
for f in "${files[@]}"; do
  case "$f" in *.cpp | *.h) ;; *) continue ;; esac
  clang-format-14 --dry-run -Werror "$f" >/dev/null 2>&1 || fmt_bad+=("$f")
done
if [ "${#fmt_bad[@]}" -ne 0 ]; then
  echo "clang-format: ${#fmt_bad[@]} file(s) not formatted (run clang-format-14 -i on them):"
  printf '  %s\n' "${fmt_bad[@]}"
  status=1
else
  echo "clang-format: ${#files[@]} files clean"
fi

# 2. clang-tidy over translation units (.cpp files in compile_commands.json).
if [ ! -f "$BUILD/compile_commands.json" ]; then
  echo "clang-tidy: no $BUILD/compile_commands.json (configure the Release build first)"
  exit 1
fi
mapfile -t units < <(python3 - "$BUILD/compile_commands.json" "$ROOT" "$tidy_scope" "${files[@]}" <<'PY'
import json, os, re, sys
db, root, scope, wanted = sys.argv[1], sys.argv[2], re.compile(sys.argv[3]), set(sys.argv[4:])
seen = set()
for e in json.load(open(db)):
    f = os.path.relpath(os.path.join(e["directory"], e["file"]), root)
    if f in wanted and scope.search(f) and f not in seen:
        seen.add(f)
        print(f)
PY
)
pending=()
if [ -f "$ROOT/scripts/tidy-pending.txt" ]; then
  mapfile -t pending < <(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "$ROOT/scripts/tidy-pending.txt")
fi
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
start=$SECONDS
tidy_rc=0
if [ "${#units[@]}" -gt 0 ]; then
  PYTHONUNBUFFERED=1 run-clang-tidy-14 -p "$BUILD" -j "$JOBS" -quiet "${units[@]/#/$ROOT/}" \
    >"$log" 2>&1 || tidy_rc=$?
fi
# (run-clang-tidy-14 always passes --use-color: strip the colour codes first.)
sed -i 's/\x1b\[[0-9;]*m//g' "$log"
# Every unit must have been analysed (run-clang-tidy prints each command as it finishes); a
# compile error or an interrupted run is a failure, never a clean result.
done_units="$(grep -c '^clang-tidy-14 ' "$log" || true)"
if [ "$tidy_rc" -ne 0 ] || [ "$done_units" -ne "${#units[@]}" ]; then
  echo "clang-tidy: did not complete (exit $tidy_rc, $done_units of ${#units[@]} units); its output:"
  grep -E 'error:|Error' "$log" | head -20
  status=1
fi
# Findings as "file:line:col: warning: ... [check]", relative to the root, once each.
mapfile -t findings < <(grep -E '^/[^ ]+:[0-9]+:[0-9]+: (warning|error):' "$log" |
  sed "s|^$ROOT/||" | grep -v '^/' | sort -u)  # third-party headers (CGAL's Mpzf.h) are not ours
fatal=()
later=()
for f in "${findings[@]}"; do
  file="${f%%:*}"
  is_pending=0
  for p in "${pending[@]}"; do [ "$file" = "$p" ] && is_pending=1; done
  if [ "$is_pending" = 1 ]; then later+=("$f"); else fatal+=("$f"); fi
done
echo "clang-tidy: ${#units[@]} translation units in $((SECONDS - start)) s, ${#fatal[@]} finding(s)," \
  "${#later[@]} pending in files listed in scripts/tidy-pending.txt"
if [ "${#later[@]}" -ne 0 ]; then printf '  pending: %s\n' "${later[@]}"; fi
if [ "${#fatal[@]}" -ne 0 ]; then
  printf '  %s\n' "${fatal[@]}"
  status=1
fi
if [ "$status" -eq 0 ]; then echo "static checks: clean"; else echo "static checks: FAILED"; fi
exit "$status"
