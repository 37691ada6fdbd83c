#!/usr/bin/env bash
# Draws the paper's Fig. 13 from the CSV files written by the fig13_locomotion_maps example:
#   (a) fig13a.csv  -> fig13a.png  steady speed vs coupled force, horizontal and vertical
#   (b) fig13bc.csv -> fig13b.png  tangential speed over F_L x F_R
#   (c) fig13bc.csv -> fig13c.png  log10(turning diameter) over F_L x F_R, with the infinite
#       (straight, F_L = F_R) and infinitesimal (spin, F_L = -F_R) regions drawn as such
# Usage: plot_fig13.sh CSV_PREFIX PNG_PREFIX   (reads CSV_PREFIXfig13a.csv, CSV_PREFIXfig13bc.csv
# and writes PNG_PREFIXfig13{a,b,c}.png; a directory stands for DIR/).
# Needs gnuplot (scripts/install-deps.sh installs gnuplot-nox).
set -euo pipefail
. "$(dirname "$0")/lib.sh"
plot_args plot_fig13.sh 2 "CSV_PREFIX PNG_PREFIX" "$@"
p="$1"
o="$2"
if [ -d "$p" ]; then p="${p%/}/"; fi
if [ -d "$o" ]; then o="${o%/}/"; fi
need_gnuplot plot_fig13.sh
for f in fig13a.csv fig13bc.csv; do
  [ -f "${p}$f" ] || { echo "plot_fig13.sh: ${p}$f not found (run fig13_locomotion_maps first)" >&2; exit 1; }
done
# Range of log10(D) over the finite circles, to place the two special regions beyond it.
read -r ld_min ld_max < <(awk -F, 'NR > 1 && $10 == "circle" { if (min == "" || $9 < min) min = $9;
  if (max == "" || $9 > max) max = $9 } END { if (min == "") { min = 0; max = 1 } print min, max }' "${p}fig13bc.csv")
gnuplot >/dev/null <<GP
set datafile separator ","
set terminal pngcairo size 900,700 noenhanced
set output "${o}fig13a.png"
set title "Fig. 13(a): steady speed vs coupled force"
set xlabel "coupled force F [N]"
set ylabel "steady speed [m/s]"
set key top left
set grid
plot "${p}fig13a.csv" skip 1 using 1:2 with lines lw 2 dt 1 title "horizontal (F_L = F_R = F/2)", \
     "" skip 1 using 1:3 with lines lw 2 dt 2 title "vertical (F_F = F_B = F/2)"

set output "${o}fig13b.png"
set title "Fig. 13(b): tangential speed sqrt(u^2+v^2) [m/s]"
set xlabel "F_L [N]"
set ylabel "F_R [N]"
set size ratio -1
set palette rgbformulae 33,13,10
set autoscale fix
unset grid
plot "${p}fig13bc.csv" skip 1 using 1:2:7 with image notitle

set output "${o}fig13c.png"
set title "Fig. 13(c): LD = log10(diameter / m); black: infinite (straight), white: infinitesimal (spin)"
lo = $ld_min - 0.25
hi = $ld_max + 0.25
set cbrange [lo:hi]
set key below
cat(c) = strcol(10)
plot "${p}fig13bc.csv" skip 1 using 1:2:(cat(0) eq "circle" ? \$9 : (cat(0) eq "straight" ? hi : lo)) with image notitle, \
     "" skip 1 using 1:(strcol(10) eq "straight" ? \$2 : 1/0) with points pt 5 ps 1.2 lc rgb "black" title "infinite LD (F_L = F_R)", \
     "" skip 1 using 1:(strcol(10) eq "spinning" ? \$2 : 1/0) with points pt 5 ps 1.2 lc rgb "white" title "infinitesimal LD (F_L = -F_R)"
GP
