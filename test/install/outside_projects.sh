#!/usr/bin/env bash
# Installs the build into a temporary prefix and builds and runs, as outside projects, the three
# routes of docs/install.md with the files it shows (docs/examples/): find_package(hvg COMPONENTS
# ompl), pkg-config, add_subdirectory. Also: what the install holds (licence, man page, data,
# examples), the README's robot example and docs/examples/robot_maps.cpp run from the install,
# components that do not exist, the standard hvg.pc leaves alone, and the .deb of cpack -G DEB.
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
# outside NAME CMAKELISTS MAIN: $WORK/NAME built as a Release project against the install, with
# no CMake warning (log in NAME.log).
outside() {
  mkdir -p "$WORK/$1"
  cp "$2" "$WORK/$1/CMakeLists.txt"
  cp "$3" "$WORK/$1/main.cpp"
  cmake -S "$WORK/$1" -B "$WORK/$1/build" "${configure_args[@]}" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_PREFIX_PATH="$PREFIX" > "$WORK/$1.log" 2>&1 || { cat "$WORK/$1.log"; exit 1; }
  if grep -q "CMake Warning" "$WORK/$1.log"; then
    cat "$WORK/$1.log"
    echo "find_package(hvg) made CMake warn"
    exit 1
  fi
  cmake --build "$WORK/$1/build" >> "$WORK/$1.log"
}
# refused NAME WHAT: configuring the outside project in $WORK/NAME must fail (log in NAME.log).
refused() {
  if cmake -S "$WORK/$1" -B "$WORK/$1/build" "${configure_args[@]}" \
           -DCMAKE_PREFIX_PATH="$PREFIX" > "$WORK/$1.log" 2>&1; then
    echo "$2 was accepted"
    exit 1
  fi
}

step "cmake --install $BUILD --prefix $PREFIX"
cmake --install "$BUILD" --prefix "$PREFIX" > "$WORK/install.log"
for f in include/hvg/engine/hvg.h include/hvg_ompl/HVGPathSimplifier.h bin/hvg \
         share/hvg/Berlin_0_256.map share/hvg/floorplan.yaml share/hvg/floorplan.png \
         share/doc/hvg/LICENSE share/doc/hvg/NOTICE share/doc/hvg/README.md share/doc/hvg/CHANGELOG.md \
         share/doc/hvg/examples/robot_maps.cpp share/man/man1/hvg.1.gz; do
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

step "the man page hvg(1), from hvg --help"
zcat "$PREFIX/share/man/man1/hvg.1.gz" > "$WORK/hvg.1"
for want in '^\.SH NAME' '^\.SS "hvg plan"' '^\.SS "hvg scen"' '^\.SS "hvg gen"' '^\.SS "hvg demo"' \
            '\\-\\-radius' 'share/hvg'; do
  grep -q -e "$want" "$WORK/hvg.1" || { echo "hvg.1 lacks $want"; exit 1; }
done
if grep -qF "$SRC/data" "$WORK/hvg.1"; then echo "hvg.1 names the build's data folder"; exit 1; fi
grep -A1 '^\.SH NAME' "$WORK/hvg.1" | tail -1

step "the README's robot example from the install: the floor plan as a ROS map, a disc robot"
"$PREFIX/bin/hvg" plan --map "$PREFIX/share/hvg/floorplan.yaml" --start 6,110 --goal 194,10 \
  --radius 0.15 > "$WORK/robot.log"
grep -F "robot    disc of radius 3 cells (0.15 m)" "$WORK/robot.log"
grep -F "check    the final path is valid" "$WORK/robot.log"

step "find_package(hvg 0.1 REQUIRED COMPONENTS ompl): RRTConnect + hvg()"
outside find_package "$EXAMPLES/find_package/CMakeLists.txt" "$EXAMPLES/ompl_rrtconnect.cpp"
"$WORK/find_package/build/app" "$MAP"

step "docs/examples/robot_maps.cpp, as installed, against the install and its floor plan"
outside robot_maps "$PREFIX/share/doc/hvg/examples/find_package/CMakeLists.txt" \
        "$PREFIX/share/doc/hvg/examples/robot_maps.cpp"
"$WORK/robot_maps/build/app" "$PREFIX/share/hvg/floorplan.yaml"

step "find_package(hvg COMPONENTS bogus) names the components there are"
mkdir -p "$WORK/bogus"
sed 's/COMPONENTS ompl)/COMPONENTS bogus)/' "$EXAMPLES/find_package/CMakeLists.txt" \
    > "$WORK/bogus/CMakeLists.txt"
cp "$EXAMPLES/engine.cpp" "$WORK/bogus/main.cpp"
refused bogus "find_package(hvg REQUIRED COMPONENTS bogus)"
tr -s ' \n' ' ' < "$WORK/bogus.log" | grep -o "hvg has no component 'bogus'; its components are: ompl"
sed -e 's/COMPONENTS ompl)/OPTIONAL_COMPONENTS bogus)\nif(hvg_bogus_FOUND OR NOT TARGET hvg::hvg)\n  message(FATAL_ERROR "bogus found")\nendif()/' \
    -e 's/hvg::ompl)/hvg::hvg)/' "$EXAMPLES/find_package/CMakeLists.txt" > "$WORK/bogus/CMakeLists.txt"
cmake -S "$WORK/bogus" -B "$WORK/bogus/build-optional" "${configure_args[@]}" \
      -DCMAKE_PREFIX_PATH="$PREFIX" > "$WORK/bogus-optional.log" 2>&1 ||
  { cat "$WORK/bogus-optional.log"; exit 1; }
echo "OPTIONAL_COMPONENTS bogus: hvg found, hvg_bogus_FOUND false"

step "find_package(hvg 1.0) is refused (SameMajorVersion)"
mkdir -p "$WORK/version"
sed 's/find_package(hvg 0.1/find_package(hvg 1.0/' "$EXAMPLES/find_package/CMakeLists.txt" \
    > "$WORK/version/CMakeLists.txt"
cp "$EXAMPLES/ompl_rrtconnect.cpp" "$WORK/version/main.cpp"
refused version "hvg 0.1 for find_package(hvg 1.0)"
grep -o 'hvgConfig.cmake, version: 0.1.0' "$WORK/version.log" | head -1

step "pkg-config (engine only)"
mkdir -p "$WORK/pkg-config"
cp "$EXAMPLES/engine.cpp" "$WORK/pkg-config/main.cpp"
(cd "$WORK/pkg-config" &&
   PREFIX=$PREFIX CXX=$CXX bash -eux "$EXAMPLES/pkg-config/build.sh" > build.log 2>&1 ||
   { cat build.log; exit 1; }
 grep -F -- '-o app' build.log && ./app "$MAP")

step "hvg.pc leaves the standard to the consumer: C++20 stays C++20, C++14 is refused"
cflags=$(PKG_CONFIG_PATH="$PREFIX/lib/pkgconfig" pkg-config --cflags hvg)
case " $cflags " in *" -std="*) echo "hvg.pc sets the standard: $cflags"; exit 1 ;; esac
mkdir -p "$WORK/standard"
printf '%s\n' '#include "hvg/engine/hvg.h"' 'static_assert(__cplusplus >= 202002L, "downgraded");' \
  'int main() { return hvg::HvgOptions().threads > 1024 ? 1 : 0; }' > "$WORK/standard/cxx20.cpp"
# shellcheck disable=SC2086  # pkg-config's words are separate arguments
"$CXX" -std=c++20 -fsyntax-only $cflags "$WORK/standard/cxx20.cpp"
printf '%s\n' '#include "hvg/geometry/point.h"' 'int main() { return 0; }' > "$WORK/standard/cxx14.cpp"
# shellcheck disable=SC2086
if "$CXX" -std=c++14 -fsyntax-only $cflags "$WORK/standard/cxx14.cpp" > "$WORK/standard/cxx14.log" 2>&1; then
  echo "a C++14 build of hvg's headers was not refused"
  exit 1
fi
grep -F "hvg needs C++17 or later" "$WORK/standard/cxx14.log"
echo "Cflags: $cflags; C++20 kept (__cplusplus >= 202002L)"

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

step "cpack -G DEB: the package, its dependencies and files"
DEB_WORK=$WORK/deb
(cd "$BUILD" && cpack -G DEB -B "$DEB_WORK" > "$WORK/cpack.log" 2>&1) || { cat "$WORK/cpack.log"; exit 1; }
DEB=$(find "$DEB_WORK" -maxdepth 1 -name 'hvg_*.deb' | head -1)
test -n "$DEB" || { cat "$WORK/cpack.log"; echo "cpack wrote no hvg_*.deb"; exit 1; }
dpkg-deb -I "$DEB" > "$WORK/deb-info.txt"
dpkg-deb -c "$DEB" > "$WORK/deb-files.txt"
field() { sed -n "s/^ $1: //p" "$WORK/deb-info.txt"; }
test "$(field Package)" = hvg || { cat "$WORK/deb-info.txt"; echo "Package is not hvg"; exit 1; }
test "$(field Version)" = "$(sed -n 's/^Version: //p' "$PC")" || { echo "Version differs from hvg.pc"; exit 1; }
# Run-time libraries from dpkg-shlibdeps, the build packages a program linking hvg needs, and
# OMPL's for hvg::ompl.
for dep in libc6 libstdc++6 libpng16-16 libyaml-cpp0.7 libgmp10 libmpfr6 libcairo2 libcgal-dev \
           libgmp-dev libmpfr-dev libboost-dev libpng-dev libyaml-cpp-dev; do
  field Depends | tr ',' '\n' | grep -q "^ *$dep\( \|$\)" ||
    { cat "$WORK/deb-info.txt"; echo "Depends lacks $dep"; exit 1; }
done
for dep in libompl-dev libeigen3-dev libboost-filesystem-dev; do
  field Recommends | tr ',' '\n' | grep -q "^ *$dep\( \|$\)" ||
    { cat "$WORK/deb-info.txt"; echo "Recommends lacks $dep"; exit 1; }
done
for f in ./usr/bin/hvg ./usr/share/man/man1/hvg.1.gz ./usr/share/doc/hvg/LICENSE ./usr/share/doc/hvg/NOTICE \
         ./usr/share/hvg/floorplan.yaml ./usr/share/hvg/Berlin_0_256.map \
         ./usr/include/hvg/engine/hvg.h ./usr/include/hvg_ompl/GridHVG.h ./usr/lib/libhvg.a \
         ./usr/lib/cmake/hvg/hvgConfig.cmake ./usr/lib/pkgconfig/hvg.pc; do
  grep -q " $f\$" "$WORK/deb-files.txt" || { echo "the .deb lacks $f"; exit 1; }
done
if grep -q -E ' \./usr/(local|bin/.*_test|share/doc/hvg/history)' "$WORK/deb-files.txt"; then
  echo "the .deb holds files it should not"
  exit 1
fi
dpkg-deb -x "$DEB" "$DEB_WORK/root"
"$DEB_WORK/root/usr/bin/hvg" demo --help | grep -F "$DEB_WORK/root/usr/share/hvg/Berlin_0_256.map"
echo "$(basename "$DEB"): $(field Depends | cut -c1-80)..."

step "all routes passed"
