#!/usr/bin/env bash
# Consolidation: its cost and the sample it makes, today's settings against candidates.
# Per seed of SEEDS, the study's NGRAINS-grain D3 packing is consolidated to 1 MPa by
# bench/in.bench_prepare (exactly in.biaxial's consolidation) with the defaults and with
# each candidate's -var settings, in an order that rotates from seed to seed. Per run:
# the steps, the process's CPU seconds (user + system: on 1 rank the wall time of an
# idle machine, and unaffected by whatever else the machine runs), the elapsed seconds,
# the solid fraction (grain area / cell area) and the coordination 2·contacts/N at the
# end. Then per candidate the medians of the per-seed ratios candidate / defaults, the
# mean differences of solid fraction and coordination, and their largest |difference|.
# Usage: bench/bench_consolidation.sh [BUILD_DIR]   (default build)
#   env: SEEDS (default "1 2 3 4"), NGRAINS (2000), D3 (0.12),
#        CANDIDATES: NAME VALUE pairs, candidates separated by ';' (default
#        "servo_gain 50 servo_max_rate 5 servo_loose_rate 50")
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(cd "${1:-$ROOT/build}" && pwd)
SEEDS=${SEEDS:-1 2 3 4} NGRAINS=${NGRAINS:-2000} D3=${D3:-0.12}
IFS=';' read -r -a CANDS <<< "${CANDIDATES:-servo_gain 50 servo_max_rate 5 servo_loose_rate 50}"
for c in "${CANDS[@]}"; do
  read -r -a w <<< "$c"
  (( ${#w[@]} > 0 && ${#w[@]} % 2 == 0 )) ||
    { echo "bench_consolidation.sh: a candidate needs NAME VALUE pairs, got '$c'" >&2; exit 2; }
done
WORK=$(mktemp -d /tmp/fdem_bench_consolidation.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
MPI=(mpirun -np 1)
[[ $(id -u) -eq 0 ]] && MPI+=(--allow-run-as-root)

# consolidate PACKING OUT VARS...: prints "steps cpu_s elapsed_s solid_fraction coordination".
consolidate() {
  local packing=$1 out=$2; shift 2
  local times
  times=$( { TIMEFORMAT='%U %S %R'; time "${MPI[@]}" "$BUILD/liggghts_plugin/liggghts_fdem" \
    -in "$ROOT/bench/in.bench_prepare" -var scripts "$ROOT/input_scripts" -var packing "$packing" \
    -var out "$out" "$@" -log "$out.log" -screen none > /dev/null 2>&1; } 2>&1 ) ||
    { echo "bench_consolidation.sh: the consolidation failed ($out.log):" >&2; tail -3 "$out.log" >&2; exit 1; }
  local area
  area=$(awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "area") c = i; next} {s += $c} END {printf "%.17g", s}' \
    "$packing/grains.csv")
  awk -F, -v t="$times" -v area="$area" -v n="$NGRAINS" -v meta="$(tr -d ' \n' < "$packing/packing.json")" '
    NR == 1 {for (i = 1; i <= NF; i++) h[$i] = i; next} {last = $0}
    END {
      split(last, f, ",")
      match(meta, /"Lx":[0-9.eE+-]+/); lx = substr(meta, RSTART + 5, RLENGTH - 5)
      match(meta, /"Ly":[0-9.eE+-]+/); ly = substr(meta, RSTART + 5, RLENGTH - 5)
      split(t, s, " ")
      printf "%d %.2f %.2f %.5f %.4f\n", f[h["step"]], s[1] + s[2], s[3],
        area / (lx * ly * (1 - f[h["eps_v"]])), 2 * f[h["n_contacts"]] / n
    }' "$out/consolidation.csv"
}

# vars_of K: the -var arguments of setting K (0: the defaults, k: candidate k).
vars_of() {
  (( $1 == 0 )) && return 0
  local w k; read -r -a w <<< "${CANDS[$1 - 1]}"
  for ((k = 0; k < ${#w[@]}; k += 2)); do printf -- '-var\n%s\n%s\n' "${w[k]}" "${w[k + 1]}"; done
}

echo "consolidation of $NGRAINS grains, D3 = $D3, 1 rank: the defaults (0) against"
for k in "${!CANDS[@]}"; do echo "  ($((k + 1))) -var$(sed 's/^ */ /' <<< "${CANDS[k]}")"; done
printf '%-5s %-8s %7s %8s %9s %8s %7s\n' seed settings steps cpu_s elapsed_s phi Z
n_set=$(( ${#CANDS[@]} + 1 )) r=0
for seed in $SEEDS; do
  "$BUILD/fourier_gen/fourier_gen" pack --n "$NGRAINS" --d3 "$D3" --seed "$seed" --out "$WORK/p$seed" > /dev/null
  for ((j = 0; j < n_set; j++)); do
    which=$(( (j + r) % n_set ))
    mapfile -t vars < <(vars_of "$which")
    row=$(consolidate "$WORK/p$seed" "$WORK/run$which.$seed" "${vars[@]}")
    echo "$seed $row" >> "$WORK/set$which"
    printf '%-5s %-8s %7s %8s %9s %8s %7s\n' "$seed" "($which)" $row
    rm -rf "$WORK/run$which.$seed"
  done
  (( ++r )) || true
  rm -rf "$WORK/p$seed"
done
for ((k = 1; k < n_set; k++)); do
  sort -k1,1 "$WORK/set0" > "$WORK/a"; sort -k1,1 "$WORK/set$k" > "$WORK/b"
  join "$WORK/a" "$WORK/b" | awk -v k="$k" '
    function median(a, n,   i, j, t) {
      for (i = 2; i <= n; i++) for (j = i; j > 1 && a[j - 1] > a[j]; j--) { t = a[j]; a[j] = a[j - 1]; a[j - 1] = t }
      return n % 2 ? a[(n + 1) / 2] : 0.5 * (a[n / 2] + a[n / 2 + 1])
    }
    function absmax(m, v) { return (v < 0 ? -v : v) > m ? (v < 0 ? -v : v) : m }
    { n++; st[n] = $7 / $2; cpu[n] = $8 / $3; el[n] = $9 / $4
      dphi += $10 - $5; dz += ($11 - $6) / $6; mphi = absmax(mphi, $10 - $5); mz = absmax(mz, ($11 - $6) / $6) }
    END {
      printf "(%d) / (0), median over %d seeds: steps %.2f, CPU %.2f, elapsed %.2f; ", k, n,
        median(st, n), median(cpu, n), median(el, n)
      printf "solid fraction %+.4f (largest |difference| %.4f), coordination %+.1f %% (largest %.1f %%)\n",
        dphi / n, mphi, 100 * dz / n, 100 * mz
    }'
done
