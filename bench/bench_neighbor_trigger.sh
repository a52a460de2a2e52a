#!/usr/bin/env bash
# Neighbour-list rebuilds during shear with LAMMPS's own trigger (an atom has moved half
# the skin) against fix fdem/neighbor_trigger's (an atom's non-affine motion only), from
# one consolidated D3 = 0.12 sample of N_GRAINS grains: STEPS shear steps of the study's
# styles (bench/in.bench_plugin) per run, on 1 rank, the two settings interleaved within
# each of REPEAT rounds (default 3). Prints per setting the rebuilds and the median
# steps/s, and the affine trigger's rebuilds and speed as ratios against LAMMPS's.
# Usage: bench/bench_neighbor_trigger.sh [BUILD_DIR] [N_GRAINS] [STEPS]
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build} NGRAINS=${2:-2000} STEPS=${3:-5000} REPEAT=${REPEAT:-3}
source bench/consolidated_bench_state.bash
echo "$NGRAINS grains (D3 = 0.12), $STEPS shear steps per run, median of $REPEAT rounds"

# shear TRIGGER ROUND: one shear run; prints "steps/s rebuilds".
shear() {
  local log=$WORK/$1.$2.log
  "${MPI[@]}" "$DRIVER" -in bench/in.bench_plugin -var resume "$WORK/consolidated.restart" \
    -var out "$WORK" -var dt "$DT" -var stage shear -var styles 1 -var steps "$STEPS" \
    -var neighbor_trigger "$1" -log "$log" -screen none > /dev/null
  awk '/^Loop time/ {rate = $9 / $4} /Neighbor list builds/ {builds = $5}
       END {if (!rate) exit 1; print rate, builds}' "$log" ||
    { echo "bench_neighbor_trigger.sh: run $1 failed (see $log)" >&2; exit 1; }
}
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : 0.5 * (a[NR / 2] + a[NR / 2 + 1])}'; }

for k in $(seq "$REPEAT"); do
  for t in lammps affine; do shear "$t" "$k" >> "$WORK/$t.txt"; done
done
for t in lammps affine; do
  printf '%-7s rebuilds %s, steps/s %s\n' "$t" "$(cut -d' ' -f2 "$WORK/$t.txt" | median)" \
    "$(cut -d' ' -f1 "$WORK/$t.txt" | median)"
done
paste -d' ' "$WORK/lammps.txt" "$WORK/affine.txt" |
  awk '{print $3 / $1, $4 / $2}' > "$WORK/ratios.txt"
echo "affine / lammps: steps/s $(cut -d' ' -f1 "$WORK/ratios.txt" | median)," \
  "rebuilds $(cut -d' ' -f2 "$WORK/ratios.txt" | median) (medians of the rounds' ratios)"
