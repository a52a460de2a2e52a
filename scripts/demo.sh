#!/usr/bin/env bash
# The main job on a small default case: a 200-grain D3 = 0.12 Fourier–Voronoi packing,
# consolidated to 1 MPa (mu = 0) and sheared to eps_a = 0.05 (mu = 0.5) on 2 MPI ranks.
# Usage: scripts/demo.sh [OUT_DIR]   (default: out/demo)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-out/demo}
BIN=build
mkdir -p "$OUT"
rm -rf "$OUT/packing"
"$BIN/fourier_gen/fourier_gen" pack --n 200 --d3 0.12 --seed 1 --out "$OUT/packing"
"$BIN/fourier_gen/fourier_gen" check "$OUT/packing"
MPIRUN=(mpirun -np 2)
[[ $(id -u) -eq 0 ]] && MPIRUN+=(--allow-run-as-root)
"${MPIRUN[@]}" "$BIN/liggghts_plugin/liggghts_fdem" -in input_scripts/in.biaxial \
  -var packing "$OUT/packing" -var out "$OUT/run" -var target_strain 0.05 \
  -log "$OUT/run.log" -screen none
echo "shear curve: $OUT/run/shear.csv"
