#!/usr/bin/env bash
# Static checks on the project's own code and text (docs/testing.md), in order:
#   1. history words: the project's text (README, docs, comments, scripts, test names: tracked and
#      new *.md *.h *.cpp *.sh *.py *.cmake *.in CMakeLists.txt) speaks of what the code does, not
#      of who made it in which work period or for which tracker entry (history_pattern below).
#      Each hit is printed as file:line: text. Before/after figures belong in CHANGELOG.md and
#      docs/history/, which are checked for these words too.
#   2. clang-format-14 in check mode on every tracked C/C++ file (each finds its .clang-format);
#   3. clang-tidy-14 with the root .clang-tidy over the translation units of
#      build/compile_commands.json, run in parallel.
# Usage: scripts/check.sh [--all | --words | file...]
#   default  all three; clang-tidy on the shipped code (src/, plugins/, apps/, demos/)
#   --all    clang-tidy on the tests and benchmarks too (about 2.5x longer; docs/testing.md)
#   --words  the history-word check only (no build needed; the ctest "history_words" runs it)
#   file...  the three checks on those files only (--words file... : the word check on them)
# A clang-tidy finding fails the check unless its file is listed in scripts/tidy-pending.txt
# (known findings, printed as pending, not fatal).
# Environment: HVG_BUILD_DIR (for compile_commands.json), HVG_TIDY_JOBS (default nproc).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HVG_BUILD_DIR:-$ROOT/build}"
JOBS="${HVG_TIDY_JOBS:-$(nproc)}"
cd "$ROOT"
status=0

all=0
words_only=0
case "${1:-}" in
  --all) all=1; shift ;;
  --words) words_only=1; shift ;;
esac

# 1. History words. Each alternative is a whole word or phrase, so that ordinary words pass
#    ("leads to", "issues a query", "#include", OMPL's and CGAL's names); numbers only count after
#    the tracker's words, or as "#N" after a preposition or in parentheses (not "#333", a colour).
#    The words are assembled from pieces, so that this script's own text stays clean for the check.
w_s=ess w_e=ngineer w_l=ead w_i=ntegrat w_b=ranch
history_pattern="\\<s${w_s}ions?\\>|\\<s${w_s}ion-?[0-9]|\\<e${w_e}s?\\>|\\<(the|a|our) l${w_l}s?\\>"
history_pattern+="|\\<l${w_l}.s\\>|\\<i${w_i}ors?\\>|\\<this b${w_b}\\>"
history_pattern+='|\<(issues?|PRs?|pull requests?) ?#?[0-9]+'
history_pattern+='|\<(see|fix(es|ed)?|clos(es|ed)?|in|of|from|for|by) #[0-9]{1,4}\>|\(#[0-9]{1,4}\)'
if [ "$#" -gt 0 ]; then
  text_files=("$@")
elif git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t text_files < <(git ls-files --cached --others --exclude-standard -- '*.md' '*.h' \
    '*.cpp' '*.sh' '*.py' '*.cmake' '*.in' 'CMakeLists.txt' '*/CMakeLists.txt' | sort -u)
else  # a source tree without git (an unpacked archive): every such file but build folders
  mapfile -t text_files < <(find . \( -name 'build*' -o -name '.git' \) -prune -o -type f \
    \( -name '*.md' -o -name '*.h' -o -name '*.cpp' -o -name '*.sh' -o -name '*.py' \
    -o -name '*.cmake' -o -name '*.in' -o -name CMakeLists.txt \) -print | sed 's|^\./||' | sort)
fi
word_hits=()
for f in "${text_files[@]}"; do
  [ -f "$f" ] || continue
  case "$f" in test/fuzz/corpus/* | test/fuzz/regressions/*) continue ;; esac
  # The pattern's own definition above is the one place these words may stand.
  while IFS= read -r hit; do word_hits+=("$f:$hit"); done < <(grep -n -i -E "$history_pattern" "$f" |
    grep -v 'history_pattern' || true)
done
if [ "${#word_hits[@]}" -ne 0 ]; then
  echo "history words: ${#word_hits[@]} line(s) speak of how the project was made, not what it does"
  echo "  (say what the code does; before/after figures go to CHANGELOG.md or docs/history/):"
  printf '  %s\n' "${word_hits[@]}"
  status=1
else
  echo "history words: ${#text_files[@]} files clean"
fi
if [ "$words_only" = 1 ]; then exit "$status"; fi

tidy_scope='^(src|plugins|apps|demos)/'
if [ "$#" -gt 0 ]; then
  files=("$@")
  tidy_scope='.'
else
  mapfile -t files < <(git ls-files '*.cpp' '*.h')
  if [ "$all" = 1 ]; then tidy_scope='.'; fi
fi

# 2. clang-format (a file may be a symlink's target style: bench/ompl, demos/ompl -> plugins/).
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

# 3. clang-tidy over translation units (.cpp files in compile_commands.json).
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
