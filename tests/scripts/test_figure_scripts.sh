#!/usr/bin/env bash
# The study's figure scripts (postproc/figures/*.gp) on mean curves that end at
# eps_a = 0.30000004 (as the study's do), with bands: the strain axis ends with the data
# (it ran to the next tic, 0.35), and gnuplot draws every figure without a warning
# (a missing column, a bad key entry). Fig. 7 with its bounded panel. Needs gnuplot.
# Environment: FDEM_SOURCE_DIR.
set -euo pipefail
W=$(mktemp -d "${TMPDIR:-/tmp}/fdem_figs.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "test_figure_scripts: $*" >&2; exit 1; }
cols="q_over_p eps_v a_c a_n a_t m_b m_b_bounded rotation_mobility"
for k in 1 2; do
  awk -v k="$k" -v cols="$cols" 'BEGIN {
    n = split(cols, c, " "); h = "eps_a,n"; for (j = 1; j <= n; ++j) h = h "," c[j] "," c[j] "_se"; print h
    for (i = 0; i <= 100; ++i) { e = (i < 100) ? 0.003 * i : 0.3000000397; r = sprintf("%.10g,4", e)
      for (j = 1; j <= n; ++j) r = r "," (0.1 * k + e * j / 10) "," 0.01; print r } }' > "$W/mean_$k.csv"
done
for fig in fig3_stress_volume fig4_anisotropy fig7_blocking_moment fig8_rotation_mobility; do
  gnuplot -e "figdir='$FDEM_SOURCE_DIR/postproc/figures'; cases='$W/mean_1.csv $W/mean_2.csv'; titles='D_3=0 D_3=0.12'; band=1; bounded=1; lts='1 2'; band_note='± 1 SE (4 seeds)'; out='$W/$fig.png'" \
    "$FDEM_SOURCE_DIR/postproc/figures/$fig.gp" -e "set print '$W/$fig.out'; print GPVAL_X_MAX" 2> "$W/$fig.err" ||
    { cat "$W/$fig.err"; fail "$fig failed"; }
  [[ ! -s $W/$fig.err ]] || { cat "$W/$fig.err"; fail "$fig: gnuplot warned"; }
  [[ -s $W/$fig.png ]] || fail "$fig: no image"
  xmax=$(tail -1 "$W/$fig.out")
  awk -v x="$xmax" 'BEGIN { exit !(x > 0.2999 && x < 0.301) }' || fail "$fig: the strain axis ends at $xmax, not at the data's 0.30"
done
echo "test_figure_scripts: ok"
