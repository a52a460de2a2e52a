# Shared settings of the study figures. Every figure script is called by
# fdem_study_report (or by hand) as
#   gnuplot -e "figdir='postproc/figures'; cases='A/run/shear.csv B/run/shear.csv'; \
#               titles='D3=0 D3=0.12'; out='docs/figures/x.png'" postproc/figures/x.gp
# Each script sets w, h (image size in pixels) before loading this file. `cases` and
# `titles` are space-separated word lists of equal length (no spaces inside a
# path or title); the CSVs are read by column name, so extra columns do not matter.
# Optional, for ensembles (several seeds per D3):
#   lts='1 1 2 2'   linetype of each curve (default: curve i has linetype i)
#   curve_lw=0.5    line width factor of the curves (thin lines for individual seeds)
#   band=1          every CSV is a mean curve with a COLUMN_se column per COLUMN (written
#                   by fdem_study_report): a ± one standard error band under each curve,
#                   named in the key by band_note (e.g. '± 1 SE (4 seeds)')
# A title '-' leaves the curve out of the key (one key entry per D3 for many seeds).
set datafile separator ','
set terminal pngcairo size w,h enhanced font 'DejaVu Sans,11' linewidth 1.5
set output out
set grid lc rgb '#dddddd'
set key top right samplen 2 spacing 1.1
set xlabel 'axial strain {/Symbol e}_a'
# The strain axis ends where the data end (0.30, not the next tic at 0.35).
set xrange [0:*]
set autoscale xfixmax
set style data lines
n = words(cases)
# Colours readable on white, in D3 order (the report lists the main series first).
set linetype 1 lc rgb '#000000'
set linetype 2 lc rgb '#1f77b4'
set linetype 3 lc rgb '#2ca02c'
set linetype 4 lc rgb '#ff7f0e'
set linetype 5 lc rgb '#d62728'
set linetype 6 lc rgb '#9467bd' dt 2
set linetype 7 lc rgb '#8c564b' dt 4
set linetype 8 lc rgb '#e377c2' dt 3
if (!exists('band')) band = 0
if (!exists('curve_lw')) curve_lw = 1
LT(i) = exists('lts') ? int(word(lts,i)) : i
TITLE(i) = word(titles,i) eq '-' ? '' : word(titles,i)
if (!exists('band_note')) band_note = '± 1 SE'
# The band of column c as the start of a plot command, and the key entry that says what
# the bands are as its end: B = band_of('q_over_p'); plot @B ... title TITLE(i) @K
band_of(c) = band ? sprintf("for [i=1:n] word(cases,i) using 'eps_a':(column('%s')-column('%s_se')):(column('%s')+column('%s_se')) with filledcurves fs transparent solid 0.2 noborder lt LT(i) notitle, ", c, c, c, c) : ''
K = band ? ", keyentry with filledcurves fs transparent solid 0.3 noborder lc rgb '#808080' title band_note" : ''
# Figures of np panels side by side with one key for all, in a column right of the last
# panel (a key inside a panel covers its curves): `eval PANEL(i, np)` before panel i's
# plot, `eval KEY_RIGHT` before the last one's, `unset key` before the others
# (key_width: the key column's share of the width, set before loading this file).
if (!exists('key_width')) key_width = 0.2
PANEL(i, np) = sprintf("set lmargin at screen %.4f; set rmargin at screen %.4f; set tmargin at screen 0.88; set bmargin at screen 0.15", 0.07 + (i - 1) * (1 - key_width) / np, i * (1 - key_width) / np - 0.015)
KEY_RIGHT = sprintf("set key at screen %.4f, screen 0.88 left top Left reverse samplen 2 spacing 1.1", 1 - key_width + 0.01)
