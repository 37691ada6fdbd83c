#!/bin/sh
# Plots the CSVs written by examples/actuated_circle into PNGs.
#   plot_actuated_circle.sh CSV_PREFIX PNG_PREFIX
# reads CSV_PREFIXactuated_{ideal,lag,propeller}.csv; writes PNG_PREFIXactuated_circle_trajectory.png
# and PNG_PREFIXactuated_circle_transient.png. Needs gnuplot (scripts/install-deps.sh installs gnuplot-nox).
set -eu
. "$(dirname "$0")/lib.sh"
plot_args plot_actuated_circle.sh 2 "CSV_PREFIX PNG_PREFIX" "$@"
p=$1
o=$2
need_gnuplot plot_actuated_circle.sh
gnuplot >/dev/null <<GP
set terminal pngcairo size 800,700 noenhanced
set datafile separator ','
set output '${o}actuated_circle_trajectory.png'
set title 'Circle F_L = 10 N, F_R = -5 N: ideal, lagged and propeller actuators (x north, y east)'
set xlabel 'y [m]'; set ylabel 'x [m]'; set size ratio -1; set key top left
plot '${p}actuated_ideal.csv' skip 1 using 3:2 with lines lw 2 title 'ideal', \
     '${p}actuated_lag.csv' skip 1 using 3:2 with lines lw 2 dt 2 title 'lag T = 0.1 s', \
     '${p}actuated_propeller.csv' skip 1 using 3:2 with lines lw 2 title 'propeller + motor'
set terminal pngcairo size 900,700 noenhanced
set size noratio
set output '${o}actuated_circle_transient.png'
set multiplot layout 2,1
set title 'Surge speed u'
set xlabel 't [s]'; set ylabel 'u [m/s]'; set xrange [0:20]
plot '${p}actuated_ideal.csv' skip 1 using 1:8 with lines lw 2 title 'ideal', \
     '${p}actuated_lag.csv' skip 1 using 1:8 with lines lw 2 dt 2 title 'lag', \
     '${p}actuated_propeller.csv' skip 1 using 1:8 with lines lw 2 title 'propeller'
set title 'Delivered thrust F_L, F_R'
set ylabel 'F [N]'; set xrange [0:5]
plot '${p}actuated_ideal.csv' skip 1 using 1:14 with lines lw 2 title 'F_L ideal', \
     '${p}actuated_lag.csv' skip 1 using 1:14 with lines lw 2 dt 2 title 'F_L lag', \
     '${p}actuated_propeller.csv' skip 1 using 1:14 with lines lw 2 title 'F_L propeller', \
     '${p}actuated_propeller.csv' skip 1 using 1:15 with lines lw 2 title 'F_R propeller'
unset multiplot
GP
