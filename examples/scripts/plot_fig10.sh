#!/bin/sh
# Plots the CSV of examples/fig10_transition (t,mode,x,y,z,psi,u,speed,deployment,module_x)
# into a PNG: position and speed over time, with the crawling / expanding / swimming phases.
#   plot_fig10.sh [--install] CSV PNG
# Needs gnuplot. With --install a missing gnuplot is installed (apt-get install -y gnuplot-nox,
# as root); without it the script says so and exits 3, leaving the CSV as the result.
set -eu

install=0
if [ "${1:-}" = "--install" ]; then install=1; shift; fi
if [ $# -ne 2 ]; then
  echo "usage: plot_fig10.sh [--install] CSV PNG" >&2
  exit 2
fi
csv=$1 png=$2

if ! command -v gnuplot >/dev/null 2>&1; then
  if [ "$install" -eq 1 ]; then
    apt-get install -y gnuplot-nox >/dev/null
  else
    echo "plot_fig10.sh: gnuplot not found; install it with 'apt-get install -y gnuplot-nox'" \
         "or rerun with --install (no PNG written)" >&2
    exit 3
  fi
fi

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
