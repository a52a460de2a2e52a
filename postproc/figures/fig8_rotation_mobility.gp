# Fig. 8: mean rotation mobility θ = sqrt(Σ Δθ_i² / N_p) [16] vs axial strain.
w = 700; h = 480
load figdir.'/common.gp'
set title 'mean rotation mobility'
set ylabel '{/Symbol q} (rad)'
set key top left
B = band_of('rotation_mobility')
plot @B for [i=1:n] word(cases,i) using 'eps_a':'rotation_mobility' lt LT(i) lw curve_lw title TITLE(i) @K
