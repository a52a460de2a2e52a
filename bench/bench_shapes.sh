#!/bin/sh
# Generate and cluster 2500 grains at D3 = 0.12 with the default ODEC parameters, and print
# the wall time (target < 2 s on one core), circles per grain, area coverage and
# Hausdorff distance / r0. Usage: bench/bench_shapes.sh [BUILD_DIR]   (default ./build)
# It only runs `cmake --build BUILD_DIR --target fourier_gen` on an existing build dir.
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -eu
BUILD=${1:-build}
cmake --build "$BUILD" --target fourier_gen -j2 >/dev/null
EXE="$BUILD/fourier_gen/fourier_gen"
echo "== timing: generate + cluster only (quality off), 2500 grains, one process =="
start=$(date +%s.%N)
"$EXE" cluster --d3 0.12 --count 2500 --seed 1 --no-quality
end=$(date +%s.%N)
echo "wall_s_including_process_start $(echo "$end - $start" | bc)"
echo "== quality of the same 2500 clusters (not part of the timing) =="
"$EXE" cluster --d3 0.12 --count 2500 --seed 1
