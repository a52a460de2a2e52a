#!/usr/bin/env bash
# Benchmark of the LIGGGHTS plugin: consolidation and shear of a D3 = 0.12 packing
# (default 2000 grains) for a fixed number of steps on 1 and 2 ranks, each against a
# baseline run of the same steps with only LIGGGHTS (pair style + fix multisphere, same
# friction, fixed box). Prints steps/s, sphere-steps/s, the baseline's steps/s, the share
# of the step in the pair style (LIGGGHTS's "Pair time") and in the project's styles
# (their own wall time, FDEM_STYLE_TIMES, largest rank, over the loop time; target < 10 %),
# then the per-style times of the 2-rank shear. Medians over REPEAT runs (default 3).
# Usage: bench/bench_plugin.sh [BUILD_DIR] [N_GRAINS] [STEPS]   (run from anywhere;
# FOURIER_GEN=path overrides the generator; KEEP=1 keeps the work directory;
# AGAINST=path/to/liggghts_fdem also runs every case with that solver, interleaved with
# the others, and prints its steps/s and the ratio: a change of the plugin measured
# against the previous build in one invocation). The ratio is the median over the repeats
# of (its loop time / ours) in the same repeat, with the smallest and largest of them:
# the machine's speed drifts by tens of percent within minutes, and a pair of runs made
# back to back sees nearly the same machine. Every case starts from the same sample
# consolidated to 1 MPa (bench/in.bench_prepare).
# COMPARE="NEW OLD": two integrators of the grains on the same state instead. The packing
# is consolidated, its consolidated grains are inserted anew once with each integrator
# (bench/in.bench_state: the same positions, at rest), and the shear stage runs from
# both, interleaved, on 1 and 2 ranks: steps/s of each, the share of each step in the pair
# style, and the ratio NEW / OLD (median of the paired ratios, with their range).
# COMPARE="rigid2d multisphere": the planar engine against fix multisphere (clumps).
# DISC=1: the disc case, COMPARE="spheres multisphere" (COMPARE= for none) on a D3 = 0
# packing (one circle per grain).
# LOOPS=1: the two force loops of pair_style gran (docs/pair_gran_fdem.md) on the same
# consolidated sample instead: consolidation and shear with the project's styles, lean and
# packaged interleaved, on 1 and 2 ranks; ratio = packaged loop time / lean loop time of
# the same repeat (median, range). With DISC=1 on the disc packing.
# VARY="NAME V1 V2 ...": the shear stage on 1 rank with each value of one input variable
# (-var NAME V), interleaved; ratio = each one's loop time / the first's. E.g.
# VARY="sort_every 1000 0 100", LIGGGHTS's spatial sort of the spheres (`atom_modify
# sort EVERY 0`: at a re-neighbouring every EVERY steps, by bins of half the neighbour
# cutoff; 0 = never; 1000 is LIGGGHTS's default), VARY="sort_bin 0.0 0.0033" (the size
# of those bins, m; 0.0: half the cutoff), or VARY="skin 1e-3 2e-3" (the neighbour-list
# skin, m: the same contacts, fewer rebuilds against longer lists).
# PRESHEAR=STEPS: every shear stage starts from the consolidated sample sheared for STEPS
# steps first (2 ranks, project styles), in the flow regime where the grains rearrange
# and the lists are rebuilt every few tens of steps, not from the quiet start of the
# shear. STAGES="shear" and RANKS="1" restrict the default and AGAINST= runs.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
NGRAINS=${2:-2000}
STEPS=${3:-2000}
REPEAT=${REPEAT:-3}
DRIVER="$BUILD/liggghts_plugin/liggghts_fdem"
GEN=${FOURIER_GEN:-$BUILD/fourier_gen/fourier_gen}
WORK=$(mktemp -d /tmp/fdem_bench.XXXXXX)
[[ ${KEEP:-0} -eq 1 ]] || trap 'rm -rf "$WORK"' EXIT
MPI=(mpirun --oversubscribe)
[[ $(id -u) -eq 0 ]] && MPI+=(--allow-run-as-root)

DISC=${DISC:-0}
D3=0.12
COMPARE=${COMPARE:-}
LOOPS=${LOOPS:-0}
if [[ $DISC -eq 1 ]]; then
  D3=0
  [[ $LOOPS -eq 1 ]] || COMPARE=${COMPARE-spheres multisphere}
fi
read -r -a PAIR_OF <<< "$COMPARE"
[[ -z $COMPARE || ${#PAIR_OF[@]} -eq 2 ]] || { echo "COMPARE needs two integrators, got '$COMPARE'" >&2; exit 2; }
"$GEN" pack --n "$NGRAINS" --d3 "$D3" --seed 1 --out "$WORK/packing" > /dev/null
"${MPI[@]}" -np 2 "$DRIVER" -in bench/in.bench_prepare -var packing "$WORK/packing" \
  -var out "$WORK" -log "$WORK/prepare.log" -screen none > /dev/null
DT=$(grep -m1 '^BENCH dt' "$WORK/prepare.log" | awk '{print $3}')
NSPHERES=$(($(wc -l < "$WORK/packing/circles.csv") - 1))
echo "packing: $NGRAINS grains (D3 = $D3), $NSPHERES spheres; dt = $DT s; $STEPS steps per case, median of $REPEAT runs"
SHEAR_FROM=$WORK/consolidated.restart
if [[ -n ${PRESHEAR:-} ]]; then
  "${MPI[@]}" -np 2 "$DRIVER" -in bench/in.bench_plugin -var resume "$SHEAR_FROM" -var out "$WORK" \
    -var dt "$DT" -var stage shear -var styles 1 -var steps "$PRESHEAR" \
    -var save_state 1 -var state_file "$WORK/presheared.restart" -log "$WORK/preshear.log" -screen none > /dev/null
  SHEAR_FROM=$WORK/presheared.restart
  echo "shear stages from the sample sheared for $PRESHEAR steps"
fi

median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : 0.5 * (a[NR / 2] + a[NR / 2 + 1])}'; }
# run_case NP STAGE STYLES K -> prints "loop_time pair_time style_time" of run K, from
# the restart file RESUME (default: the consolidated sample, or for the shear the
# presheared one with PRESHEAR=)
run_case() {
  local tag="np$1_$2_styles$3_$4" driver=${5:-$DRIVER} from=$WORK/consolidated.restart
  [[ $2 == shear ]] && from=$SHEAR_FROM
  FDEM_STYLE_TIMES=1 "${MPI[@]}" -np "$1" "$driver" -in bench/in.bench_plugin \
    -var resume "${RESUME:-$from}" -var out "$WORK" -var dt "$DT" -var stage "$2" \
    -var styles "$3" -var steps "$STEPS" ${LOOP:+-var contact_loop "$LOOP"} ${VALUE:+-var "${VARY%% *}" "$VALUE"} \
    -log "$WORK/$tag.log" \
    -screen none > "$WORK/$tag.out"
  local loop pair styles
  loop=$(grep 'Loop time' "$WORK/$tag.log" | tail -1 | awk '{print $4}')
  pair=$(grep 'Pair  time' "$WORK/$tag.log" | tail -1 | awk '{print $5}')
  styles=$(awk '/^fdem style time total/ {print $5}' "$WORK/$tag.out")
  echo "$loop $pair ${styles:-0}"
}

# compare_row STAGE NP NEW_TIMES OLD_TIMES: steps/s of each (median), the pair style's
# share of each, and the median and range of the paired ratios old / new.
compare_row() {
  paste -d ' ' "$4" "$3" | awk '{print $1 / $4}' > "$WORK/ratios.txt"
  local s m ps pm r range
  s=$(awk '{print $1}' "$3" | median)
  m=$(awk '{print $1}' "$4" | median)
  ps=$(awk '{print 100 * $2 / $1}' "$3" | median)
  pm=$(awk '{print 100 * $2 / $1}' "$4" | median)
  r=$(median < "$WORK/ratios.txt")
  range=$(sort -g "$WORK/ratios.txt" | awk 'NR == 1 {lo = $1} {hi = $1} END {printf "%.3f-%.3f", lo, hi}')
  awk -v st="$STEPS" -v s="$s" -v m="$m" -v ps="$ps" -v pm="$pm" -v r="$r" -v g="$range" -v np="$2" \
    -v stage="$1" 'BEGIN { printf "%-14s %5d %12.0f %12.0f %6.1f %6.1f %7.3f %13s\n", stage, np, st / s, st / m, ps, pm, r, g }'
}

if [[ -n ${VARY:-} ]]; then
  read -r name values <<< "$VARY"
  read -r -a values <<< "$values"
  (( ${#values[@]} >= 2 )) || { echo "VARY needs a variable and two values, got '$VARY'" >&2; exit 2; }
  printf '%-14s %5s %12s %12s %6s %6s %7s %13s\n' "$name" ranks first-st/s this-st/s pair% pair% ratio ratio-range
  for k in $(seq "$REPEAT"); do
    for v in "${values[@]}"; do VALUE=$v run_case 1 shear 1 "$name$v-$k" >> "$WORK/$name$v.txt"; done
  done
  for v in "${values[@]:1}"; do compare_row "$v" 1 "$WORK/$name${values[0]}.txt" "$WORK/$name$v.txt"; done
  echo "ratio = loop time at that $name / at ${values[0]}, same repeat (> 1: ${values[0]} faster);"
  echo "pair% = the pair style's share of the loop time (${values[0]}, then that value)"
  exit 0
fi

if [[ $LOOPS -eq 1 ]]; then
  printf '%-14s %5s %12s %12s %6s %6s %7s %13s\n' stage ranks lean-st/s packaged-st/s pair% pair% \
    ratio ratio-range
  for np in 1 2; do
    for stage in consolidation shear; do
      : > "$WORK/lean.txt"; : > "$WORK/packaged.txt"
      for k in $(seq "$REPEAT"); do
        for loop in lean packaged; do
          LOOP=$loop run_case "$np" "$stage" 1 "$loop$k" >> "$WORK/$loop.txt"
        done
      done
      compare_row "$stage" "$np" "$WORK/lean.txt" "$WORK/packaged.txt"
    done
  done
  echo "ratio = packaged loop time / lean loop time of the same repeat (> 1: lean faster);"
  echo "pair% = the pair style's share of the loop time (lean, then packaged)"
  exit 0
fi

if [[ -n $COMPARE ]]; then
  NEW=${PAIR_OF[0]} OLD=${PAIR_OF[1]}
  # The consolidated grains at their dumped poses, as a packing each integrator inserts.
  "$GEN" restate "$WORK/packing" "$(ls "$WORK"/state/grains.*.csv | tail -1)" --out "$WORK/state_packing" --force \
    > "$WORK/restate.log"
  for integrator in "$NEW" "$OLD"; do
    "$DRIVER" -in bench/in.bench_state -var packing "$WORK/state_packing" -var out "$WORK" \
      -var integrator "$integrator" -log "$WORK/state_$integrator.log" -screen none > /dev/null
  done
  printf '%-14s %5s %12s %12s %6s %6s %7s %13s\n' stage ranks "$NEW-st/s" "$OLD-st/s" \
    "pair%" "pair%" ratio ratio-range
  for np in 1 2; do
    : > "$WORK/$NEW.txt"; : > "$WORK/$OLD.txt"
    for k in $(seq "$REPEAT"); do
      for integrator in "$NEW" "$OLD"; do
        RESUME="$WORK/state_$integrator.restart" run_case "$np" shear 1 "${integrator}$k" >> "$WORK/$integrator.txt"
      done
    done
    compare_row shear "$np" "$WORK/$NEW.txt" "$WORK/$OLD.txt"
  done
  echo "ratio = $OLD loop time / $NEW loop time of the same repeat (> 1: $NEW faster);"
  echo "pair% = the pair style's share of the loop time ($NEW, then $OLD): a step costs"
  echo "100 / pair% times the pair style alone"
  exit 0
fi

AGAINST=${AGAINST:-}
printf '%-14s %5s %9s %15s %14s %7s %16s' stage ranks steps/s sphere-steps/s baseline-st/s pair% project-styles%
[[ -n $AGAINST ]] && printf ' %12s %7s %13s' against-st/s ratio ratio-range
echo
for np in ${RANKS:-1 2}; do
  for stage in ${STAGES:-consolidation shear}; do
    : > "$WORK/base.txt"; : > "$WORK/with.txt"; : > "$WORK/against.txt"
    for k in $(seq "$REPEAT"); do
      run_case "$np" "$stage" 0 "$k" >> "$WORK/base.txt"
      run_case "$np" "$stage" 1 "$k" >> "$WORK/with.txt"
      [[ -n $AGAINST ]] && run_case "$np" "$stage" 1 "against$k" "$AGAINST" >> "$WORK/against.txt"
    done
    base=$(awk '{print $1}' "$WORK/base.txt" | median)
    t=$(awk '{print $1}' "$WORK/with.txt" | median)
    pair=$(awk '{print 100 * $2 / $1}' "$WORK/with.txt" | median)
    share=$(awk '{print 100 * $3 / $1}' "$WORK/with.txt" | median)
    awk -v s="$STEPS" -v n="$NSPHERES" -v t="$t" -v b="$base" -v p="$pair" -v f="$share" \
        -v st="$stage" -v np="$np" \
      'BEGIN { printf "%-14s %5d %9.0f %15.3g %14.0f %7.1f %16.1f", st, np, s / t, s * n / t, s / b, p, f }'
    if [[ -n $AGAINST ]]; then
      a=$(awk '{print $1}' "$WORK/against.txt" | median)
      paste -d ' ' "$WORK/against.txt" "$WORK/with.txt" | awk '{print $1 / $4}' > "$WORK/ratios.txt"
      r=$(median < "$WORK/ratios.txt")
      range=$(sort -g "$WORK/ratios.txt" | awk 'NR == 1 {lo = $1} {hi = $1} END {printf "%.3f-%.3f", lo, hi}')
      awk -v s="$STEPS" -v a="$a" -v r="$r" -v g="$range" 'BEGIN { printf " %12.0f %7.3f %13s", s / a, r, g }'
    fi
    echo
  done
done
echo "project-styles% = wall time inside the fdem styles (largest rank) / loop time: it"
echo "includes their MPI waits. The run with the styles also deforms the box, which the"
echo "baseline does not (more neighbour-list builds)."
echo "per-style seconds of the shear run 1 on the most ranks (largest rank, mean over ranks):"
sed -n 's/^fdem style time /  /p' "$(ls "$WORK"/np*_shear_styles1_1.out | tail -1)"
