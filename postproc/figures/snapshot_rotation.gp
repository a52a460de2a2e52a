# Snapshot of a sheared sample: every grain's contour filled with a colour for its
# accumulated rotation since the start of shear (rad). Called by fdem_study_report as
#   gnuplot -e "data='polygons.txt'; lx=..; ly=..; label='..'; out='x.png'" snapshot_rotation.gp
# label: the title, e.g. 'D_3 = 0.18, {/Symbol e}_a = 0.300 (step 160000)'.
# data: "x y rotation" per vertex, one closed polygon per block (blank-line separated).
# The image is cropped to the cell: its height follows the cell's aspect (margins and
# colour box around a plot area about 760 pixels wide).
plot_w = 760.0
img_h = int(plot_w * ly / lx * 1.1) + 150
set terminal pngcairo size 1000, img_h enhanced font 'DejaVu Sans,11'
set output out
set size ratio -1
set title label
set xlabel 'x (m)'
set ylabel 'y (m)'
unset key
set cblabel 'accumulated rotation {/Symbol Dq} (rad)'
set palette defined (-1 '#2166ac', 0 '#f7f7f7', 1 '#b2182b')
# Symmetric colour range so that zero rotation is white.
stats data using 3 nooutput
r = (abs(STATS_min) > abs(STATS_max) ? abs(STATS_min) : abs(STATS_max))
if (r <= 0) r = 1
set cbrange [-r:r]
# Grains stick out of the periodic cell (contours are not wrapped): leave a margin.
set xrange [-0.05 * lx : 1.05 * lx]
set yrange [-0.05 * ly : 1.05 * ly]
set object 1 rect from 0,0 to lx,ly fs empty border lc rgb 'black' lw 1.5 front
plot data using 1:2:3 with filledcurves closed fc palette lw 0.3
