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
#                   by fdem_study_report): a ± one standard error band under each curve
# A title '-' leaves the curve out of the key (one key entry per D3 for many seeds).
set datafile separator ','
set terminal pngcairo size w,h enhanced font 'DejaVu Sans,11' linewidth 1.5
set output out
set grid lc rgb '#dddddd'
set key top right samplen 2 spacing 1.1
set xlabel 'axial strain {/Symbol e}_a'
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
# The band of column c as the start of a plot command: B = band_of('q_over_p'); plot @B ...
band_of(c) = band ? sprintf("for [i=1:n] word(cases,i) using 'eps_a':(column('%s')-column('%s_se')):(column('%s')+column('%s_se')) with filledcurves fs transparent solid 0.2 noborder lt LT(i) notitle, ", c, c, c, c) : ''
