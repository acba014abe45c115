#!/usr/bin/env bash
# `cmake --install` into an empty prefix, then what a user of that tree does: the tool answers
# --version, finds its scenarios relative to itself, refuses to trace without a checkout, holds no path
# of the source tree; and a project outside the tree builds against find_package(fovx) and runs.
set -euo pipefail
build=$1 source=$2 work=$3 build_type=${4:-Release}
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix
fail() { echo "FAILED: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }
for file in bin/fovx include/fovx/map/occupancy_map.hpp lib/cmake/fovx/fovxConfig.cmake share/fovx/scenarios/meadow.json; do
  [[ -e $prefix/$file ]] || fail "the install has no $file"
done
[[ ! -e $prefix/include/fovx/cli ]] || fail "the CLI's headers were installed"

version=$("$prefix/bin/fovx" --version)
[[ $version =~ ^fovx\ [0-9]+\.[0-9]+\.[0-9]+$ ]] || fail "fovx --version printed '$version'"
# Only an optimised build can keep that promise: a Debug build's debug information and UBSan's
# diagnostics name every source file by its path.
if [ "$build_type" = Release ]; then
  ! grep -q -a -F "$source" "$prefix/bin/fovx" || fail "bin/fovx holds the source path $source"
fi

# Scenarios by name come from share/fovx beside the binary: this one exists only there.
cp "$prefix/share/fovx/scenarios/calib-target-short.json" "$prefix/share/fovx/scenarios/only-installed.json"
"$prefix/bin/fovx" simulate only-installed --scans 1 -o "$work/dataset" > "$work/simulate.log" 2>&1 ||
  { cat "$work/simulate.log"; fail "the installed fovx cannot simulate a scenario by name"; }

set +e
"$prefix/bin/fovx" trace > "$work/trace.log" 2>&1
status=$?
set -e
[[ $status -eq 2 ]] && grep -q "give --root DIR" "$work/trace.log" || { cat "$work/trace.log"; fail "trace without a checkout: status $status"; }

# The consumer's own folders named like ours: a header of every installed name that stops the build.
# An fovx header that included another without its fovx/ prefix would find one of these first.
(cd "$prefix/include/fovx" && find . -name '*.hpp') | while read -r header; do
  mkdir -p "$work/shadow/$(dirname "$header")"
  echo "#error \"an fovx header included the consumer's ${header#./}\"" > "$work/shadow/$header"
done
cmake -S "$source/tests/install/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  -DSHADOW_DIR="$work/shadow" \
  > "$work/consumer.log" 2>&1 || { cat "$work/consumer.log"; fail "configuring the consumer"; }
cmake --build "$work/consumer" >> "$work/consumer.log" 2>&1 || { cat "$work/consumer.log"; fail "building the consumer"; }
"$work/consumer/consumer"
