#!/usr/bin/env bash
# Configures and builds FourierDEM into ./build (Release), using every core
# (cmake output in build.cmake.log).
# Usage: scripts/build.sh
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
[[ $# -eq 0 ]] || { echo "build.sh: unknown argument '$1' (it takes none; --help)" >&2; exit 2; }
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.cmake.log 2>&1 || { cat build.cmake.log; exit 1; }
cmake --build build -j"$(nproc)"
