# Truncated series and Pade approximants of mean(w) against direct
# integration (docs/radius.md). Data: radius_figure docs/figures/radius_comparison.dat
set terminal svg size 820,520 font "Helvetica,13"
set output "radius_comparison.svg"
set logscale y
set format y "10^{%L}"
set xlabel "amplitude eta"
set ylabel "|series - integration| for mean(w)"
set key left top
set xrange [0:0.8]
set yrange [1e-14:1]
R = 0.74235
set arrow from R, graph 0 to R, graph 1 nohead dt 2 lc rgb "black"
set label "estimated radius 0.742" at R-0.005, 1e-12 right
set arrow from 0.715, graph 0 to 0.715, graph 1 nohead dt 3 lc rgb "red"
set label "n reaches 0" at 0.71, 3e-1 right tc rgb "red"
err(c) = abs(column(c) - $2) + 1e-16
plot "radius_comparison.dat" using 1:(err(3)) with linespoints pt 6 lc rgb "#1f77b4" title "truncated, K = 20", \
     "" using 1:(err(4)) with linespoints pt 6 lc rgb "#2ca02c" title "truncated, K = 40", \
     "" using 1:(err(5)) with linespoints pt 6 lc rgb "#9467bd" title "truncated, K = 80", \
     "" using 1:(err(6)) with linespoints pt 7 lc rgb "#1f77b4" dt 2 title "Pade [5/5] in eta^2 (K = 20)", \
     "" using 1:(err(7)) with linespoints pt 7 lc rgb "#2ca02c" dt 2 title "Pade [10/10] (K = 40)", \
     "" using 1:(err(8)) with linespoints pt 7 lc rgb "#9467bd" dt 2 title "Pade [20/20] (K = 80)"
