#!/usr/bin/env bash
# The machine's load latency against the working-set size (bench/memory_latency.cpp): a
# random chase of dependent loads over 0.25-256 MB, the median of ROUNDS rounds (default
# 3) per size. The jumps show where a working set leaves the L2 and the L3 cache; compare
# them with the per-atom data of a sample (LAMMPS's "Memory usage per processor" in the
# run's log). Run it on an otherwise idle machine.
# Usage: bench/bench_memory_latency.sh [BUILD_DIR] [ROUNDS]
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build} ROUNDS=${2:-3}
TOOL=$BUILD/bench/fdem_memory_latency
[[ -x $TOOL ]] || { echo "bench_memory_latency.sh: $TOOL missing (build first: bash scripts/build.sh)" >&2; exit 1; }
echo "load latency, random chase, median of $ROUNDS rounds; $(nproc) cores"
"$TOOL" "$ROUNDS"
