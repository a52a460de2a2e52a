#!/usr/bin/env bash
# The log of in.biaxial (60 grains, eps_a = 0.001, 2 ranks): thermo columns under their
# names (LIGGGHTS cut c_cstress[1] to "cstress["), no "New thermo_style command" warning
# (a thermo_modify before a later thermo_style), a consolidation block in one line
# (fdem/run_blocks: 44 blocks once took 1700 lines), the blocks' whole output in
# out/consolidation.log, and a consolidation that does not converge an error in the main
# log. And the same consolidation.csv and shear.csv, byte for byte, as a copy of the
# scripts with the former thermo columns and a loop of `run` commands: the log's form
# changes no bit.
# Environment: FOURIER_GEN, LIGGGHTS_FDEM, FDEM_SOURCE_DIR.
set -euo pipefail
W=$(mktemp -d "${TMPDIR:-/tmp}/fdem_log.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "test_readable_log: $*" >&2; exit 1; }
MPI=(mpirun -np 2)
[[ $(id -u) -eq 0 ]] && MPI+=(--allow-run-as-root)
"$FOURIER_GEN" pack --n 60 --d3 0.12 --seed 1 --out "$W/packing" > /dev/null
# tol_creep 0: the former loop of `run` commands below has no steadiness condition.
run() {  # SCRIPTS_DIR OUT
  "${MPI[@]}" "$LIGGGHTS_FDEM" -in "$1/in.biaxial" -var packing "$W/packing" -var out "$2" \
    -var target_strain 0.001 -var tol_creep 0 -log "$2.log" > "$2.screen" 2>&1 || { tail -20 "$2.screen"; fail "$1/in.biaxial failed"; }
}
run "$FDEM_SOURCE_DIR/input_scripts" "$W/new"
log=$W/new.log
! grep -q 'New thermo_style command' "$log" || fail "the thermo_style warning is back"
header() { grep -E "^ +(block +)?Step +$1" "$log" | head -1 | tr -s ' ' | sed 's/^ //; s/ $//'; }
[[ $(header sxx) == "block Step sxx syy s_error unbal contacts dtc" ]] || fail "consolidation thermo header: '$(header sxx)'"
[[ $(header eps_a) == "Step eps_a sxx syy q_p inertial dtc" ]] || fail "shear thermo header: '$(header eps_a)'"
! grep -E '^ +(block +)?Step ' "$log" | grep -q '\[\|consolid' || fail "a column name cut to 8 characters"
# The consolidation: from fdem/run_blocks's first line to its last, a line per block.
awk '/^fdem\/run_blocks: blocks of/ {on = 1; next} on && /^fdem\/run_blocks: v_converged is non-zero/ {exit}
     on && /^ +block +Step/ {header++; next} on && /^ +[0-9]+ +[0-9]+ / {blocks++; next} on {other++}
     END {printf "%d %d %d\n", header, blocks, other}' "$log" > "$W/blocks"
read -r headers blocks other < "$W/blocks"
[[ $headers -eq 1 && $blocks -ge 3 && $other -eq 0 ]] ||
  fail "consolidation in the log: $headers headers, $blocks block lines, $other other lines (want 1, >= 3, 0)"
[[ $(grep -c '^Loop time' "$W/new/consolidation.log") -eq $blocks ]] ||
  fail "out/consolidation.log does not hold the $blocks blocks' output"
# Not converged: an error in the main log, naming the side log, and a failed run.
if "${MPI[@]}" "$LIGGGHTS_FDEM" -in "$FDEM_SOURCE_DIR/input_scripts/in.biaxial" -var packing "$W/packing" \
    -var out "$W/short" -var consolidation_max_blocks 2 -log "$W/short.log" > "$W/short.screen" 2>&1; then
  fail "a consolidation stopped after 2 blocks ended with exit 0"
fi
grep -q "^ERROR: fdem/run_blocks: did not converge: v_converged is still 0 or v_eps_v_consolidation not steady after 2 blocks .*$W/short/consolidation.log" \
  "$W/short.log" || fail "no 'did not converge' error in the main log: $(tail -3 "$W/short.log")"

# The former log's form: c_/f_ columns, echo, full post-run output.
cp -r "$FDEM_SOURCE_DIR/input_scripts" "$W/former"
awk '/^fdem\/run_blocks / {
       print "variable block loop ${consolidation_max_blocks}"; print "label consolidation_loop"
       print "run ${consolidation_block}"; print "if \"${converged} == 1\" then \"jump SELF consolidation_done\""
       print "next block"; print "jump SELF consolidation_loop"; print "label consolidation_done"; getline; next}
     {print}' "$FDEM_SOURCE_DIR/input_scripts/in.fdem_consolidate" > "$W/former/in.fdem_consolidate"
sed -i -e 's/^thermo_style custom step v_sxx v_syy v_s_error v_unbal v_contacts c_dtc$/thermo_style custom step c_cstress[1] c_cstress[2] f_consolidate[5] c_cstress[11] c_cstress[10] c_dtc/' \
  "$W/former/in.fdem_consolidate"
sed -i 's/^thermo_style custom step v_eps_a v_sxx v_syy v_q_p v_inertial c_dtc$/thermo_style custom step f_shear[6] c_sstress[1] c_sstress[2] c_sstress[6] c_sstress[7] c_dtc/' \
  "$W/former/in.fdem_shear"
grep -q '^label consolidation_loop$' "$W/former/in.fdem_consolidate" &&
  ! diff -q "$W/former/in.fdem_consolidate" "$FDEM_SOURCE_DIR/input_scripts/in.fdem_consolidate" > /dev/null ||
  fail "the former consolidation script could not be made (the lines this test edits changed)"
! diff -q "$W/former/in.fdem_shear" "$FDEM_SOURCE_DIR/input_scripts/in.fdem_shear" > /dev/null ||
  fail "the former shear script could not be made (the lines this test edits changed)"
run "$W/former" "$W/former_run"
for f in consolidation.csv shear.csv; do
  cmp "$W/new/$f" "$W/former_run/$f" || fail "$f differs from the former scripts' run"
done
echo "test_readable_log: ok ($blocks consolidation blocks, a line each)"
