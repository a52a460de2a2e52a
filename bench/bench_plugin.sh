#!/usr/bin/env bash
# Benchmark of the LIGGGHTS plugin: consolidation and shear of a D3 = 0.12 packing
# (default 2000 grains) for a fixed number of steps on 1 and 2 ranks. Prints steps/s,
# sphere-steps/s, and the share of the step time spent in the pair style (LIGGGHTS's
# "Pair time"), in the project's styles (time with them minus the time of the same steps
# with only pair style + fix multisphere) and in the rest (fix multisphere, comm, neigh).
# Usage: bench/bench_plugin.sh [BUILD_DIR] [N_GRAINS] [STEPS]   (run from anywhere;
# FOURIER_GEN=path overrides the generator; KEEP=1 keeps the work directory). Every case
# starts from the same sample consolidated to 1 MPa (bench/in.bench_prepare).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
NGRAINS=${2:-2000}
STEPS=${3:-2000}
DRIVER="$BUILD/liggghts_plugin/liggghts_fdem"
GEN=${FOURIER_GEN:-$BUILD/fourier_gen/fourier_gen}
WORK=$(mktemp -d /tmp/fdem_bench.XXXXXX)
[[ ${KEEP:-0} -eq 1 ]] || trap 'rm -rf "$WORK"' EXIT
MPI=(mpirun --oversubscribe)
[[ $(id -u) -eq 0 ]] && MPI+=(--allow-run-as-root)

"$GEN" pack --n "$NGRAINS" --d3 0.12 --seed 1 --out "$WORK/packing" > /dev/null
"${MPI[@]}" -np 2 "$DRIVER" -in bench/in.bench_prepare -var packing "$WORK/packing" \
  -var out "$WORK" -log "$WORK/prepare.log" -screen none > /dev/null
DT=$(grep -m1 '^BENCH dt' "$WORK/prepare.log" | awk '{print $3}')
NSPHERES=$(($(wc -l < "$WORK/packing/circles.csv") - 1))
echo "packing: $NGRAINS grains, $NSPHERES spheres; dt = $DT s; $STEPS steps per case"

loop_time() { grep 'Loop time' "$1" | tail -1 | awk '{print $4}'; }
pair_share() { grep 'Pair  time' "$1" | tail -1 | sed 's/.*(\(.*\))/\1/'; }
builds() { grep 'Neighbor list builds' "$1" | tail -1 | awk '{print $5}'; }
run_case() {  # np mode -> log path
  local log="$WORK/np$1_mode$2.log"
  "${MPI[@]}" -np "$1" "$DRIVER" -in bench/in.bench_plugin -var resume "$WORK/consolidated.restart" \
    -var out "$WORK" -var dt "$DT" -var mode "$2" -var steps "$STEPS" -log "$log" -screen none \
    > /dev/null
  echo "$log"
}
printf '%-14s %4s %10s %16s %8s %16s %8s %12s\n' stage ranks steps/s sphere-steps/s pair% project-styles%* other% neigh-builds
for np in 1 2; do
  baselog=$(run_case "$np" 0)
  base=$(loop_time "$baselog")
  echo "baseline (pair + fix multisphere only, fixed box), $np rank(s): $(awk -v s="$STEPS" -v t="$base" 'BEGIN{printf "%.0f", s/t}') steps/s, $(builds "$baselog") neighbour builds" 
  for mode in 1 2; do
    log=$(run_case "$np" "$mode")
    t=$(loop_time "$log")
    pair=$(pair_share "$log")
    stage=$([[ $mode -eq 1 ]] && echo consolidation || echo shear)
    awk -v s="$STEPS" -v n="$NSPHERES" -v t="$t" -v b="$base" -v p="$pair" -v st="$stage" -v np="$np" -v nb="$(builds "$log")" \
      'BEGIN { proj = 100 * (t - b) / t; if (proj < 0) proj = 0;
               printf "%-14s %4d %10.0f %16.3g %8.1f %16.1f %8.1f %12d\n", st, np, s / t, s * n / t, p, proj, 100 - p - proj, nb }'
  done
done
echo "* project-styles% = (time with the project's styles − baseline time) / time: it includes"
echo "  the extra neighbour-list builds and communication that a deforming box causes."
