#!/usr/bin/env bash
# Two 1-rank cases at once, as input_scripts/run_study.sh --jobs 2 --ranks 1 runs them:
# with OpenMPI's default binding (rank 0 of every mpirun on core 0) and with
# --bind-to none, against one case alone. Each run is STEPS shear steps of the same
# consolidated D3 = 0.12 sample with the study's styles (bench/in.bench_plugin). Prints
# each setting's steps/s per case and the pair's throughput over the lone case's (2.0 =
# the second core fully used), medians over REPEAT rounds (default 3), the settings
# interleaved within a round.
# Usage: bench/bench_job_binding.sh [BUILD_DIR] [N_GRAINS] [STEPS]
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build} NGRAINS=${2:-2000} STEPS=${3:-2000} REPEAT=${REPEAT:-3}
source bench/consolidated_bench_state.bash
echo "$NGRAINS grains (D3 = 0.12), $STEPS shear steps per case, median of $REPEAT rounds, $(nproc) cores"

# shear TAG [mpirun options]: one 1-rank shear run in the background; its log is TAG.log.
shear() {
  local tag=$1; shift
  "${MPI[@]}" "$@" "$DRIVER" -in bench/in.bench_plugin -var resume "$WORK/consolidated.restart" \
    -var out "$WORK" -var dt "$DT" -var stage shear -var styles 1 -var steps "$STEPS" \
    -log "$WORK/$tag.log" -screen none > /dev/null &
}
# rate TAG: steps/s of run TAG; a run that wrote no loop time failed, and stops the bench.
rate() {
  grep 'Loop time' "$WORK/$1.log" 2>/dev/null | tail -1 | awk '{print $9 / $4} END {exit NR == 0}' ||
    { echo "bench_job_binding.sh: run $1 failed (no loop time in $WORK/$1.log)" >&2; exit 1; }
}
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : 0.5 * (a[NR / 2] + a[NR / 2 + 1])}'; }

for k in $(seq "$REPEAT"); do
  shear alone; wait
  rate alone >> "$WORK/alone.txt"
  for s in bound free; do
    opts=(); [[ $s == free ]] && opts=(--bind-to none)
    shear ${s}_a "${opts[@]}"; shear ${s}_b "${opts[@]}"; wait
    a=$(rate ${s}_a); b=$(rate ${s}_b)
    echo "$a $b" >> "$WORK/$s.txt"
  done
done

alone=$(median < "$WORK/alone.txt")
printf '%-38s %10s %12s\n' setting "steps/s" "throughput"
printf '%-38s %10.1f %12.2f\n' "one case alone" "$alone" 1
for s in bound free; do
  per=$(awk '{print ($1 + $2) / 2}' "$WORK/$s.txt" | median)
  label=$([[ $s == bound ]] && echo "two at once, OpenMPI's binding" || echo "two at once, --bind-to none")
  printf '%-38s %10.1f %12.2f\n' "$label" "$per" "$(awk -v p="$per" -v a="$alone" 'BEGIN {print 2 * p / a}')"
done
