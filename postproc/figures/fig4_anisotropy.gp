# Fig. 4: contact-normal, normal-force and tangential-force anisotropies vs axial strain.
w = 1400; h = 420
load figdir.'/common.gp'
set multiplot layout 1,3
set title '(a) contact normal anisotropy'
set ylabel 'a_c'
plot for [i=1:n] word(cases,i) using 'eps_a':'a_c' title word(titles,i)
set title '(b) normal force anisotropy'
set ylabel 'a_n'
plot for [i=1:n] word(cases,i) using 'eps_a':'a_n' title word(titles,i)
set title '(c) tangential force anisotropy'
set ylabel 'a_t'
plot for [i=1:n] word(cases,i) using 'eps_a':'a_t' title word(titles,i)
unset multiplot
