# Fig. 5: stress–force–fabric check for one case (the first word of `cases`):
# q/p from the stress against ½(a_c + a_n + a_t) [13], and the three contributions.
w = 700; h = 480
load figdir.'/common.gp'
f = word(cases,1)
set title 'stress–force–fabric, '.word(titles,1)
set ylabel 'q/p and contributions'
set key top right
plot f using 'eps_a':'q_over_p' lw 2.5 lc rgb 'black' title 'q/p (Love–Weber stress)', \
     f using 'eps_a':(0.5*(column('a_c')+column('a_n')+column('a_t'))) dt 2 lw 2 \
       lc rgb 'red' title '½(a_c+a_n+a_t)', \
     f using 'eps_a':(0.5*column('a_c')) title '½a_c', \
     f using 'eps_a':(0.5*column('a_n')) title '½a_n', \
     f using 'eps_a':(0.5*column('a_t')) title '½a_t'
