# Effective stress paths q against p (MPa), one curve per case: the undrained and cyclic
# cases of a case-list study (fdem_group_report); read from shear.csv's p and q columns.
w = 800; h = 560
load figdir.'/common.gp'
set xlabel 'mean stress p (MPa)'
set ylabel 'deviator q = ({/Symbol s}_{yy} - {/Symbol s}_{xx})/2 (MPa)'
set xrange [0:*]
set key top left
plot for [i=1:n] word(cases,i) using (column('p')/1e6):(column('q')/1e6) lt LT(i) lw curve_lw title TITLE(i)
