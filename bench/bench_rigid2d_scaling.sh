#!/usr/bin/env bash
# What fix fdem/rigid2d's whole-table design costs per rank as the sample and the rank
# count grow (docs/fix_fdem_rigid2d.md, "Scaling of the whole body table"): for each
# N_GRAINS of D3 = 0.12 (seed 1) and each rank count, the insertion and STEPS
# consolidation steps (bench/in.bench_memory). Prints per case the largest rank's peak
# resident memory (GNU time's %M, when /usr/bin/time is there: package `time`), LAMMPS's
# own estimate per rank ("Memory usage per processor", the fixes' memory_usage()
# included), the bytes each rank
# receives per step in the force all-gather (3 doubles per body from each other rank),
# the body table's bytes per rank, and the loop's steps/s. Rank counts above the cores
# run oversubscribed: their memory and bytes hold, their speed does not.
# Usage: bench/bench_rigid2d_scaling.sh [BUILD_DIR] ["N_GRAINS ..."] ["RANKS ..."] [STEPS]
#   (defaults: build, "2000 8000", "1 2 4 8", 200)
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build} SIZES=${2:-2000 8000} RANKS=${3:-1 2 4 8} STEPS=${4:-200}
DRIVER=$BUILD/liggghts_plugin/liggghts_fdem
WORK=$(mktemp -d /tmp/fdem_rigid2d_scaling.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
MPI=(mpirun --oversubscribe)
[[ $(id -u) -eq 0 ]] && MPI+=(--allow-run-as-root)
printf '%7s %8s %6s %12s %13s %14s %13s %8s\n' grains spheres ranks "peak RSS MB" "LAMMPS MB" "gather B/step" \
  "body table B" "steps/s"
for n in $SIZES; do
  "$BUILD/fourier_gen/fourier_gen" pack --n "$n" --d3 0.12 --seed 1 --out "$WORK/p$n" > /dev/null
  spheres=$(($(wc -l < "$WORK/p$n/circles.csv") - 1))
  for p in $RANKS; do
    log=$WORK/n$n.p$p.log
    rss=$WORK/rss.$n.$p TIME=()
    [[ -x /usr/bin/time ]] && TIME=(/usr/bin/time -a -o "$rss" -f %M)
    "${MPI[@]}" -np "$p" "${TIME[@]}" "$DRIVER" -in bench/in.bench_memory -var packing "$WORK/p$n" -var out "$WORK/o$n.$p" \
      -var steps "$STEPS" -log "$log" -screen none > /dev/null ||
      { echo "bench_rigid2d_scaling.sh: $n grains on $p ranks failed:" >&2; tail -5 "$log" >&2; exit 1; }
    peak=$([[ -s $rss ]] && sort -n "$rss" | tail -1 | awk '{printf "%.1f", $1 / 1024}' || echo "—")
    est=$(awk '/^Memory usage per processor/ {m = $(NF - 1)} END {printf "%.1f", m}' "$log")
    rate=$(awk '/^Loop time/ && $9 > 0 {r = $9 / $4} END {printf "%.0f", r}' "$log")
    # Each rank sends its 3 sums per body and receives every other rank's (MPI_Allgather
    # in FixFdemRigid2d::sum_forces); the table is a PlanarBody record per body (112 bytes,
    # sizeof in core/planar_rigid_body.h) plus 3 doubles per rank for the gathered sums
    # (FixFdemRigid2d::memory_usage).
    printf '%7d %8d %6d %12s %13s %14d %13d %8s\n' "$n" "$spheres" "$p" "$peak" "$est" $((24 * n * (p - 1))) \
      $(((112 + 24 * (1 + p)) * n)) "$rate"
  done
done
