#!/usr/bin/env bash
# Where a step of the biaxial job goes: perf samples of the shear stage (bench/in.bench_plugin,
# project styles on) grouped into the pair style (contact forces), the integrator of the
# grains (fix multisphere: sphere positions and velocities from the bodies, force and
# torque sums, quaternion updates, its virial; or fix fdem/rigid2d, fdem/nve/disc), the
# project's other styles, neighbour lists,
# communication and the rest. Prints one row per (grains, ranks) case, as percentages of
# all samples, and the largest possible speed-up of a step whose
# rigid-body integration cost nothing: 1 / (1 - integrator share). With several ranks the
# shares are the mean over the ranks (time a rank waits in MPI counts as comm).
# INTEGRATOR=rigid2d|multisphere|spheres: the integrator (default: the input scripts'
# auto, i.e. rigid2d for clumps). PRESHEAR=STEPS: the profiled steps start from the
# consolidated sample sheared for STEPS steps first (2 ranks, as bench_plugin.sh
# PRESHEAR=), in the flow where the lists are rebuilt every few tens of steps, not from
# the quiet start of the shear.
# Usage: bench/profile_step.sh [BUILD_DIR] [GRAIN_COUNTS] [RANK_COUNTS] [STEPS] [D3]
#   e.g. bench/profile_step.sh build "200 2000" "1 2" 1500 0.12   (needs perf)
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
GRAINS=${2:-"200 2000"}
RANKS=${3:-"1 2"}
STEPS=${4:-1500}
D3=${5:-0.12}
DRIVER="$BUILD/liggghts_plugin/liggghts_fdem"
GEN=${FOURIER_GEN:-$BUILD/fourier_gen/fourier_gen}
command -v perf > /dev/null || { echo "profile_step.sh: needs perf (linux-perf)" >&2; exit 1; }
WORK=$(mktemp -d /tmp/fdem_profile.XXXXXX)
[[ ${KEEP:-0} -eq 1 ]] || trap 'rm -rf "$WORK"' EXIT
MPI=(mpirun --oversubscribe)
[[ $(id -u) -eq 0 ]] && MPI+=(--allow-run-as-root)

# Symbol groups, first match wins, on perf report --sort dso,symbol lines
# ("pct% library [.] name"; Open MPI's libraries have no symbols: matched by library).
classify() {
  awk '
    /^#/ || NF < 3 { next }
    { pct = $1; sub(/%/, "", pct); name = $0
      g = "other"
      if (name ~ /PairStyles::|ContactModels::|Pair::ev_tally|PairGranFdem::/) g = "pair"
      else if (name ~ /Multisphere|MathExtra::|Fix::v_tally|FixFdemRigid2d|FixFdemNveDisc/) g = "integrator"
      else if (name ~ /Neighbor::|near_atoms_above|sort_into_bin_rows/) g = "neighbour"
      else if (name ~ /Fdem|fdem::|nearbyint/) g = "project"
      else if (name ~ /Comm|pack_comm|unpack_comm|pack_reverse|unpack_reverse|libopen-pal|libopen-rte|libmpi|mca_|ompi_|opal_|MPI/) g = "comm"
      share[g] += pct }
    END { print share["pair"] + 0, share["integrator"] + 0, share["project"] + 0,
          share["neighbour"] + 0, share["comm"] + 0, share["other"] + 0 }'
}
# Mean of classify's columns over the ranks, then the best gain.
mean_row() {
  awk '{ for (c = 1; c <= NF; ++c) sum[c] += $c; ++rows }
    END { for (c = 1; c <= 6; ++c) m[c] = sum[c] / rows
          printf "%6.1f %11.1f %7.1f %9.1f %6.1f %6.1f %9.2f\n", m[1], m[2], m[3], m[4], m[5], m[6],
                 1 / (1 - m[2] / 100) }'
}

printf '%6s %5s %6s %11s %7s %9s %6s %6s %9s\n' grains ranks pair% integrator% project% \
  neighbour% comm% other% best-gain
for n in $GRAINS; do
  "$GEN" pack --n "$n" --d3 "$D3" --seed 1 --out "$WORK/packing$n" > /dev/null
  mkdir -p "$WORK/prep$n"
  "${MPI[@]}" -np 2 "$DRIVER" -in bench/in.bench_prepare -var packing "$WORK/packing$n" \
    -var out "$WORK/prep$n" ${INTEGRATOR:+-var integrator "$INTEGRATOR"} -log "$WORK/prepare$n.log" \
    -screen none > /dev/null
  dt=$(grep -m1 '^BENCH dt' "$WORK/prepare$n.log" | awk '{print $3}')
  from=$WORK/prep$n/consolidated.restart
  if [[ -n ${PRESHEAR:-} ]]; then
    "${MPI[@]}" -np 2 "$DRIVER" -in bench/in.bench_plugin -var resume "$from" -var out "$WORK/prep$n" \
      -var dt "$dt" -var stage shear -var styles 1 -var steps "$PRESHEAR" -var save_state 1 \
      -var state_file "$WORK/prep$n/presheared.restart" -log "$WORK/preshear$n.log" -screen none > /dev/null
    from=$WORK/prep$n/presheared.restart
  fi
  for np in $RANKS; do
    data="$WORK/perf_${n}_$np"
    # One perf per rank; OMPI_COMM_WORLD_RANK names its file.
    "${MPI[@]}" -np "$np" bash -c 'exec perf record -q -o "$0.$OMPI_COMM_WORLD_RANK" -- "$@"' \
      "$data" "$DRIVER" -in bench/in.bench_plugin -var resume "$from" \
      -var out "$WORK/prep$n" -var dt "$dt" -var stage shear -var styles 1 -var steps "$STEPS" \
      -log "$WORK/run_${n}_$np.log" -screen none > /dev/null 2>&1
    printf '%6d %5d ' "$n" "$np"
    for f in "$data".*; do
      perf report -i "$f" --stdio --no-children --sort dso,symbol -g none 2>/dev/null | classify
    done | mean_row
  done
done
echo "best-gain: steps/s of a step whose rigid-body integration took no time, over today's."
