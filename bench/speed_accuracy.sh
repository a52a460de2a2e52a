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
# multisphere (3D bodies, the reference), at 2000 grains, run with --d3 0.12.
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
OUT=$ROOT/out/speed_accuracy
CSV_DIR=$ROOT/results/speed_accuracy
TABLE_DIR=$ROOT/docs/speed_accuracy
if [[ $QUICK == 1 ]]; then
  SEEDS=1; N=100; TARGET=0.02; OUT=$ROOT/out/speed_accuracy_quick; CSV_DIR=$OUT/csv; TABLE_DIR=$OUT/csv
fi
GEN=$BUILD/fourier_gen/fourier_gen
SOLVER=$BUILD/liggghts_plugin/liggghts_fdem
METRICS=$BUILD/postproc/fdem_metrics
for exe in "$GEN" "$SOLVER" "$METRICS" "$BUILD/postproc/sweep/fdem_sweep"; do
  [[ -x $exe ]] || { echo "speed_accuracy.sh: $exe not found (build first)" >&2; exit 1; }
done
mkdir -p "$OUT" "$CSV_DIR" "$TABLE_DIR"

# Inertial number I = rate · d · sqrt(rho / p) with d = 13 mm, rho = 2650, p = 1 MPa.
rate_of_inertial() { awk -v i="$1" 'BEGIN { printf "%.6g", i / (0.013 * sqrt(2650 / 1e6)) }'; }

# Values of each knob (the default first, then the sweep), as "value" words; the
# reference of each knob is its finest (most expensive) value, named by reference_of.
values_of() {
  case $1 in
    circles) echo "0.015 0.005 0.04 0.08 0.15 0.3" ;;       # ODEC d_min (x r0): larger = fewer circles
    dt_safety) echo "0.2 0.05 0.1 0.3 0.35 0.5 0.7 1.0" ;;  # time step / critical step
    rate) echo "6.7e-4 3e-5 1e-4 3e-4 2e-3 1e-2" ;;          # inertial number I
    n_grains) echo "400 250 1000 2000 4000 8000" ;;
    servo_gain) echo "240 60 120 480 960 1920" ;;           # shear servo gain (1/s), servo_every 2
    damping_shear) echo "0 0.02 0.05 0.1 0.2" ;;
    skin) echo "1e-3 2.5e-4 5e-4 2e-3 4e-3" ;;               # neighbour skin (m)
    integrator) echo "2 3" ;;                                # body dimension: rigid2d, multisphere
    *) echo "speed_accuracy.sh: unknown knob '$1'" >&2; return 1 ;;
  esac
}
default_of() { local v; read -r v _ <<< "$(values_of "$1")"; echo "$v"; }
reference_of() {
  case $1 in
    circles) echo 0.005 ;; dt_safety) echo 0.05 ;; rate) echo 3e-5 ;; n_grains) echo 8000 ;;
    servo_gain) echo 240 ;; damping_shear) echo 0 ;; skin) echo 1e-3 ;; integrator) echo 3 ;;
  esac
}

# run_case KNOB VALUE D3 SEED: one case into OUT/KNOB/VALUE/d3_D3_seedS, its CSV row
# appended to CSV_DIR/KNOB.csv under a lock.
run_case() {
  local knob=$1 value=$2 d3=$3 seed=$4
  local n=$N d_min=0.015 vars=(-var strain_rate "$(rate_of_inertial 6.7e-4)")
  case $knob in
    # More circles per grain make the sample stiffer faster than they shorten the time
    # step, and the shear servo's loop gain grows with both: at d_min 0.005 the default
    # gain 240 oscillates (results/speed_accuracy/circles_servo240.csv). The servo_gain sweep
    # found the results unchanged from 60 to 960, so this knob runs every value at 120.
    circles) d_min=$value; vars+=(-var servo_gain_shear 120) ;;
    # The shear servo's gain follows the step (servo_gain_shear 0 = 48/dt_safety, a constant
    # loop gain per update); with G fixed at 240 the servo alone oscillated from 0.35 on
    # (results/speed_accuracy/dt_safety_servo240.csv), which hid the integration's limit.
    dt_safety) vars+=(-var dt_safety "$value") ;;
    # The rate knob charts what the results lose up to I = 1e-2, so its runs are not
    # stopped by the quasi-static guard (fix fdem/quasistatic, default limit 1e-2).
    rate) vars=(-var strain_rate "$(rate_of_inertial "$value")" -var max_inertial 0.1) ;;
    n_grains) n=$value ;;
    servo_gain) vars+=(-var servo_gain_shear "$value") ;;
    damping_shear) vars+=(-var damping_shear "$value") ;;
    skin) vars+=(-var skin "$value") ;;
    # The study's size: the tolerance is the 2000-grain seed scatter, so the comparison is
    # made at 2000 grains (paired by seed: the same packing for both integrators).
    integrator) n=2000; vars+=(-var integrator "$([[ $value == 3 ]] && echo multisphere || echo rigid2d)") ;;
  esac
  local dir=$OUT/$knob/$value/d3_${d3}_seed$seed pk=$OUT/packings/n${n}_d3_${d3}_seed${seed}_dmin$d_min
  [[ -f $dir/ROW ]] && return 0
  # A case the committed CSV already has (run on another machine, whose OUT is gone) is
  # not run again: the CSV is the sweep's state.
  if [[ -f $CSV_DIR/$knob.csv ]] && awk -F, -v k="$knob" -v v="$value" -v d="$d3" -v s="$seed" -v n="$n" \
      '$1 == k && $2 == v && $3 == d && $4 == s && $5 == n { found = 1 } END { exit !found }' "$CSV_DIR/$knob.csv"; then
    echo "[$knob=$value d3=$d3 seed=$seed] in $CSV_DIR/$knob.csv already: skipped"
    return 0
  fi
  mkdir -p "$OUT/packings"
  rm -rf "$dir"; mkdir -p "$dir"
  local status=ok
  # Two cases running at once may need the same packing: one makes it, the other waits.
  exec 8> "$pk.lock"
  flock 8
  if [[ ! -f $pk/packing.json ]]; then
    rm -rf "$pk"
    "$GEN" pack --n "$n" --d3 "$d3" --seed "$seed" --d-min "$d_min" --out "$pk" > "$pk.log" 2>&1 || {
      # The generator refuses what it cannot represent (too few circles to keep the shape).
      if grep -q "keeps too little of its shape" "$pk.log"; then status="refused: too few circles"
      else status="pack failed: $(grep -m1 -i error "$pk.log" | tr -d ',' | cut -c1-60)"; fi
    }
  fi
  flock -u 8
  exec 8>&-
  # The process's real and CPU seconds (bash's `time`), to correct the loop time for other
  # load on the machine below.
  local TIMEFORMAT='%R %U %S'
  [[ $status == ok ]] && { { time (cd "$ROOT" && timeout 7200 "$SOLVER" -in input_scripts/in.biaxial -var packing "$pk" \
     -var out "$dir/run" -var target_strain "$TARGET" -var restart_every 100000000 \
     "${vars[@]}" -log "$dir/log" -screen "$dir/screen" > /dev/null 2>&1) ; } 2> "$dir/time" || status=failed; }
  # What failed: the first LIGGGHTS error, named by its kind. An error found on one rank
  # (error->one, e.g. a neighbour-list overflow) is printed to the screen only.
  if [[ $status == failed ]]; then
    local err; err=$(grep -h -m1 '^ERROR' "$dir/log" "$dir/screen" 2>/dev/null | head -1 || true)
    case $err in
      *"exceeds the critical step"*) status="unstable: dt above critical" ;;
      *"oscillates"*) status="servo oscillation" ;;
      *"not quasi-static"*) status="not quasi-static" ;;
      *"Lost atoms"*|*"lost"*|*"Lost"*) status="lost body" ;;
      *"Neighbor list overflow"*|*"Out of range atoms"*|*"diverged"*) status=unstable ;;
      *"did not converge"*) status="consolidation did not converge" ;;
      "") status="killed or timed out" ;;
      *) status="error: $(echo "${err#ERROR: }" | tr -d ',' | cut -c1-80)" ;;
    esac
  fi
  local wall steps metrics
  # The results by name (fdem_metrics), and how often sigma_xx left 1 MPa +- 5 %.
  if [[ -f $dir/run/shear.csv ]] && metrics=$("$METRICS" --residual-fraction 0.5 --no-header \
      --columns peak_qp,post_peak_qp,max_contraction,final_eps_v,mb_plateau,peak_ac,lateral_off_target \
      "$dir/run/shear.csv" 2>/dev/null); then
    local off=${metrics##*,}
    metrics=${metrics%,*}
    # sigma_xx outside 1 MPa +- 5 % in more than 5 % of the rows: the servo lost the target.
    # A single row is the collapse of a (crystallised) sample, which the servo follows a
    # row later: physics, not a failed control.
    if [[ $status == ok ]] && awk -v f="$off" 'BEGIN { exit !(f > 0.05) }'; then status="servo off target"; fi
  else
    metrics="nan,nan,nan,nan,nan,nan"
  fi
  # Shear wall time on an otherwise idle machine: LIGGGHTS's loop time of the shear run
  # times the share of the run's wall time the process really had the CPU (a 1-rank job:
  # 0.99 on an idle machine; the machine's other jobs would otherwise enter the cost).
  local share; share=$(awk 'NF == 3 && $1 > 0 { s = ($2 + $3) / $1; print (s > 1 ? 1 : s) }' "$dir/time" 2>/dev/null)
  wall=$(grep 'Loop time' "$dir/log" 2>/dev/null | tail -1 | awk -v s="${share:-1}" '{print $4 * s}')
  steps=$(grep 'Loop time' "$dir/log" 2>/dev/null | tail -1 | awk '{print $9}')
  local row="$knob,$value,$d3,$seed,$n,1,${steps:-0},${wall:-nan},$metrics,$status"
  echo "$row" > "$dir/ROW"
  (
    flock 9
    local csv=$CSV_DIR/$knob.csv
    [[ -f $csv ]] || echo "knob,value,d3,seed,n_grains,ranks,steps,wall_s,peak_qp,post_peak_qp,max_contraction,final_eps_v,mb_plateau,peak_ac,status" > "$csv"
    echo "$row" >> "$csv"
  ) 9> "$OUT/.csv.lock"
  echo "[$knob=$value d3=$d3 seed=$seed] $status, ${wall:-?} s shear"
}
export -f run_case rate_of_inertial
export OUT CSV_DIR N TARGET GEN SOLVER METRICS ROOT

total=0
for knob in $KNOBS; do
  vals=$(values_of "$knob")
  [[ $QUICK == 1 ]] && vals=$(echo "$vals" | awk '{ print $1, $2 }')
  for value in $vals; do for d3 in $D3S; do for seed in $SEEDS; do
    echo "$knob $value $d3 $seed"; total=$((total + 1))
  done; done; done
done > "$OUT/cases.txt"
echo "speed_accuracy: $(wc -l < "$OUT/cases.txt") cases, $JOBS at a time, into $CSV_DIR (progress below)"
xargs -P "$JOBS" -L 1 bash -c 'run_case "$@"' _ < "$OUT/cases.txt"
# Per knob: the chart, and the table with the knee (docs/speed_accuracy/KNOB.md, fdem_sweep).
SWEEP=$BUILD/postproc/sweep/fdem_sweep
FIG_DIR=$([[ $QUICK == 1 ]] && echo "$OUT" || echo "$ROOT/docs/figures")
for knob in $KNOBS; do
  csv=$CSV_DIR/$knob.csv
  [[ -f $csv ]] || continue
  ref=$(reference_of "$knob") def=$(default_of "$knob")
  [[ $QUICK == 1 ]] && ref=$def
  bash "$ROOT/bench/speed_accuracy_chart.sh" "$csv" "$ref" "$def" "$FIG_DIR/speed_accuracy_$knob.png" "$TARGET" \
    "$BUILD" || true
  # A value is the knee when its paired errors are shown equivalent within the margin:
  # half the smallest D3 step the committed study resolves (docs/speed_accuracy.md, "The
  # decision rule"). n_grains is not a default (the study's size is the paper's) and its
  # values share no packings: seed means are compared, no knee is sought.
  size_opts=(--margin-from "$ROOT/results/study_2000/study_summary.csv")
  [[ $knob == n_grains ]] && size_opts=(--unpaired --no-knee)
  if "$SWEEP" "$csv" --reference "$ref" --default "$def" --strain "$TARGET" "${size_opts[@]}" \
      > "$TABLE_DIR/$knob.md.tmp"; then
    mv "$TABLE_DIR/$knob.md.tmp" "$TABLE_DIR/$knob.md" && echo "table: $TABLE_DIR/$knob.md"
  else
    rm -f "$TABLE_DIR/$knob.md.tmp"
  fi
done
