#!/usr/bin/env bash
# Benchmark of `fourier_gen pack` (docs/formats.md "Packing folder"): a study-size sample
# (default 2500 grains, D3 = 0.12) including ODEC and all output files, pinned to one
# core. Prints wall and CPU time, peak memory, solid fraction, per-cell fill and the r0
# histogram, then verifies the sample with `fourier_gen check` (exact overlap test).
# Usage: bench/bench_pack.sh [BUILD_DIR] [N] [D3]
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
BUILD=${1:-build}
N=${2:-2500}
D3=${3:-0.12}
EXE="$BUILD/fourier_gen/fourier_gen"
[[ -x "$EXE" ]] || { echo "bench_pack: $EXE not found (build the fourier_gen target first)" >&2; exit 1; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
PIN=()
command -v taskset >/dev/null && PIN=(taskset -c 0)

/usr/bin/time -v -o "$TMP/time.txt" "${PIN[@]}" "$EXE" pack --n "$N" --d3 "$D3" --seed 3 --out "$TMP/packing" \
  > "$TMP/pack.txt"
wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$TMP/time.txt")
user=$(sed -n 's/.*User time (seconds): //p' "$TMP/time.txt")
sys=$(sed -n 's/.*System time (seconds): //p' "$TMP/time.txt")
rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$TMP/time.txt")
echo "== fourier_gen pack --n $N --d3 $D3 --seed 3 (one core: ${PIN[*]:-not pinned}) =="
cat "$TMP/pack.txt"
echo "wall time: $wall (m:ss)   CPU time: user $user s + sys $sys s   (target: < 10 s)"
echo "peak memory (max RSS): $((rss / 1024)) MB"
echo "load average while running: $(cut -d' ' -f1-3 /proc/loadavg) (wall > CPU time means other jobs shared the core)"
echo "output folder size: $(du -sh "$TMP/packing" | cut -f1)"
echo "== fourier_gen check =="
/usr/bin/time -f "check wall time: %e s, max RSS %M KB" "$EXE" check "$TMP/packing"
