#!/usr/bin/env bash
# scripts/check.sh --words: fires on planted history words, naming file:line of each, and passes
# ordinary text that merely looks like them. Arguments: source dir, work dir.
set -euo pipefail
SRC=$1
WORK=$2
rm -rf "$WORK"
mkdir -p "$WORK"
bad=$WORK/bad.cpp
good=$WORK/good.md
# The planted words are assembled here, so that this file itself stays clean for the check.
i=issue s=ession e=ngineer
{
  echo "// Fine line."
  echo "// The scan stops early (fixed in $i 12)."
  echo "// S$s 4's engine did this."
  echo "// Measured while three e${e}s were building."
  echo "// Asked for by the l""ead."
  echo "// See #""17 for the discussion."
  echo "// The integ""rator merges this b""ranch."
} > "$bad"
cat > "$good" <<'TXT'
#include <vector>  // "#include" is not a tracker number
A long corridor leads to the goal; the search issues a query per map.
The picture draws blocked cells in #333333 and paths in #1f77b4.
A stop condition is checked (see `StopCondition`).
TXT
out=$WORK/bad.log
if bash "$SRC/scripts/check.sh" --words "$bad" > "$out" 2>&1; then
  cat "$out"
  echo "FAIL: the check passed a file with history words"
  exit 1
fi
for line in 2 3 4 5 6 7; do
  grep -qF "$bad:$line:" "$out" || { cat "$out"; echo "FAIL: $bad:$line not reported"; exit 1; }
done
if grep -qF "$bad:1:" "$out"; then
  cat "$out"
  echo "FAIL: the clean first line was reported"
  exit 1
fi
if ! bash "$SRC/scripts/check.sh" --words "$good" > "$WORK/good.log" 2>&1; then
  cat "$WORK/good.log"
  echo "FAIL: ordinary words were reported"
  exit 1
fi
echo "history_words_test: 6 planted lines reported, ordinary words passed"
