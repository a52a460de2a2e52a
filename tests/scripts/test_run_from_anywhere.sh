#!/usr/bin/env bash
# in.biaxial started from another folder (docs/liggghts_fdem.md): liggghts_fdem takes the
# scripts folder from the -in path, so a 60-grain packing consolidates and shears to
# eps_a = 0.001 from an empty temporary folder, into an output folder whose parents do not
# exist (-var out a/b/c, created). `-var scripts DIR` still wins over the -in folder; an
# output folder that cannot be created is refused by name before LIGGGHTS starts.
# Environment: FOURIER_GEN, LIGGGHTS_FDEM (executables), FDEM_SOURCE_DIR.
set -euo pipefail
W=$(mktemp -d "${TMPDIR:-/tmp}/fdem_anywhere.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "test_run_from_anywhere: $*" >&2; exit 1; }
MPI=(mpirun -np 2)
[[ $(id -u) -eq 0 ]] && MPI+=(--allow-run-as-root)
"$FOURIER_GEN" pack --n 60 --d3 0.12 --seed 1 --out "$W/packing" > /dev/null
mkdir "$W/elsewhere"
cd "$W/elsewhere"

# 1. From another folder, absolute -in, out with missing parents.
"${MPI[@]}" "$LIGGGHTS_FDEM" -in "$FDEM_SOURCE_DIR/input_scripts/in.biaxial" -var packing "$W/packing" \
  -var out a/b/c -var target_strain 0.001 -log "$W/run.log" > "$W/run.screen" 2>&1 ||
  { tail -20 "$W/run.screen"; fail "in.biaxial from $W/elsewhere failed"; }
[[ -s a/b/c/shear.csv && -s a/b/c/consolidation.csv ]] || fail "no a/b/c/shear.csv"
grep -q '^fdem: shear done' "$W/run.log" || fail "the shear did not finish"

# 2. -var scripts is an override: a folder without the includes is the one LIGGGHTS opens.
if "${MPI[@]}" "$LIGGGHTS_FDEM" -in "$FDEM_SOURCE_DIR/input_scripts/in.biaxial" -var packing "$W/packing" \
     -var out o2 -var scripts "$W/no_scripts" -log none > "$W/override.screen" 2>&1; then
  fail "-var scripts $W/no_scripts ran"
fi
grep -q "Cannot open input script $W/no_scripts/in.fdem_defaults" "$W/override.screen" ||
  { cat "$W/override.screen"; fail "-var scripts was not used"; }

# 3. An output folder that cannot be created: refused by name, nothing run.
touch a_file
if "${MPI[@]}" "$LIGGGHTS_FDEM" -in "$FDEM_SOURCE_DIR/input_scripts/in.biaxial" -var packing "$W/packing" \
     -var out a_file/run -log none > "$W/refused.screen" 2>&1; then
  fail "-var out a_file/run ran"
fi
grep -q "liggghts_fdem: cannot create the output folder 'a_file/run' (-var out)" "$W/refused.screen" ||
  { cat "$W/refused.screen"; fail "no clear refusal"; }
! grep -q "MPI_ABORT\|LIGGGHTS (Version" "$W/refused.screen" || fail "LIGGGHTS started although out cannot be created"
echo "test_run_from_anywhere: ok"
