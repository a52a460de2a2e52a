# Fig. 7: mean blocking moment M_b [14]-[15] (column m_b) vs axial strain, and with
# bounded=1 (every CSV has the column m_b_bounded) a second panel with the bounded form,
# per grain |Σ r×f_n| / Σ |r||f_n| (docs/method.md §12). M_b averages a ratio whose
# denominator |Σ r·f_n| can come near 0 for one grain: that grain then lifts the mean of
# ~2000 for one output row (a spike); the bounded form, in [0, 1], cannot spike.
if (!exists('bounded')) bounded = 0
w = bounded ? 1200 : 700; h = bounded ? 420 : 480
load figdir.'/common.gp'
if (bounded) set multiplot; eval PANEL(1, 2); unset key
set title (bounded ? "(a) M_b, the paper's normalisation (unbounded)" : 'mobilised average blocking moment')
set ylabel 'M_b'
B = band_of('m_b')
plot @B for [i=1:n] word(cases,i) using 'eps_a':'m_b' lt LT(i) lw curve_lw title TITLE(i) @K
if (bounded) load figdir.'/fig7_bounded_panel.gp'
