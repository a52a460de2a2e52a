#!/usr/bin/env bash
# The main job on a small default case: a 200-grain D3 = 0.12 Fourier–Voronoi packing,
# consolidated to 1 MPa (mu = 0) and sheared to eps_a = 0.05 (mu = 0.5) on 2 MPI ranks.
# Usage: scripts/demo.sh [OUT_DIR]   (default: out/demo; relative to the checkout)
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
[[ ${1:-} != -* ]] || { echo "demo.sh: unknown option '$1' (usage: scripts/demo.sh [OUT_DIR]; --help)" >&2; exit 2; }
[[ $# -le 1 ]] || { echo "demo.sh: one OUT_DIR at most (--help)" >&2; exit 2; }
cd "$(dirname "$0")/.."
OUT=${1:-out/demo}
BIN=build
mkdir -p "$OUT"
rm -rf "$OUT/packing"
"$BIN/fourier_gen/fourier_gen" pack --n 200 --d3 0.12 --seed 1 --out "$OUT/packing"
"$BIN/fourier_gen/fourier_gen" check "$OUT/packing"
MPIRUN=(mpirun -np 2)
[[ $(id -u) -eq 0 ]] && MPIRUN+=(--allow-run-as-root)
# The job runs in the background; scripts/progress.sh prints its stage, eps_a, steps/s
# and ETA every 5 s from the CSVs and the log it writes (as the study runner does).
# A rerun must not show the previous run's rows as progress.
rm -f "$OUT"/run/{consolidation,shear}.csv{,.part} "$OUT/run.log"
echo "DEM run: consolidation to 1 MPa, then shear to eps_a = 0.05 on 2 ranks (log: $OUT/run.log)"
"${MPIRUN[@]}" "$BIN/liggghts_plugin/liggghts_fdem" -in input_scripts/in.biaxial \
  -var packing "$OUT/packing" -var out "$OUT/run" -var target_strain 0.05 \
  -log "$OUT/run.log" -screen "$OUT/screen.log" > "$OUT/mpirun.log" 2>&1 &
pid=$!
trap 'kill -TERM $pid 2>/dev/null; wait $pid 2>/dev/null; exit 130' INT TERM
bash scripts/progress.sh "$OUT/run" --pid "$pid" --target 0.05 --log "$OUT/run.log" --name demo
rc=0
wait "$pid" || rc=$?
trap - INT TERM
if [[ $rc -ne 0 ]]; then
  echo "DEM run failed (exit $rc): see $OUT/screen.log, $OUT/mpirun.log and $OUT/run.log" >&2
  # An error found on one rank (error->one) is on the screen only, not in the log.
  grep -h -m1 '^ERROR' "$OUT/run.log" "$OUT/screen.log" >&2 || tail -5 "$OUT/mpirun.log" >&2
  exit "$rc"
fi
echo "shear curve: $OUT/run/shear.csv"
