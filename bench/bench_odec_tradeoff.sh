#!/bin/sh
# Speed vs accuracy of the grain model: ODEC circles per grain against the area deficit
# and Hausdorff distance of the cluster, for a sweep of d_min (the main accuracy knob) at
# several D3. Fewer circles = fewer sphere-steps in LIGGGHTS (cost is ~ linear in the
# sphere count), so this table is what to read before choosing a coarser or finer model.
# Usage: bench/bench_odec_tradeoff.sh [BUILD_DIR] [COUNT]   (defaults ./build, 400 grains)
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -eu
BUILD=${1:-build}
COUNT=${2:-400}
EXE="$BUILD/fourier_gen/fourier_gen"
printf "%-6s %-7s %-9s %-9s %-12s %-12s %-12s\n" D3 d_min circles max_circ deficit_mean deficit_max hausdorff_r0
for d3 in 0.06 0.12 0.18; do
  for dmin in 0.005 0.01 0.015 0.02 0.03 0.05; do
    "$EXE" cluster --d3 "$d3" --count "$COUNT" --seed 1 --d-min "$dmin" | awk -v d3="$d3" -v dmin="$dmin" '
      $1 == "circles"   { c = $3; cm = $5 }
      $1 == "coverage"  { dm = 1 - $3; dx = 1 - $5 }
      $1 == "hausdorff_r0" { h = $3 }
      END { printf "%-6s %-7s %-9s %-9s %-12.4f %-12.4f %-12.4f\n", d3, dmin, c, cm, dm, dx, h }'
  done
done
