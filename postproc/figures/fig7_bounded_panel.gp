# Panel (b) of fig7_blocking_moment.gp (loaded by it with bounded=1): the bounded
# blocking moment, column m_b_bounded, per grain |Σ r×f_n| / Σ |r||f_n| in [0, 1].
eval PANEL(2, 2)
eval KEY_RIGHT
set title '(b) bounded: per grain |Σ r×f_n| / Σ |r||f_n|'
set ylabel 'M_b (bounded)'
B = band_of('m_b_bounded')
plot @B for [i=1:n] word(cases,i) using 'eps_a':'m_b_bounded' lt LT(i) lw curve_lw title TITLE(i) @K
unset multiplot
