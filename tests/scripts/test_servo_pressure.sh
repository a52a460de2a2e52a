#!/usr/bin/env bash
# The shear servo keeps its loop gain at any confining pressure: the sample's modulus
# over the pressure, E/p, grows as the pressure falls, so a fixed gain that is stable at
# 1 MPa oscillates at 0.3 MPa (100 discs: fix fdem/biaxial stopped the run 34 steps into
# the shear). The default gain is 48/dt_safety x pressure/1 MPa (in.fdem_defaults; at the
# default dt_safety 0.3): 48 /s at 0.3 MPa, where the shear runs; 160 /s at 1 MPa; and the
# 1 MPa gain held fixed at 0.3 MPa oscillates, so the test can tell the two apart.
# Environment: FOURIER_GEN, LIGGGHTS_FDEM, FDEM_SOURCE_DIR.
set -euo pipefail
W=$(mktemp -d "${TMPDIR:-/tmp}/fdem_servo_p.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "test_servo_pressure: $*" >&2; exit 1; }
"$FOURIER_GEN" pack --n 100 --d3 0 --seed 1 --out "$W/packing" > /dev/null
run() {  # NAME PRESSURE [extra -var pairs]
  local name=$1 p=$2; shift 2
  "$LIGGGHTS_FDEM" -in "$FDEM_SOURCE_DIR/input_scripts/in.biaxial" -var packing "$W/packing" -var out "$W/$name" \
    -var target_strain 0.01 -var pressure "$p" -var dump_every 0 "$@" -log "$W/$name.log" -screen none
}
gain_of() { grep '^fix shear all fdem/biaxial ' "$W/$1.log" | grep -o ' gain [0-9][0-9.e+-]*' | tail -1 | awk '{print $2}'; }
run low 3e5 || fail "the shear at 0.3 MPa failed: $(grep -m1 ERROR "$W/low.log")"
[[ $(gain_of low) == 48 ]] || fail "gain at 0.3 MPa: '$(gain_of low)', want 48"
run one 1e6 || fail "the shear at 1 MPa failed: $(grep -m1 ERROR "$W/one.log")"
[[ $(gain_of one) == 160 ]] || fail "gain at 1 MPa: '$(gain_of one)', want 160"
if run fixed 3e5 -var servo_gain_shear 160; then fail "the fixed gain 160 at 0.3 MPa did not oscillate"; fi
grep -q "ERROR: fix fdem/biaxial: the servo of sigma_xx oscillates" "$W/fixed.log" ||
  fail "the fixed gain at 0.3 MPa failed otherwise: $(grep -m1 ERROR "$W/fixed.log")"
echo "test_servo_pressure: ok (0.3 MPa: gain 48 runs, 160 oscillates; 1 MPa: 160)"
