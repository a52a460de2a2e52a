#!/usr/bin/env bash
# The protocol of the contact-kinematics check (docs/verification.md): 400-grain
# Fourier–Voronoi packings, kn = 4e8, kt/kn = 0.75, mu 0 then 0.5, 1 MPa, 1 /s, sheared
# to eps_a = 0.15 on 1 rank, with one or more solver binaries (label=path), so that a
# change of the physics is measured on the same packings. Prints, per case and solver,
# peak q/p, mean q/p over eps_a 0.075-0.15, max contraction and final eps_v
# (fdem_metrics), and writes them to OUT/metrics.csv. Resumable: finished runs are kept.
#
# Usage: bench/kinematics_symptom.sh [--out DIR] [--jobs N] [--cases "0.12:1 0.12:2 0:1"] \
#       [--target EPS] label=/path/to/liggghts_fdem ...
# Default solver: current=build/liggghts_plugin/liggghts_fdem.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
OUT=$ROOT/out/kinematics
JOBS=2
CASES="0.12:1 0.12:2 0.12:3 0:1 0:2 0:3"
TARGET=0.15
N=400
SOLVERS=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --out) OUT=$2; shift 2 ;;
    --jobs) JOBS=$2; shift 2 ;;
    --cases) CASES=$2; shift 2 ;;
    --target) TARGET=$2; shift 2 ;;
    --n) N=$2; shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;;
    *=*) SOLVERS+=("$1"); shift ;;
    *) echo "kinematics_symptom.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[[ ${#SOLVERS[@]} -eq 0 ]] && SOLVERS=("current=$ROOT/build/liggghts_plugin/liggghts_fdem")
GEN=$ROOT/build/fourier_gen/fourier_gen
METRICS=$ROOT/build/postproc/fdem_metrics
mkdir -p "$OUT"

run_one() {  # label solver d3 seed
  local label=$1 solver=$2 d3=$3 seed=$4
  local pk=$OUT/packings/n${N}_d3_${d3}_seed${seed} dir=$OUT/$label/n${N}_d3_${d3}_seed${seed}
  [[ -f $dir/DONE ]] && return 0
  if [[ ! -f $pk/packing.json ]]; then
    mkdir -p "$OUT/packings"
    "$GEN" pack --n "$N" --d3 "$d3" --seed "$seed" --out "$pk" --force > /dev/null
  fi
  rm -rf "$dir"; mkdir -p "$dir"
  local t0=$SECONDS
  (cd "$ROOT" && "$solver" -in input_scripts/in.biaxial -var packing "$pk" -var out "$dir/run" \
      -var target_strain "$TARGET" -var strain_rate 1 -var restart_every 100000000 \
      -log "$dir/log" -screen none) || { echo "FAILED $label d3=$d3 seed=$seed (see $dir/log)"; return 0; }
  echo $((SECONDS - t0)) > "$dir/wall_s"
  touch "$dir/DONE"
  echo "done $label d3=$d3 seed=$seed in $((SECONDS - t0)) s"
}
export -f run_one; export OUT N TARGET GEN ROOT

for s in "${SOLVERS[@]}"; do
  for c in $CASES; do echo "${s%%=*} ${s#*=} ${c%%:*} ${c##*:}"; done
done | xargs -P "$JOBS" -L 1 bash -c 'run_one "$@"' _

TMP=$OUT/metrics.csv.tmp
first=1
for s in "${SOLVERS[@]}"; do
  label=${s%%=*}
  for c in $CASES; do
    d3=${c%%:*} seed=${c##*:}
    dir=$OUT/$label/n${N}_d3_${d3}_seed${seed}
    [[ -f $dir/DONE ]] || continue
    if [[ $first == 1 ]]; then
      echo "solver,d3,seed,wall_s,$("$METRICS" --residual-fraction 0.5 "$dir/run/shear.csv" | head -1)" > "$TMP"
      first=0
    fi
    echo "$label,$d3,$seed,$(cat "$dir/wall_s"),$("$METRICS" --residual-fraction 0.5 --no-header "$dir/run/shear.csv")" >> "$TMP"
  done
done
[[ $first == 0 ]] && mv "$TMP" "$OUT/metrics.csv" && column -s, -t < "$OUT/metrics.csv" | cut -c1-220
