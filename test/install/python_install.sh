#!/usr/bin/env bash
# The two routes of docs/python.md "Build, import, install", used from outside the source tree:
# `cmake --install --component python` into a prefix, and `python3 -m pip install .
# --no-build-isolation --no-index` (offline) into a venv with the system's site packages.
# Arguments: build dir, source dir, work dir, python. Environment: HVG_LAUNCHER (e.g. ccache).
set -euo pipefail
BUILD=$1
SRC=$2
WORK=$3
PY=$4
rm -rf "$WORK"
mkdir -p "$WORK"
cd "$WORK"  # not the source folder: hvg must come from the installation
MAP=$SRC/data/Berlin_0_256.map
CHECK="import hvg, sys
g = hvg.Grid.from_file(sys.argv[1])
r = hvg.plan(g, (41, 156), (252, 233), 'jps', 'hvg')
b = hvg.plan_many(g, [(41, 156)], [(252, 233)])
assert abs(r.length - 315.3279131514764) < 1e-9 and b.length[0] == r.length, r.length
print('hvg', hvg.__file__, r.length)"

echo "== cmake --install $BUILD --component python --prefix $WORK/prefix"
cmake --install "$BUILD" --component python --prefix "$WORK/prefix" > install.log
SITE=$(grep -o "$WORK/prefix/[^ ]*/hvg/__init__.py" install.log | head -1 | xargs dirname | xargs dirname)
test -n "$SITE" || { cat install.log; echo "no hvg/__init__.py installed"; exit 1; }
for f in _hvg.pyi py.typed; do test -e "$SITE/hvg/$f" || { echo "not installed: $f"; exit 1; }; done
PYTHONPATH=$SITE "$PY" -c "$CHECK" "$MAP" | tee run.log
grep -q "$SITE/hvg/__init__.py" run.log

echo "== pip install $SRC --no-build-isolation --no-index, in a venv with system site packages"
"$PY" -m venv --system-site-packages venv
HVG_LAUNCHER=${HVG_LAUNCHER:-} venv/bin/python -m pip install "$SRC" --no-build-isolation \
  --no-index --quiet
venv/bin/python -c "$CHECK" "$MAP" | tee run.log
grep -q "$WORK/venv/lib/" run.log
echo "python_install: 2 passed, 0 failed"
