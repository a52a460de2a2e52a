#!/usr/bin/env bash
# How the shear's cost per grain grows with the sample (docs/speed_accuracy.md, "Sample
# size"), one case at a time. The n_grains sweep runs two cases at once, each with
# whichever partner xargs gives it, and a case shares the machine's cache and memory with
# it: its times scatter by ±10 % with the same code. Here, for each grain count, the D3 =
# 0.12 packing of seed 1 (the sweep's seed-1 case; DISC=1: D3 = 0) is consolidated to
# 1 MPa and sheared for PRESHEAR steps on 2 ranks (default 14000: into the flow, where
# the lists are rebuilt every few tens of steps), then every round shears each size's
# state for the next STEPS steps on 1 rank, the sizes one after the other. Per round:
# each size's loop time per grain and step over the first size's. Prints, per size, the
# median of REPEAT rounds (default 3) with its range, and the median ns per sphere and
# step. All sizes run the same steps with the same time step and rate, so the ratio is
# that of the seconds per unit strain per grain. Also per size: the neighbour lists' ns
# per sphere and step (LIGGGHTS's "Neigh time", median), and `lists-at-first`, the
# per-grain ratio the round would give if the lists cost per sphere and step what they
# cost at the first size (the rest of the step as measured): how much of the growth the
# lists hold, since they are rebuilt more often in a larger sample.
# LOOPS="lean packaged": every round also shears each state with LIGGGHTS's own force loop
# of pair_style gran (`pair_modify fdem_loop packaged`, the same bits, docs/pair_gran_fdem.md)
# and prints a table per loop: how LIGGGHTS's code grows on the same states and machine in
# the same invocation (default LOOPS=lean).
# Usage: bench/bench_cost_per_grain.sh [BUILD_DIR] [GRAIN_COUNTS] [STEPS]
#   e.g. bench/bench_cost_per_grain.sh build "400 2000 8000" 6000   (KEEP=1 keeps the work
#   directory)
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
read -r -a SIZES <<< "${2:-400 2000 8000}"
STEPS=${3:-6000}
REPEAT=${REPEAT:-3}
read -r -a LOOP_NAMES <<< "${LOOPS:-lean}"
PRESHEAR=${PRESHEAR:-14000}
D3=$([[ ${DISC:-0} -eq 1 ]] && echo 0 || echo 0.12)
DRIVER="$BUILD/liggghts_plugin/liggghts_fdem"
GEN=${FOURIER_GEN:-$BUILD/fourier_gen/fourier_gen}
WORK=$(mktemp -d /tmp/fdem_cost_per_grain.XXXXXX)
[[ ${KEEP:-0} -eq 1 ]] || trap 'rm -rf "$WORK"' EXIT
MPI=(mpirun --oversubscribe)
[[ $(id -u) -eq 0 ]] && MPI+=(--allow-run-as-root)
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : 0.5 * (a[NR / 2] + a[NR / 2 + 1])}'; }

# Each size's flow state, as bench_plugin.sh PRESHEAR= prepares it.
for n in "${SIZES[@]}"; do
  dir=$WORK/n$n
  mkdir -p "$dir"
  "$GEN" pack --n "$n" --d3 "$D3" --seed 1 --out "$dir/packing" > /dev/null
  "${MPI[@]}" -np 2 "$DRIVER" -in bench/in.bench_prepare -var packing "$dir/packing" \
    -var out "$dir" -log "$dir/prepare.log" -screen none > /dev/null
  dt=$(grep -m1 '^BENCH dt' "$dir/prepare.log" | awk '{print $3}')
  echo "$dt" > "$dir/dt"
  "${MPI[@]}" -np 2 "$DRIVER" -in bench/in.bench_plugin -var resume "$dir/consolidated.restart" \
    -var out "$dir" -var dt "$dt" -var stage shear -var styles 1 -var steps "$PRESHEAR" \
    -var save_state 1 -var state_file "$dir/presheared.restart" -log "$dir/preshear.log" \
    -screen none > /dev/null
  echo "$(($(wc -l < "$dir/packing/circles.csv") - 1))" > "$dir/spheres"
done

# Loop time per grain and step of each size and loop, round by round.
for k in $(seq "$REPEAT"); do
  for n in "${SIZES[@]}"; do
    dir=$WORK/n$n
    for loop in "${LOOP_NAMES[@]}"; do
      "${MPI[@]}" -np 1 "$DRIVER" -in bench/in.bench_plugin -var resume "$dir/presheared.restart" \
        -var out "$dir" -var dt "$(cat "$dir/dt")" -var stage shear -var styles 1 -var steps "$STEPS" \
        -var contact_loop "$loop" -log "$dir/$loop$k.log" -screen none > /dev/null
      grep 'Loop time' "$dir/$loop$k.log" | tail -1 | awk -v n="$n" -v s="$STEPS" '{print $4 / (n * s)}' \
        >> "$dir/per_grain_$loop.txt"
      grep '^Neigh time' "$dir/$loop$k.log" | tail -1 | awk -v n="$n" -v s="$STEPS" '{print $5 / (n * s)}' \
        >> "$dir/lists_per_grain_$loop.txt"
    done
  done
done

echo "shear in flow ($PRESHEAR steps in), D3 = $D3, $STEPS steps per case on 1 rank, $REPEAT rounds"
for loop in "${LOOP_NAMES[@]}"; do
  dir0=$WORK/n${SIZES[0]}
  echo "force loop: $loop"
  printf '%8s %9s %16s %11s %13s %9s %15s\n' grains spheres ns/sphere-step per-grain ratio-range \
    lists-ns lists-at-first
  for n in "${SIZES[@]}"; do
    dir=$WORK/n$n
    paste -d ' ' "$dir/per_grain_$loop.txt" "$dir0/per_grain_$loop.txt" | awk '{print $1 / $2}' \
      > "$dir/ratios_$loop.txt"
    # Per round: this size's step with its lists' cost per sphere replaced by the first size's.
    paste -d ' ' "$dir/per_grain_$loop.txt" "$dir/lists_per_grain_$loop.txt" \
      "$dir0/per_grain_$loop.txt" "$dir0/lists_per_grain_$loop.txt" |
      awk -v g="$n" -v sp="$(cat "$dir/spheres")" -v g0="${SIZES[0]}" -v sp0="$(cat "$dir0/spheres")" \
        '{print ($1 - $2 + $4 * (g0 / sp0) * (sp / g)) / $3}' > "$dir/lists_at_first_$loop.txt"
    ns=$(awk -v n="$n" -v sp="$(cat "$dir/spheres")" '{print 1e9 * $1 * n / sp}' "$dir/per_grain_$loop.txt" | median)
    lists=$(awk -v n="$n" -v sp="$(cat "$dir/spheres")" '{print 1e9 * $1 * n / sp}' \
      "$dir/lists_per_grain_$loop.txt" | median)
    r=$(median < "$dir/ratios_$loop.txt")
    range=$(sort -g "$dir/ratios_$loop.txt" | awk 'NR == 1 {lo = $1} {hi = $1} END {printf "%.3f-%.3f", lo, hi}')
    printf '%8d %9d %16.1f %11.3f %13s %9.2f %15.3f\n' "$n" "$(cat "$dir/spheres")" "$ns" "$r" "$range" \
      "$lists" "$(median < "$dir/lists_at_first_$loop.txt")"
  done
done
echo "per-grain = loop time per grain and step / that of ${SIZES[0]} grains with the same loop in the same round"
echo "lists-at-first = the same, with the lists' time per sphere and step that of ${SIZES[0]} grains (median over the rounds)"
