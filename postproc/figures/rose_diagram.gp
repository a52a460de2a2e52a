# Rose diagrams of one step (paper §3.2) from fdem_reduce's OUT_DIR/rose.STEP.csv: (a) the
# contact-normal density E(θ), (b) the mean normal force f̄_n(θ), (c) the magnitude of the
# mean tangential force |f̄_t(θ)|, each binned (shaded, the bins of the CSV) with its
# second-order Fourier fit (line): a_c, a_n, a_t are the fits' anisotropies. Called by
# fdem_reduce --rose-png, or by hand:
#   gnuplot -e "rose='OUT/rose.STEP.csv'; label='step STEP'; out='rose.png'" \
#     [-e "ac=0.61; an=0.53; at=0.38"] postproc/figures/rose_diagram.gp
# θ is the direction of the contact normal from the x axis (each contact at θ and θ + π).
set datafile separator ','
set terminal pngcairo size 1350,500 enhanced font 'DejaVu Sans,11' linewidth 1.5
set output out
if (!exists('label')) label = rose
# Every column of the CSV into arrays (the binned curve is drawn as steps over the bins).
stats rose using 'theta_mid' nooutput
N = int(STATS_records)
array TL[N]; array TH[N]; array TM[N]
array D[N]; array DF[N]; array FN[N]; array FNF[N]; array FT[N]; array FTF[N]
stats rose using (k = int(column(0)) + 1, \
  TL[k] = column('theta_lo'), TH[k] = column('theta_hi'), TM[k] = column('theta_mid'), \
  D[k] = column('density'), DF[k] = column('density_fit'), FN[k] = column('mean_fn'), \
  FNF[k] = column('fn_fit'), FT[k] = abs(column('mean_ft')), FTF[k] = abs(column('ft_fit')), 0) nooutput
# The radius of each panel: the largest value, binned or fitted.
larger(a, b) = a > b ? a : b
stats rose using (larger(column('density'), column('density_fit'))) nooutput
r_density = STATS_max
stats rose using (larger(column('mean_fn'), column('fn_fit'))) nooutput
r_fn = STATS_max
stats rose using (larger(abs(column('mean_ft')), abs(column('ft_fit')))) nooutput
r_ft = STATS_max
# Point j of the stepped outline (4 per bin: an arc of the bin at its value), and of the
# fit through the bin centres, closed by repeating the first.
B(j) = int(j) / 4 + 1
STEP_T(j) = TL[B(j)] + (TH[B(j)] - TL[B(j)]) * (int(j) % 4) / 3.0
FIT_K(j) = (int(j) % N) + 1
set polar
set angles radians
set size ratio -1
unset border
unset xtics
unset ytics
unset key
set grid polar pi / 6 lc rgb '#cccccc'
set style fill transparent solid 0.35 noborder
set multiplot layout 1,3 title label font ',12'
# (a) contact normals
set rrange [0:1.1 * r_density]
set rtics axis scale 0.5 format '%.2g' font ',8'
set title (exists('ac') ? sprintf("(a) contact normals E({/Symbol q}), a_c = %.3f", ac) : "(a) contact normals E({/Symbol q})")
plot sample [j=0:4*N-1:1] '+' using (STEP_T($1)):(D[B($1)]) with filledcurves lc rgb '#1f77b4', \
     [j=0:N:1] '+' using (TM[FIT_K($1)]):(DF[FIT_K($1)]) with lines lc rgb '#0b3d66' lw 2
# (b) normal forces
set rrange [0:1.1 * r_fn]
set title (exists('an') ? sprintf("(b) mean normal force f_n({/Symbol q}) (N), a_n = %.3f", an) : "(b) mean normal force f_n({/Symbol q}) (N)")
plot sample [j=0:4*N-1:1] '+' using (STEP_T($1)):(FN[B($1)]) with filledcurves lc rgb '#d62728', \
     [j=0:N:1] '+' using (TM[FIT_K($1)]):(FNF[FIT_K($1)]) with lines lc rgb '#7a1010' lw 2
# (c) tangential forces
set rrange [0:1.1 * r_ft]
set title (exists('at') ? sprintf("(c) mean tangential force |f_t({/Symbol q})| (N), a_t = %.3f", at) : "(c) mean tangential force |f_t({/Symbol q})| (N)")
plot sample [j=0:4*N-1:1] '+' using (STEP_T($1)):(FT[B($1)]) with filledcurves lc rgb '#2ca02c', \
     [j=0:N:1] '+' using (TM[FIT_K($1)]):(FTF[FIT_K($1)]) with lines lc rgb '#145214' lw 2
unset multiplot
