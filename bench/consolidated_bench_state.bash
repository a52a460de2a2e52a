# Sourced (bash) by the shear benchmarks that start from one consolidated sample
# (bench_job_binding.sh, bench_neighbor_trigger.sh), from the project's root, with BUILD
# and NGRAINS set: packs NGRAINS grains of D3 = 0.12 (seed 1) into a temporary WORK
# folder, removed at exit, and consolidates them to 1 MPa (bench/in.bench_prepare):
# WORK/consolidated.restart. Sets DRIVER, WORK, MPI (1 rank) and DT, the time step of the
# consolidation.
DRIVER=$BUILD/liggghts_plugin/liggghts_fdem
WORK=$(mktemp -d /tmp/fdem_bench_state.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
MPI=(mpirun -np 1)
[[ $(id -u) -eq 0 ]] && MPI+=(--allow-run-as-root)
"$BUILD/fourier_gen/fourier_gen" pack --n "$NGRAINS" --d3 0.12 --seed 1 --out "$WORK/packing" > /dev/null
"${MPI[@]}" "$DRIVER" -in bench/in.bench_prepare -var packing "$WORK/packing" -var out "$WORK" \
  -log "$WORK/prepare.log" -screen none > /dev/null
DT=$(grep -m1 '^BENCH dt' "$WORK/prepare.log" | awk '{print $3}')
