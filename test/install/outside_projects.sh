#!/usr/bin/env bash
# Installs the build into a temporary prefix and builds and runs, as outside projects, the three
# routes of README.md "Use it from your project", with the files the README shows
# (docs/examples/): find_package(hvg COMPONENTS ompl), pkg-config, add_subdirectory.
# Arguments: build dir, source dir, work dir. Environment: HVG_GENERATOR, CC, CXX and
# HVG_LAUNCHER (the build's generator, compilers and compiler launcher, e.g. ccache).
set -euo pipefail
BUILD=$1
SRC=$2
WORK=$3
EXAMPLES=$SRC/docs/examples
PREFIX=$WORK/prefix
MAP=$PREFIX/share/hvg/Berlin_0_256.map
rm -rf "$WORK"
mkdir -p "$WORK"
configure_args=(-G "$HVG_GENERATOR" -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if [ -n "${HVG_LAUNCHER:-}" ]; then
  configure_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$HVG_LAUNCHER")
fi
c_args=(-DCMAKE_C_COMPILER="$CC")  # hvg's own project() enables C too
if [ -n "${HVG_LAUNCHER:-}" ]; then c_args+=(-DCMAKE_C_COMPILER_LAUNCHER="$HVG_LAUNCHER"); fi
step() { echo; echo "== $*"; }

step "cmake --install $BUILD --prefix $PREFIX"
cmake --install "$BUILD" --prefix "$PREFIX" > "$WORK/install.log"
for f in include/hvg/engine/hvg.h include/hvg_ompl/HVGPathSimplifier.h bin/hvg \
         share/hvg/Berlin_0_256.map; do
  test -e "$PREFIX/$f" || { echo "not installed: $f"; exit 1; }
done
CONFIG=$(find "$PREFIX" -name hvgConfig.cmake)
PC=$(find "$PREFIX" -name hvg.pc)
test -n "$CONFIG" && test -f "$(dirname "$CONFIG")/hvgConfigVersion.cmake" && test -n "$PC"
echo "installed: ${CONFIG#"$PREFIX"/}, ${PC#"$PREFIX"/}, bin/hvg, share/hvg"

step "the installed hvg finds its data under the prefix"
"$PREFIX/bin/hvg" demo --help | grep -F "$MAP"
(cd "$WORK" && "$PREFIX/bin/hvg" demo --out "$WORK/demo" > "$WORK/demo.log")
head -2 "$WORK/demo.log"

step "find_package(hvg 0.1 REQUIRED COMPONENTS ompl): RRTConnect + hvg()"
mkdir -p "$WORK/find_package"
cp "$EXAMPLES/find_package/CMakeLists.txt" "$WORK/find_package/"
cp "$EXAMPLES/ompl_rrtconnect.cpp" "$WORK/find_package/main.cpp"
cmake -S "$WORK/find_package" -B "$WORK/find_package/build" "${configure_args[@]}" \
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$PREFIX" > "$WORK/find_package.log" 2>&1 ||
  { cat "$WORK/find_package.log"; exit 1; }
if grep -q "CMake Warning" "$WORK/find_package.log"; then
  cat "$WORK/find_package.log"
  echo "find_package(hvg) made CMake warn"
  exit 1
fi
cmake --build "$WORK/find_package/build" >> "$WORK/find_package.log"
"$WORK/find_package/build/app" "$MAP"

step "find_package(hvg 1.0) is refused (SameMajorVersion)"
mkdir -p "$WORK/version"
sed 's/find_package(hvg 0.1/find_package(hvg 1.0/' "$EXAMPLES/find_package/CMakeLists.txt" \
    > "$WORK/version/CMakeLists.txt"
cp "$EXAMPLES/ompl_rrtconnect.cpp" "$WORK/version/main.cpp"
if cmake -S "$WORK/version" -B "$WORK/version/build" "${configure_args[@]}" \
         -DCMAKE_PREFIX_PATH="$PREFIX" > "$WORK/version.log" 2>&1; then
  echo "hvg 0.1 was accepted for find_package(hvg 1.0)"
  exit 1
fi
grep -o 'hvgConfig.cmake, version: 0.1.0' "$WORK/version.log" | head -1

step "pkg-config (engine only)"
mkdir -p "$WORK/pkg-config"
cp "$EXAMPLES/engine.cpp" "$WORK/pkg-config/main.cpp"
(cd "$WORK/pkg-config" &&
   PREFIX=$PREFIX CXX=$CXX bash -eux "$EXAMPLES/pkg-config/build.sh" > build.log 2>&1 ||
   { cat build.log; exit 1; }
 grep -F -- '-o app' build.log && ./app "$MAP")

step "add_subdirectory(hvg EXCLUDE_FROM_ALL), shared libraries, no build type"
mkdir -p "$WORK/add_subdirectory"
cp "$EXAMPLES/add_subdirectory/CMakeLists.txt" "$WORK/add_subdirectory/"
cp "$EXAMPLES/engine.cpp" "$WORK/add_subdirectory/main.cpp"
ln -s "$SRC" "$WORK/add_subdirectory/hvg"
cmake -S "$WORK/add_subdirectory" -B "$WORK/add_subdirectory/build" "${configure_args[@]}" \
      "${c_args[@]}" -DBUILD_SHARED_LIBS=ON > "$WORK/add_subdirectory.log" 2>&1 ||
  { cat "$WORK/add_subdirectory.log"; exit 1; }
if grep -q "CMake Warning" "$WORK/add_subdirectory.log"; then
  cat "$WORK/add_subdirectory.log"
  echo "hvg as a subproject made CMake warn in the parent"
  exit 1
fi
cache=$WORK/add_subdirectory/build/CMakeCache.txt
grep -qx 'CMAKE_BUILD_TYPE:STRING=' "$cache" || { echo "the parent's build type was set"; exit 1; }
for o in HVG_BUILD_TESTS HVG_BUILD_DEMOS HVG_BUILD_BENCH HVG_INSTALL; do
  grep -qx "$o:BOOL=OFF" "$cache" || { echo "$o is not OFF in a subproject"; exit 1; }
done
cmake --build "$WORK/add_subdirectory/build" >> "$WORK/add_subdirectory.log"
test ! -e "$WORK/add_subdirectory/build/bin" || { echo "hvg wrote into the parent's bin/"; exit 1; }
lib=$(find "$WORK/add_subdirectory/build/hvg" -name 'libhvg.so*' | head -1)
test -n "$lib" || { echo "BUILD_SHARED_LIBS=ON gave no libhvg.so"; exit 1; }
echo "parent cache untouched (CMAKE_BUILD_TYPE empty, HVG_BUILD_* OFF); ${lib#"$WORK"/}"
"$WORK/add_subdirectory/build/app" "$SRC/data/Berlin_0_256.map"

step "all routes passed"
