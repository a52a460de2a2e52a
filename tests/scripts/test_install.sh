#!/usr/bin/env bash
# cmake --install into a temporary prefix (CMakeLists.txt install rules): the executables
# in PREFIX/bin, the input scripts in PREFIX/share/fourierdem/input_scripts. The installed
# liggghts_fdem reports that folder (--version) and runs the installed in.biaxial from an
# empty folder on a 60-grain packing to eps_a = 0.001, named by its full path and by its
# bare name (looked up among the installed scripts).
# Environment: CMAKE_COMMAND, FDEM_BUILD_DIR.
set -euo pipefail
W=$(mktemp -d "${TMPDIR:-/tmp}/fdem_install.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "test_install: $*" >&2; exit 1; }
MPI=(mpirun -np 2)
[[ $(id -u) -eq 0 ]] && MPI+=(--allow-run-as-root)
"$CMAKE_COMMAND" --install "$FDEM_BUILD_DIR" --prefix "$W/prefix" > "$W/install.log" 2>&1 ||
  { cat "$W/install.log"; fail "cmake --install failed"; }
P=$W/prefix
for exe in fourier_gen liggghts_fdem fdem_reduce fdem_metrics fdem_case fdem_sweep fdem_study_report; do
  [[ -x $P/bin/$exe ]] || fail "$P/bin/$exe not installed"
done
S=$P/share/fourierdem/input_scripts
for f in in.biaxial in.biaxial_resume in.fdem_defaults in.fdem_setup in.fdem_consolidate in.fdem_shear \
         in.fdem_contact_model; do
  [[ -f $S/$f ]] || fail "$S/$f not installed"
done
[[ -f $P/share/fourierdem/figures/rose_diagram.gp ]] || fail "the figure scripts are not installed"
"$P/bin/liggghts_fdem" --version | grep -qx "input scripts: $S" || fail "--version does not name $S"
"$P/bin/fourier_gen" pack --n 60 --d3 0.12 --seed 1 --out "$W/packing" > /dev/null
mkdir "$W/elsewhere"
cd "$W/elsewhere"
"${MPI[@]}" "$P/bin/liggghts_fdem" -in "$S/in.biaxial" -var packing "$W/packing" -var out run \
  -var target_strain 0.001 -log "$W/full.log" > "$W/full.screen" 2>&1 ||
  { tail -20 "$W/full.screen"; fail "the installed in.biaxial failed"; }
[[ -s run/shear.csv ]] || fail "no run/shear.csv"
"${MPI[@]}" "$P/bin/liggghts_fdem" -in in.biaxial -var packing "$W/packing" -var out bare \
  -var target_strain 0.001 -log "$W/bare.log" > "$W/bare.screen" 2>&1 ||
  { tail -20 "$W/bare.screen"; fail "-in in.biaxial (the installed one) failed"; }
cmp -s run/shear.csv bare/shear.csv || fail "the two runs differ"
echo "test_install: ok"
