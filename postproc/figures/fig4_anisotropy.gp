# Fig. 4: contact-normal, normal-force and tangential-force anisotropies vs axial strain;
# one key for the three panels, right of them.
w = 1550; h = 420
key_width = 0.13
load figdir.'/common.gp'
set multiplot
eval PANEL(1, 3)
unset key
set title '(a) contact normal anisotropy'
set ylabel 'a_c'
B = band_of('a_c')
plot @B for [i=1:n] word(cases,i) using 'eps_a':'a_c' lt LT(i) lw curve_lw title TITLE(i) @K
eval PANEL(2, 3)
set title '(b) normal force anisotropy'
set ylabel 'a_n'
B = band_of('a_n')
plot @B for [i=1:n] word(cases,i) using 'eps_a':'a_n' lt LT(i) lw curve_lw title TITLE(i) @K
eval PANEL(3, 3)
eval KEY_RIGHT
set title '(c) tangential force anisotropy'
set ylabel 'a_t'
B = band_of('a_t')
plot @B for [i=1:n] word(cases,i) using 'eps_a':'a_t' lt LT(i) lw curve_lw title TITLE(i) @K
unset multiplot
