#!/bin/sh
# Plots the CSV of examples/fig14_gait_speeds or examples/fig6_pipe_crawl into a PNG.
#   plot_gait.sh fig14|fig6 CSV PNG
# Needs gnuplot (scripts/install-deps.sh installs gnuplot-nox); without it exits 3.
set -eu

. "$(dirname "$0")/lib.sh"
plot_args plot_gait.sh 3 "fig14|fig6 CSV PNG" "$@"
kind=$1 csv=$2 png=$3
need_gnuplot plot_gait.sh

case "$kind" in
  fig14)
    gnuplot >/dev/null <<GP
set terminal pngcairo size 900,560 noenhanced
set output '$png'
set datafile separator ','
set title 'Fig. 14: average speed of the Table 1 gaits (N = 6, dl = 2.773 cm, dt = 1 s)'
set ylabel 'average speed [cm/s]'
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set boxwidth 0.9
set yrange [0:*]
set key top left
set xlabel 'gait (k, nA, nR)'
plot '$csv' skip 1 using 5:xticlabels(sprintf('%d,%d,%d', column(2), column(3), column(4))) title 'paper', \
     '' using 6 title 'lumbricus, Eq. (11)'
GP
    ;;
  fig6)
    gnuplot >/dev/null <<GP
set terminal pngcairo size 900,560 noenhanced
set output '$png'
set datafile separator ','
set title 'Fig. 6: gait (k, nA, nR) = (1, 1, 1) in the 129 mm pipe, 10 periods'
set xlabel 't [s]'
set ylabel 'displacement [m]'
set key top left
plot '$csv' using 1:2 with lines lw 2 title 'lumbricus, ideal (Eq. 11)', \
     '' using 1:3 with lines lw 2 title 'lumbricus, stroke efficiency', \
     '' using 1:4 with lines lw 1 title 'lumbricus, head', \
     '' using 1:6 with lines dt 2 lw 2 title 'paper: 0.428 m in 60 s (average)'
GP
    ;;
  *)
    echo "plot_gait.sh: unknown plot '$kind' (fig14 or fig6)" >&2
    exit 2
    ;;
esac
