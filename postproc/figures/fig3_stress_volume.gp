# Fig. 3: (a) stress ratio q/p and (b) volumetric strain ε_v (compression positive)
# vs axial strain, one curve per case; one key for both panels, right of them.
w = 1200; h = 420
load figdir.'/common.gp'
set multiplot
eval PANEL(1, 2)
unset key
set title '(a) stress ratio'
set ylabel 'q/p'
B = band_of('q_over_p')
plot @B for [i=1:n] word(cases,i) using 'eps_a':'q_over_p' lt LT(i) lw curve_lw title TITLE(i) @K
eval PANEL(2, 2)
eval KEY_RIGHT
set title '(b) volumetric strain (compression > 0)'
set ylabel '{/Symbol e}_v'
B = band_of('eps_v')
plot @B for [i=1:n] word(cases,i) using 'eps_a':'eps_v' lt LT(i) lw curve_lw title TITLE(i) @K
unset multiplot
