# The response curve of the forced, weakly damped Duffing oscillator at
# primary resonance (docs/numerics.md, "Verification of resonant models"):
# x'' + 2 eps mu x' + x + eps x^3 = eps F cos(Omega t + phi) at eps = 0.1,
# mu = 0.1, F = 0.3; first-harmonic amplitude A against the forcing
# frequency Omega, both branches through the folds. Data:
# `cmake --build B --target duffing_response_figure` then
# B/tests/verify/duffing_response_figure docs/figures/duffing_response.dat;
# `gnuplot duffing_response.gp` in docs/figures draws duffing_response.svg.
set terminal svg size 820,520 font "Helvetica,13"
set output "duffing_response.svg"
set xlabel "forcing frequency Omega = 1 + eps sigma"
set ylabel "response amplitude A (first harmonic)"
set key left top box opaque
set yrange [0:1.75]
set grid
plot "duffing_response.dat" using 3:1 with lines lw 1.5 dt 2 lc rgb "#7f7f7f" title "series K = 0 (classical first-order response)", \
     "" using 4:1 with lines lw 2 lc rgb "#1f77b4" title "series K = 4 (engine, exact coefficients)", \
     "" using 5:1 with points pt 6 ps 0.8 lc rgb "#d62728" title "integrated periodic orbits (shooting)"
