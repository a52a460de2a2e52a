#!/usr/bin/env bash
# The log of in.biaxial (60 grains, eps_a = 0.001, 2 ranks): thermo columns under their
# names (LIGGGHTS cut c_cstress[1] to "cstress["), no "New thermo_style command" warning
# (a thermo_modify before a later thermo_style), a consolidation block in a few lines (the
# loop's commands not echoed, post no: 44 blocks once took 1700 lines). And the same
# consolidation.csv and shear.csv, byte for byte, as a copy of the scripts with the
# former thermo columns, echo and full post-run output: the log's form changes no bit.
# Environment: FOURIER_GEN, LIGGGHTS_FDEM, FDEM_SOURCE_DIR.
set -euo pipefail
W=$(mktemp -d "${TMPDIR:-/tmp}/fdem_log.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "test_readable_log: $*" >&2; exit 1; }
MPI=(mpirun -np 2)
[[ $(id -u) -eq 0 ]] && MPI+=(--allow-run-as-root)
"$FOURIER_GEN" pack --n 60 --d3 0.12 --seed 1 --out "$W/packing" > /dev/null
run() {  # SCRIPTS_DIR OUT
  "${MPI[@]}" "$LIGGGHTS_FDEM" -in "$1/in.biaxial" -var packing "$W/packing" -var out "$2" \
    -var target_strain 0.001 -log "$2.log" > "$2.screen" 2>&1 || { tail -20 "$2.screen"; fail "$1/in.biaxial failed"; }
}
run "$FDEM_SOURCE_DIR/input_scripts" "$W/new"
log=$W/new.log
! grep -q 'New thermo_style command' "$log" || fail "the thermo_style warning is back"
header() { grep -E "^ +Step +$1" "$log" | head -1 | tr -s ' ' | sed 's/^ //; s/ $//'; }
[[ $(header sxx) == "Step sxx syy s_error unbal contacts dtc" ]] || fail "consolidation thermo header: '$(header sxx)'"
[[ $(header eps_a) == "Step eps_a sxx syy q_p inertial dtc" ]] || fail "shear thermo header: '$(header eps_a)'"
! grep -E '^ +Step ' "$log" | grep -q '\[\|consolid' || fail "a column name cut to 8 characters"
# The consolidation: from its first block to "fdem: consolidated", lines per block.
awk '/^ +Step +sxx/ && !on {on = 1} on && /^Loop time/ {blocks++} on {lines++} /^fdem: consolidated/ {exit}
     END {printf "%d %d\n", blocks, lines}' "$log" > "$W/blocks"
read -r blocks lines < "$W/blocks"
[[ $blocks -ge 3 ]] || fail "only $blocks consolidation blocks"
(( lines <= 10 * blocks )) || fail "$lines log lines for $blocks consolidation blocks (more than 10 each)"
! awk '/^ +Step +sxx/ {on = 1} /^fdem: consolidated/ {on = 0} on && /^Pair  time/' "$log" | grep -q . ||
  fail "a consolidation block prints the full post-run statistics"

# The former log's form: c_/f_ columns, echo, full post-run output.
cp -r "$FDEM_SOURCE_DIR/input_scripts" "$W/former"
sed -i -e 's/^run ${consolidation_block} post no$/run ${consolidation_block}/' -e '/^echo none$/d' -e '/^echo log$/d' \
  -e 's/^thermo_style custom step v_sxx v_syy v_s_error v_unbal v_contacts c_dtc$/thermo_style custom step c_cstress[1] c_cstress[2] f_consolidate[5] c_cstress[11] c_cstress[10] c_dtc/' \
  "$W/former/in.fdem_consolidate"
sed -i 's/^thermo_style custom step v_eps_a v_sxx v_syy v_q_p v_inertial c_dtc$/thermo_style custom step f_shear[6] c_sstress[1] c_sstress[2] c_sstress[6] c_sstress[7] c_dtc/' \
  "$W/former/in.fdem_shear"
! diff -q "$W/former/in.fdem_consolidate" "$FDEM_SOURCE_DIR/input_scripts/in.fdem_consolidate" > /dev/null ||
  fail "the former consolidation script could not be made (the lines this test edits changed)"
! diff -q "$W/former/in.fdem_shear" "$FDEM_SOURCE_DIR/input_scripts/in.fdem_shear" > /dev/null ||
  fail "the former shear script could not be made (the lines this test edits changed)"
run "$W/former" "$W/former_run"
for f in consolidation.csv shear.csv; do
  cmp "$W/new/$f" "$W/former_run/$f" || fail "$f differs from the former scripts' run"
done
echo "test_readable_log: ok ($blocks blocks in $lines lines)"
