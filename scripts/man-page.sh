#!/usr/bin/env bash
# Writes the hvg(1) man page from the program's own --help texts with help2man: the top-level
# help as NAME/SYNOPSIS/OPTIONS, each command's --help as a COMMANDS section, and what an install
# holds as FILES. Usage: scripts/man-page.sh HVG_BINARY OUT.1 [DATA_DIR] (cmake/HvgInstall.cmake
# runs it): DATA_DIR, the build's data folder that a built binary names in its defaults, is
# written as the installed one, share/hvg.
set -euo pipefail
BIN=$1
OUT=$2
DATA=${3:-}
include="$OUT.include"
roff() {  # literal text for roff, with the build's data folder named as installed
  if [ -n "$DATA" ]; then sed "s|$DATA|share/hvg|g"; else cat; fi |
    sed -e 's/\\/\\e/g' -e "s/^\\([.']\\)/\\\\\\&\\1/"
}
{
  echo "[COMMANDS]"
  for c in plan scen gen demo; do
    echo ".SS \"hvg $c\""
    echo ".nf"
    "$BIN" "$c" --help | roff
    echo ".fi"
  done
  cat <<'TXT'
[FILES]
.TP
.I share/hvg/
under the installation prefix (/usr/share/hvg from the .deb): the demo's map and scenario
(Berlin_0_256.map, Berlin_0_256.map.scen) and a ROS map_server floor plan (floorplan.yaml,
floorplan.png), e.g. hvg plan \-\-map /usr/share/hvg/floorplan.yaml \-\-start 6,110
\-\-goal 194,10 \-\-radius 0.15
.TP
.I share/doc/hvg/
README.md, CHANGELOG.md, LICENSE, and examples/: the programs of the documentation (engine,
OMPL, robot maps) and the CMake, pkg-config and subproject set-ups
[SEE ALSO]
The full documentation is in the docs/ folder of the source (docs/cli.md for this program).
TXT
} > "$include"
help2man --no-info --no-discard-stderr --include="$include" \
  --name="tauten grid paths into Euclidean-shortest ones (homotopic visibility graph)" \
  --output="$OUT" "$BIN"
rm -f "$include"
