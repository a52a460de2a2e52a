# Cyclic loading: (a) the loops q against axial strain, (b) the stress path q against p,
# one curve per case (fdem_group_report draws the first seed of each cyclic case).
w = 1200; h = 420
load figdir.'/common.gp'
set multiplot
eval PANEL(1, 2)
unset key
set title '(a) loops'
set xrange [*:*]
set ylabel 'q (MPa)'
plot for [i=1:n] word(cases,i) using 'eps_a':(column('q')/1e6) lt LT(i) lw curve_lw title TITLE(i)
eval PANEL(2, 2)
eval KEY_RIGHT
set title '(b) stress path'
set xlabel 'p (MPa)'
set xrange [0:*]
plot for [i=1:n] word(cases,i) using (column('p')/1e6):(column('q')/1e6) lt LT(i) lw curve_lw title TITLE(i)
unset multiplot
