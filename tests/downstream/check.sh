#!/usr/bin/env bash
# Installs a build of discoverage into a temporary prefix, then builds this folder's main.cpp
# against that prefix twice and runs it: as a CMake project (find_package(discoverage CONFIG))
# and with the compiler and pkg-config alone (discoverage.pc).
# Usage: check.sh BUILD_DIR CONFIG LIBDIR CXX GENERATOR MAP
#   CONFIG: build type of BUILD_DIR; LIBDIR: its CMAKE_INSTALL_LIBDIR (relative);
#   GENERATOR: CMake generator for the downstream build (empty: Ninja when present);
#   MAP: map file given to the program.
set -euo pipefail
if [ $# -ne 6 ]; then
  sed -n 's/^# Usage: //p' "$0" >&2
  exit 2
fi
build_dir=$1 config=$2 libdir=$3 cxx=$4 generator=$5 map=$6
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

echo "== cmake --install $build_dir --prefix $prefix"
config_args=()
if [ -n "$config" ]; then config_args=(--config "$config"); fi
cmake --install "$build_dir" "${config_args[@]}" --prefix "$prefix" >"$tmp/install.log" \
  || { cat "$tmp/install.log"; exit 1; }

echo "== CMake project: find_package(discoverage CONFIG)"
if [ -z "$generator" ] && command -v ninja >/dev/null; then generator=Ninja; fi
gen_args=()
if [ -n "$generator" ]; then gen_args=(-G "$generator"); fi
cmake -S "$here" -B "$tmp/build" "${gen_args[@]}" -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_BUILD_TYPE="$config" -DCMAKE_PREFIX_PATH="$prefix"
found=$(sed -n 's/^discoverage_DIR:PATH=//p' "$tmp/build/CMakeCache.txt")
if [ "$found" != "$prefix/$libdir/cmake/discoverage" ]; then
  echo "found discoverage in '$found', not in the prefix" >&2
  exit 1
fi
cmake --build "$tmp/build" "${config_args[@]}"
"$tmp/build/downstream" "$map"

echo "== pkg-config --cflags --libs discoverage"
flags=$(PKG_CONFIG_PATH="$prefix/$libdir/pkgconfig" pkg-config --cflags --libs discoverage)
echo "$flags"
# shellcheck disable=SC2086  # the flags are words
"$cxx" -std=c++20 -o "$tmp/downstream_pc" "$here/main.cpp" $flags
"$tmp/downstream_pc" "$map"
echo "downstream_package: OK"
