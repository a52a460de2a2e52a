#!/usr/bin/env bash
# Speed against accuracy on the results (docs/speed_accuracy.md): every modelling knob
# swept over at least 5 values (the default among them), each value on D3 = 0.12 and
# D3 = 0 samples of N grains with 3 seeds, sheared to eps_a = 0.15 on 1 rank (two cases
# at a time). Per case: peak q/p, mean q/p after the peak (second half of the strain),
# max contraction, final eps_v, M_b plateau, peak a_c (fdem_metrics), the shear stage's
# wall time and steps, and a status (ok, or what failed). One CSV per knob,
# results/speed_accuracy/KNOB.csv, a row appended as each case finishes (resumable: rerun
# the same command and every case that has its row in the CSV is skipped, on this
# machine or on any other with the committed CSVs), and per knob its table with the knee,
# docs/speed_accuracy/KNOB.md (fdem_sweep), and its chart,
# docs/figures/speed_accuracy_KNOB.png (bench/speed_accuracy_chart.sh).
#
# The knob integrator (not in the default list) is the integrator of the clumps, named by
# the dimension of its bodies: 2 = fix fdem/rigid2d (planar, the default), 3 = fix
# multisphere (3D bodies, the reference), at 2000 grains, run with --d3 0.12. The knob
# ranks (not in the default list either) runs one 8000-grain case on 1, 4 and 8 MPI ranks
# (oversubscribed on a smaller machine: a correctness run), with --d3 0.12.
#
# Usage: bench/speed_accuracy.sh [--quick] [--knobs "dt_safety rate ..."] [--seeds "1 2 3"]
#                           [--d3 "0.12 0"] [--n 400] [--jobs 2] [--build DIR]
# --quick: 2 values per knob, 1 seed, 100 grains, eps_a = 0.02 (a smoke run of the
# machinery, into out/speed_accuracy_quick, nothing under results/ or docs/; its tables and charts
# take the default as the reference, the finest value not being run).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$ROOT/build
KNOBS="circles dt_safety rate n_grains servo_gain damping_shear skin"
SEEDS="1 2 3"
D3S="0.12 0"
N=400
TARGET=0.15
JOBS=2
QUICK=0
while [[ $# -gt 0 ]]; do
  case $1 in
    --quick) QUICK=1; shift ;;
    --knobs) KNOBS=$2; shift 2 ;;
    --seeds) SEEDS=$2; shift 2 ;;
    --d3) D3S=$2; shift 2 ;;
    --n) N=$2; shift 2 ;;
    --jobs) JOBS=$2; shift 2 ;;
    --build) BUILD=$2; shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;;
    *) echo "speed_accuracy.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
source "$ROOT/bench/margin_studies.bash"
OUT=$ROOT/out/speed_accuracy
CSV_DIR=$ROOT/results/speed_accuracy
TABLE_DIR=$ROOT/docs/speed_accuracy
if [[ $QUICK == 1 ]]; then
  SEEDS=1; N=100; TARGET=0.02; OUT=$ROOT/out/speed_accuracy_quick; CSV_DIR=$OUT/csv; TABLE_DIR=$OUT/csv
fi
GEN=$BUILD/fourier_gen/fourier_gen
SOLVER=$BUILD/liggghts_plugin/liggghts_fdem
METRICS=$BUILD/postproc/fdem_metrics
CASE_TOOL=$BUILD/postproc/study/fdem_case
for exe in "$GEN" "$SOLVER" "$METRICS" "$CASE_TOOL" "$BUILD/postproc/sweep/fdem_sweep"; do
  [[ -x $exe ]] || { echo "speed_accuracy.sh: $exe not found (build first)" >&2; exit 1; }
done
mkdir -p "$OUT" "$CSV_DIR" "$TABLE_DIR"

# One case per line "KNOB VALUE D3 SEED": fdem_case sweep-case runs it (postproc/study/
# sweep_case.h: the knob's settings, the shared packing, the status by kind of failure,
# the shear's wall time) and appends its row to CSV_DIR/KNOB.csv.
for knob in $KNOBS; do
  vals=$("$CASE_TOOL" sweep-knob "$knob" values)
  [[ $QUICK == 1 ]] && vals=$(echo "$vals" | awk '{ print $1, $2 }')
  for value in $vals; do for d3 in $D3S; do for seed in $SEEDS; do
    echo "$knob $value $d3 $seed"
  done; done; done
done > "$OUT/cases.txt"
echo "speed_accuracy: $(wc -l < "$OUT/cases.txt") cases, $JOBS at a time, into $CSV_DIR (progress below)"
xargs -P "$JOBS" -L 1 "$CASE_TOOL" sweep-case --source "$ROOT" --build "$BUILD" --out "$OUT" --csv-dir "$CSV_DIR" \
  --n "$N" --target "$TARGET" < "$OUT/cases.txt" || echo "speed_accuracy.sh: a case could not be run (see above)" >&2
# Per knob: the chart, and the table with the knee (docs/speed_accuracy/KNOB.md, fdem_sweep).
SWEEP=$BUILD/postproc/sweep/fdem_sweep
FIG_DIR=$([[ $QUICK == 1 ]] && echo "$OUT" || echo "$ROOT/docs/figures")
for knob in $KNOBS; do
  csv=$CSV_DIR/$knob.csv
  [[ -f $csv ]] || continue
  ref=$("$CASE_TOOL" sweep-knob "$knob" reference) def=$("$CASE_TOOL" sweep-knob "$knob" default)
  [[ $QUICK == 1 ]] && ref=$def
  bash "$ROOT/bench/speed_accuracy_chart.sh" "$csv" "$ref" "$def" "$FIG_DIR/speed_accuracy_$knob.png" "$TARGET" \
    "$BUILD" || true
  # A value is the knee when its paired errors are shown equivalent within the margin:
  # half the smallest D3 step the committed ensembles resolve (docs/speed_accuracy.md, "The
  # decision rule"). n_grains is not a default (the study's size is the paper's) and its
  # values share no packings: seed means are compared, no knee is sought.
  size_opts=(--margin-from "${MARGIN_STUDIES[@]}")
  [[ $knob == n_grains ]] && size_opts=(--unpaired --no-knee)
  if "$SWEEP" "$csv" --reference "$ref" --default "$def" --strain "$TARGET" "${size_opts[@]}" \
      > "$TABLE_DIR/$knob.md.tmp"; then
    mv "$TABLE_DIR/$knob.md.tmp" "$TABLE_DIR/$knob.md" && echo "table: $TABLE_DIR/$knob.md"
  else
    rm -f "$TABLE_DIR/$knob.md.tmp"
  fi
done
