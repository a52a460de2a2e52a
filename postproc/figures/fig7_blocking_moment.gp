# Fig. 7: mean blocking moment M_b [14]-[15] (column m_b) vs axial strain.
w = 700; h = 480
load figdir.'/common.gp'
set title 'mobilised average blocking moment'
set ylabel 'M_b'
B = band_of('m_b')
plot @B for [i=1:n] word(cases,i) using 'eps_a':'m_b' lt LT(i) lw curve_lw title TITLE(i)
