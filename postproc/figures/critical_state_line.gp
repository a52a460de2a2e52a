# The critical state line: void ratio e against p (log scale) at the critical state, one
# point per case of a series (CSV columns p, e, reached), and the fitted line
# e = e1 - lambda ln(p / 1 MPa) of each series (fdem_group_report: e1s, lambdas word lists,
# one per series; 'nan' for a series without a fit).
w = 800; h = 560
load figdir.'/common.gp'
set xlabel 'mean stress p (MPa)'
set ylabel 'void ratio e'
set logscale x
set xrange [*:*]
set key top right
set style data points
LINE(i, p) = real(word(e1s,i)) - real(word(lambdas,i)) * log(p)
plot for [i=1:n] word(cases,i) using (column('p')/1e6):(column('reached') > 0 ? column('e') : 1/0) \
       with points pt 7 lt LT(i) title TITLE(i), \
     for [i=1:n] word(cases,i) using (column('p')/1e6):(column('reached') > 0 ? 1/0 : column('e')) \
       with points pt 6 lt LT(i) notitle, \
     for [i=1:n] word(e1s,i) eq 'nan' ? 1/0 : LINE(i, x) with lines lt LT(i) notitle
