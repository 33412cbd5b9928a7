#!/usr/bin/env bash
# The README's first command: installs what is missing, builds, and runs the main demo on the
# bundled map data/Berlin_0_256.map (A* + HVG), leaving hvg-demo.png and hvg-demo.svg.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$ROOT/scripts/install-deps.sh"
bash "$ROOT/scripts/build.sh" hvg_cli
cd "$ROOT"
"${HVG_BUILD_DIR:-$ROOT/build}/bin/hvg" demo "$@"
