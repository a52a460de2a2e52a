#!/usr/bin/env bash
# Benchmark of the LIGGGHTS plugin: consolidation and shear of a D3 = 0.12 packing
# (default 2000 grains) for a fixed number of steps on 1 and 2 ranks. Prints steps/s,
# sphere-steps/s, and the share of the step time spent in the pair style (LIGGGHTS's
# "Pair time"), in the project's styles (time with them minus the time of the same steps
# with only pair style + fix multisphere) and in the rest (fix multisphere, comm, neigh).
# Usage: bench/bench_plugin.sh [BUILD_DIR] [N_GRAINS] [STEPS]   (run from anywhere;
# FOURIER_GEN=path overrides the generator, PREPARE_STEPS the consolidation steps before)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
NGRAINS=${2:-2000}
STEPS=${3:-2000}
PREPARE=${PREPARE_STEPS:-20000}
DRIVER="$BUILD/liggghts_plugin/liggghts_fdem"
GEN=${FOURIER_GEN:-$BUILD/fourier_gen/fourier_gen}
WORK=$(mktemp -d /tmp/fdem_bench.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
MPI=(mpirun --oversubscribe)
[[ $(id -u) -eq 0 ]] && MPI+=(--allow-run-as-root)

"$GEN" pack --n "$NGRAINS" --d3 0.12 --seed 1 --out "$WORK/packing" > /dev/null
"${MPI[@]}" -np 2 "$DRIVER" -in bench/in.bench_prepare -var packing "$WORK/packing" \
  -var out "$WORK" -var prepare_steps "$PREPARE" -log "$WORK/prepare.log" -screen none
DT=$(grep -m1 '^BENCH dt' "$WORK/prepare.log" | awk '{print $3}')
NSPHERES=$(($(wc -l < "$WORK/packing/circles.csv") - 1))
echo "packing: $NGRAINS grains, $NSPHERES spheres; dt = $DT s; $STEPS steps per case"

loop_time() { grep 'Loop time' "$1" | tail -1 | awk '{print $4}'; }
pair_share() { grep 'Pair  time' "$1" | tail -1 | sed 's/.*(\(.*\))/\1/'; }
run_case() {  # np mode -> log path
  local log="$WORK/np$1_mode$2.log"
  "${MPI[@]}" -np "$1" "$DRIVER" -in bench/in.bench_plugin -var resume "$WORK/bench.restart" \
    -var out "$WORK" -var dt "$DT" -var mode "$2" -var steps "$STEPS" -log "$log" -screen none \
    > /dev/null
  echo "$log"
}
printf '%-14s %4s %10s %16s %8s %14s %8s\n' stage ranks steps/s sphere-steps/s pair% project-styles% other%
for np in 1 2; do
  base=$(loop_time "$(run_case "$np" 0)")
  for mode in 1 2; do
    log=$(run_case "$np" "$mode")
    t=$(loop_time "$log")
    pair=$(pair_share "$log")
    stage=$([[ $mode -eq 1 ]] && echo consolidation || echo shear)
    awk -v s="$STEPS" -v n="$NSPHERES" -v t="$t" -v b="$base" -v p="$pair" -v st="$stage" -v np="$np" \
      'BEGIN { proj = 100 * (t - b) / t; if (proj < 0) proj = 0;
               printf "%-14s %4d %10.0f %16.3g %8.1f %14.1f %8.1f\n", st, np, s / t, s * n / t, p, proj, 100 - p - proj }'
  done
done
