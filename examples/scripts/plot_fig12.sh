#!/bin/sh
# Plots the CSVs written by examples/fig12_swimming into PNGs (Fig. 12 a-d of the paper).
#   plot_fig12.sh CSV_PREFIX PNG_PREFIX
# reads CSV_PREFIXfig12ab_surge_yaw.csv, ..._planar.csv, CSV_PREFIXfig12c_forward.csv,
# CSV_PREFIXfig12d_sinking.csv; writes PNG_PREFIXfig12ab_trajectory.png, PNG_PREFIXfig12b_speed.png,
# PNG_PREFIXfig12cd_speed.png. Needs gnuplot (scripts/install-deps.sh installs gnuplot-nox).
set -eu
. "$(dirname "$0")/lib.sh"
plot_args plot_fig12.sh 2 "CSV_PREFIX PNG_PREFIX" "$@"
p=$1
o=$2
need_gnuplot plot_fig12.sh
gnuplot >/dev/null <<GP
set terminal pngcairo size 800,700 noenhanced
set datafile separator ','
set output '${o}fig12ab_trajectory.png'
set title 'Fig. 12a: circle manoeuvre, F_L = 10 N, F_R = -5 N (x north, y east)'
set xlabel 'y [m]'; set ylabel 'x [m]'; set size ratio -1; set key top left
plot '${p}fig12ab_surge_yaw.csv' skip 1 using 3:2 with lines lw 2 title 'SurgeYaw (paper Eq. 4)', \
     '${p}fig12ab_planar.csv' skip 1 using 3:2 with lines lw 2 title 'Planar (Eq. 2-3)'
set terminal pngcairo size 900,500 noenhanced
set size noratio
set output '${o}fig12b_speed.png'
set title 'Fig. 12b: tangential speed in the circle manoeuvre'
set xlabel 't [s]'; set ylabel 'speed [m/s]'
plot '${p}fig12ab_surge_yaw.csv' skip 1 using 1:(sqrt(\$8**2+\$9**2)) with lines lw 2 title 'SurgeYaw', \
     '${p}fig12ab_planar.csv' skip 1 using 1:(sqrt(\$8**2+\$9**2)) with lines lw 2 title 'Planar', \
     1.079 with lines dt 2 title 'paper ODE45 1.079 m/s'
set output '${o}fig12cd_speed.png'
set title 'Fig. 12c/d: forward (0.6 N) and sinking (2 N) speed'
plot '${p}fig12c_forward.csv' skip 1 using 1:8 with lines lw 2 title 'forward u (Eq. 6)', \
     '${p}fig12d_sinking.csv' skip 1 using 1:10 with lines lw 2 title 'sinking w (Eq. 10)', \
     0.374 with lines dt 2 title 'paper 0.374 m/s', 0.234 with lines dt 2 title 'paper 0.234 m/s'
GP
