#include "physical/sweep_plot.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace bristlebot::physical {

namespace {
std::string fmt(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}
}  // namespace

std::string sweep_gnuplot_script(const SweepResult& r) {
    std::ostringstream s;
    const double f_inv = r.reversal.Omega_4 / (2 * M_PI);
    s << "set title \"" << r.robot.name << ": mean speed against motor frequency\" noenhanced\n"
      << "set xlabel 'motor frequency f [Hz]'\nset ylabel 'mean speed v̄ [mm/s]'\n"
      << "set grid\nset key outside right top\nset xzeroaxis lt -1\n"
      << "set xrange [" << fmt(r.options.from_hz) << ":" << fmt(r.options.to_hz) << "]\n";
    if (f_inv > r.options.from_hz && f_inv < r.options.to_hz) {
        s << "set arrow from " << fmt(f_inv) << ", graph 0 to " << fmt(f_inv)
          << ", graph 1 nohead dt 2 lw 2 lc rgb '#555555'\n"
          << "set label 'series f_{inv} = " << fmt(std::round(f_inv * 1000) / 1000) << " Hz' at " << fmt(f_inv)
          << ", graph 0.93 offset 0.5,0 font ',12'\n";
    }
    for (double h : r.simulated_reversal_hz)
        s << "set label 'simulated sign change " << fmt(std::round(h * 1000) / 1000) << " Hz' at " << fmt(h)
          << ", graph 0.07 offset 0.5,0 font ',12'\n";
    std::vector<std::string> plots;
    int color = 1;
    for (int K = 2; K <= r.options.order; K += 2, ++color)
        plots.push_back("'-' using 1:2 with lines lw 2 lc " + std::to_string(color) + " title 'series, order r_0^{" +
                        std::to_string(K) + "}'");
    if (r.options.simulate)
        plots.push_back("'-' using 1:2 with points pt 7 ps 0.9 lc rgb 'black' title 'dimensional model, integrated'");
    s << "plot ";
    for (std::size_t i = 0; i < plots.size(); ++i) s << (i ? ", \\\n     " : "") << plots[i];
    s << "\n";
    for (int K = 2; K <= r.options.order; K += 2) {
        for (const SweepRow& row : r.rows) s << fmt(row.f_hz) << " " << fmt(1e3 * row.series.vbar(K)) << "\n";
        s << "e\n";
    }
    if (r.options.simulate) {
        for (const SweepRow& row : r.rows) s << fmt(row.f_hz) << " " << fmt(1e3 * row.sim.vbar) << "\n";
        s << "e\n";
    }
    return s.str();
}

}  // namespace bristlebot::physical
