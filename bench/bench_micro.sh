#!/usr/bin/env bash
# Cost of the micromechanics computes (compute fdem/micro with fix fdem/rotation) against
# the cost of a time step, on a ~2000-grain dimer sample compressed to contact.
# Usage: bench/bench_micro.sh [BUILD_DIR] [NP]
# Prints the time per step without and with the computes evaluated every step, the cost
# of one evaluation in time steps, and the overhead at the default interval of in.biaxial
# (output_every). Needs the plugin and tests/plugin's fdem_make_test_packing.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
build=${1:-build}
np=${2:-2}
src=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$build" && pwd)
interval=$(awk '$2 == "output_every" {print $4}' "$src/input_scripts/in.fdem_defaults")
work=$(mktemp -d /tmp/fdem_bench_micro.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$build/tests/plugin/fdem_make_test_packing" pack 45 45 1 > /dev/null

steps=${BENCH_STEPS:-2000}
compress=${BENCH_COMPRESS_STEPS:-30000}
cat > in.bench <<IN
variable scripts index $src/input_scripts
include \${scripts}/in.fdem_defaults
include \${scripts}/in.fdem_setup
# Compress isotropically until the grains are in contact (no equilibrium needed: the
# cost of the computes depends on the number of contacts, not on equilibrium).
compute cstress all fdem/stress
fix damp all fdem/damping alpha 0.7
# The lattice has gaps: a fast servo closes them within the compression steps.
fix press all fdem/biaxial stress cstress x stress \${pressure} y stress \${pressure} &
    every \${stress_every} gain 200 max_rate 20
thermo_style custom step c_cstress[4] c_cstress[10]
thermo $compress
run $compress
fix mat_mu all property/global coefficientFriction peratomtypepair 1 \${mu_shear}
fix rot all fdem/rotation \${stress_every}
compute micro all fdem/micro rotation rot
thermo $steps
run $steps
print "BENCH_BASE_START"
run $steps
print "BENCH_BASE_END"
fix csv all fdem/csv 1 micro_every_step.csv a_c c_micro[3]
run $steps
print "BENCH_MICRO_END"
IN
mpirun --allow-run-as-root -np "$np" "$build/liggghts_plugin/liggghts_fdem" -in in.bench -var packing pack -var out out > log.txt 2>&1 || {
  tail -30 log.txt >&2; exit 1; }
# Loop times of the last two runs: without, then with the computes every step.
mapfile -t loops < <(grep -a '^Loop time' log.txt | awk '{print $4}' | tail -2)
contacts=$(awk 'NF == 3 && $1 ~ /^[0-9]+$/ && $3 ~ /^[0-9]+$/ {n = $3} END {print n}' log.txt)
python3 - "${loops[0]}" "${loops[1]}" "$steps" "$interval" "$contacts" "$np" <<'PY'
import sys
base, micro, steps, interval, contacts, np = map(float, sys.argv[1:7])
per_step = base / steps
per_eval = (micro - base) / steps
print(f"grains 2025, contacts {contacts:.0f}, ranks {np:.0f}")
print(f"time step without computes   {per_step*1e3:.3f} ms")
print(f"one evaluation of the computes {per_eval*1e3:.3f} ms = {per_eval/per_step:.2f} time steps")
print(f"overhead at interval {interval:.0f} (output_every): {100*per_eval/per_step/interval:.3f} %")
print(f"smallest interval under 5 %: {per_eval/per_step/0.05:.0f} steps")
PY
