# Fig. 3: (a) stress ratio q/p and (b) volumetric strain ε_v (compression positive)
# vs axial strain, one curve per case.
w = 1000; h = 420
load figdir.'/common.gp'
set multiplot layout 1,2
set title '(a) stress ratio'
set ylabel 'q/p'
plot for [i=1:n] word(cases,i) using 'eps_a':'q_over_p' title word(titles,i)
set title '(b) volumetric strain (compression > 0)'
set ylabel '{/Symbol e}_v'
set key bottom left
plot for [i=1:n] word(cases,i) using 'eps_a':'eps_v' title word(titles,i)
unset multiplot
