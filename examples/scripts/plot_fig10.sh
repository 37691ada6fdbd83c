#!/bin/sh
# Plots the CSV of examples/fig10_transition (t,mode,x,y,z,psi,u,speed,deployment,module_x)
# into a PNG: position and speed over time, with the crawling / expanding / swimming phases.
#   plot_fig10.sh CSV PNG
# Needs gnuplot (scripts/install-deps.sh installs gnuplot-nox); without it exits 3.
set -eu

. "$(dirname "$0")/lib.sh"
plot_args plot_fig10.sh 2 "CSV PNG" "$@"
csv=$1 png=$2
need_gnuplot plot_fig10.sh

gnuplot >/dev/null <<GP
set terminal pngcairo size 1000,700 noenhanced
set output '$png'
set datafile separator ','
set multiplot layout 2,1 title 'Fig. 10: crawl out of the 1.8 m pipe (A-C), expand (D), swim forward (E)'
set key top left
set xlabel 't [s]'
set ylabel 'x [m]'
plot '$csv' skip 1 using 1:(strcol(2) eq 'crawling' ? \$3 : 1/0) with lines lw 2 title 'crawling', \
     '' skip 1 using 1:(strcol(2) eq 'expanding' ? \$3 : 1/0) with lines lw 4 title 'expanding', \
     '' skip 1 using 1:(strcol(2) eq 'swimming' ? \$3 : 1/0) with lines lw 2 title 'swimming', \
     1.8 with lines dt 2 title 'pipe mouth'
set ylabel 'u [m/s]'
set logscale y
set yrange [1e-4:1]
plot '$csv' skip 1 using 1:(\$7 > 0 ? \$7 : 1/0) with lines lw 2 title 'surge speed u (log scale)', \
     0.374 with lines dt 2 title 'paper: 0.374 m/s steady at 0.6 N'
unset multiplot
GP
