#!/usr/bin/env bash
# FourierDEM against YADE from one and the same state (bench/peers/yade/README.md).
# For each case D3:SEED: fourier_gen packs N grains; liggghts_fdem consolidates them and
# shears to --target (in.biaxial, 1 rank, 1 /s); a grains dump at the consolidated step is
# restated into a packing folder; then, from that state,
#   steps: the N_sub grains nearest the centre (each --subsets value, and all N) in both
#          codes for --steps steps of prescribed deformation (y at -1 /s, x fixed, no
#          dashpots), every contact and sphere compared (compare_steps.py);
#   shear: YADE shears the restated state as in.biaxial did (same_state_shear.py), and
#          same_state_table.py puts the curves side by side.
# Resumable: a stage whose output exists is skipped. Needs `yade` (Debian package).
#
# Usage: bench/peers/yade/cross_check.sh [--out DIR] [--cases "0.12:1 0.12:2"] [--n 400]
#       [--target 0.15] [--steps 1000] [--subsets "5 50"] [--mass packing|circles] [--no-steps]
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../../.." && pwd)
OUT=$ROOT/out/yade_cross_check
CASES="0.12:1 0.12:2 0.12:3 0.12:4"
N=400
TARGET=0.15
STEPS=1000
SUBSETS="5 50"
MASS=packing
DO_STEPS=1
while [[ $# -gt 0 ]]; do
  case $1 in
    --out) OUT=$2; shift 2 ;;
    --cases) CASES=$2; shift 2 ;;
    --n) N=$2; shift 2 ;;
    --target) TARGET=$2; shift 2 ;;
    --steps) STEPS=$2; shift 2 ;;
    --subsets) SUBSETS=$2; shift 2 ;;
    --mass) MASS=$2; shift 2 ;;
    --no-steps) DO_STEPS=0; shift ;;
    -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;;
    *) echo "cross_check.sh: unknown argument '$1' (--help lists them)" >&2; exit 2 ;;
  esac
done
command -v yade >/dev/null || { echo "cross_check.sh: yade is not installed (apt-get install --no-install-recommends yade)" >&2; exit 2; }
GEN=$ROOT/build/fourier_gen/fourier_gen
SOLVER=$ROOT/build/liggghts_plugin/liggghts_fdem
for b in "$GEN" "$SOLVER"; do [[ -x $b ]] || { echo "cross_check.sh: $b is not built (scripts/build.sh)" >&2; exit 2; }; done
MPI=(mpirun -np 1)
[[ $(id -u) -eq 0 ]] && MPI=(mpirun --allow-run-as-root -np 1)
mkdir -p "$OUT"

solver() {  # log input -var pairs...
  local log=$1 input=$2; shift 2
  "${MPI[@]}" "$SOLVER" -in "$input" -var scripts "$ROOT/input_scripts" "$@" -log "$log" -screen none >/dev/null 2>&1 ||
    { echo "cross_check.sh: liggghts_fdem failed, see $log" >&2; grep -m1 ERROR "$log" >&2 || true; return 1; }
}

# The states after steps k and k + 1 for every k that in.prescribed_steps dumps (1-9, 10-90, ...).
yade_steps() {
  local k out=()
  for ((k = 1; k <= $1; k = k < 10 ? k + 1 : k + 10 ** (${#k} - 1))); do out+=($k $((k + 1))); done
  echo "${out[@]}"
}

case_dirs=()
for c in $CASES; do
  d3=${c%%:*}; seed=${c##*:}
  dir=$OUT/d${d3}_s${seed}_n${N}
  case_dirs+=("$dir")
  mkdir -p "$dir"
  [[ -f $dir/pack/packing.json ]] || "$GEN" pack --n "$N" --d3 "$d3" --seed "$seed" --out "$dir/pack" >"$dir/pack.log"
  if [[ ! -f $dir/ours/DONE ]]; then
    rm -rf "$dir/ours"; mkdir -p "$dir/ours"
    solver "$dir/ours.log" "$ROOT/input_scripts/in.biaxial" -var packing "$dir/pack" -var out "$dir/ours" \
      -var target_strain "$TARGET" -var strain_rate 1.0
    touch "$dir/ours/DONE"
  fi
  dt=$(sed -n 's/^fdem: critical time step .* time step \([0-9.e+-]*\) s.*/\1/p' "$dir/ours.log" | head -1)
  if [[ ! -f $dir/state/packing.json ]]; then
    step=$(sed -n 2p "$dir/ours/shear.csv" | cut -d, -f1)
    rm -rf "$dir/dump"
    solver "$dir/dump.log" "$ROOT/input_scripts/in.biaxial_resume" -var resume "$dir/ours/consolidated.restart" \
      -var out "$dir/dump" -var target_strain 0.0001 -var strain_rate 1.0 -var dump_every "$step"
    "$GEN" restate "$dir/pack" "$dir/dump/dumps/grains.$step.csv" --out "$dir/state" >"$dir/restate.log"
  fi
  if ((DO_STEPS)); then
    for sub in $SUBSETS all; do
      s=$dir/steps_$sub
      [[ -f $s/compare.txt ]] && continue
      rm -rf "$s"; mkdir -p "$s"
      if [[ $sub == all ]]; then pk=$dir/state; else pk=$s/packing; python3 "$HERE/subset_packing.py" "$dir/state" "$pk" "$sub" >/dev/null; fi
      solver "$s/ours.log" "$HERE/in.prescribed_steps" -var packing "$pk" -var out "$s/ours" -var dt "$dt" \
        -var gamma_n 0 -var steps "$STEPS"
      yade -n -j1 -x "$HERE/prescribed_steps.py" "$pk" "$s/yade" --dt "$dt" --mass "$MASS" \
        --steps $(yade_steps "$STEPS") >"$s/yade.log" 2>&1 || { echo "cross_check.sh: yade failed, see $s/yade.log" >&2; exit 1; }
      python3 "$HERE/compare_steps.py" "$s/ours" "$s/yade" "$pk" >"$s/compare.txt.part"
      mv "$s/compare.txt.part" "$s/compare.txt"
    done
    for sub in $SUBSETS all; do echo "$(basename "$dir") steps, $sub grains: $(tail -1 "$dir/steps_$sub/compare.txt")"; done
  fi
  if [[ ! -f $dir/yade.csv ]]; then
    yade -n -j1 -x "$HERE/same_state_shear.py" "$dir/state" "$dir/yade.csv" --eps-max "$TARGET" --mass "$MASS" \
      >"$dir/yade.log" 2>&1 || { echo "cross_check.sh: yade failed, see $dir/yade.log" >&2; exit 1; }
  fi
done
python3 "$HERE/same_state_table.py" "${case_dirs[@]}" | tee "$OUT/same_state.md"
