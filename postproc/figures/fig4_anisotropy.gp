# Fig. 4: contact-normal, normal-force and tangential-force anisotropies vs axial strain.
w = 1400; h = 420
load figdir.'/common.gp'
set multiplot layout 1,3
set title '(a) contact normal anisotropy'
set ylabel 'a_c'
B = band_of('a_c')
plot @B for [i=1:n] word(cases,i) using 'eps_a':'a_c' lt LT(i) lw curve_lw title TITLE(i)
set title '(b) normal force anisotropy'
set ylabel 'a_n'
B = band_of('a_n')
plot @B for [i=1:n] word(cases,i) using 'eps_a':'a_n' lt LT(i) lw curve_lw title TITLE(i)
set title '(c) tangential force anisotropy'
set ylabel 'a_t'
B = band_of('a_t')
plot @B for [i=1:n] word(cases,i) using 'eps_a':'a_t' lt LT(i) lw curve_lw title TITLE(i)
unset multiplot
