#!/usr/bin/env bash
# Configures and builds rh1bench into build/ (or $RH1_BUILD_DIR).
# Usage: scripts/build.sh [cmake --build arguments, e.g. --target rh1bench]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${RH1_BUILD_DIR:-build}
jobs=${RH1_JOBS:-$(nproc)}
# one build at a time on this tree: concurrent builds fight over the two cores
exec 9>/tmp/rh1bench-build.lock
flock 9
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build_dir" -j "$jobs" "$@"
