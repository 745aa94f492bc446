#!/bin/sh
# Install midair from the build tree into a scratch prefix, build the consumer project
# against it with find_package(midair CONFIG), and run it.
set -eu
build=$1; src=$2; work=$3
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$src" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer"
