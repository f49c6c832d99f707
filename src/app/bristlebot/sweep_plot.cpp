#include "app/bristlebot/sweep_plot.h"

#include "emit/gnuplot_text.h"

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
    s << "set title " << gnuplot_string(r.robot.name + ": mean speed against motor frequency") << " noenhanced\n"
      << "set xlabel 'motor frequency f [Hz]'\nset ylabel 'mean speed v̄ [mm/s]'\n"
      // The key below the plot (beside it, it took almost half the width and the centred title
      // was clipped at the left edge).
      << "set grid\nset key below horizontal\nset xzeroaxis lt -1\n"
      << "set xrange [" << fmt(r.options.from_hz) << ":" << fmt(r.options.to_hz) << "]\n";
    if (f_inv > r.options.from_hz && f_inv < r.options.to_hz) {
        s << "set arrow from " << fmt(f_inv) << ", graph 0 to " << fmt(f_inv)
          << ", graph 1 nohead dt 2 lw 2 lc rgb '#555555'\n"
          << "set label 'series f_{inv} = " << fmt(std::round(f_inv * 1000) / 1000) << " Hz' at " << fmt(f_inv)
          << ", graph 0.93 offset 0.5,0 font ',12'\n";
    }
    for (double h : r.simulated_reversal_hz)
        s << "set arrow from " << fmt(h) << ", graph 0 to " << fmt(h) << ", graph 1 nohead dt 3 lw 2 lc rgb 'black'\n"
          << "set label 'simulated sign change " << fmt(std::round(h * 1000) / 1000) << " Hz' at " << fmt(h)
          << ", graph 0.07 offset 0.5,0 font ',12'\n";
    // Points outside the model's regime: a gap in the curves (gnuplot breaks
    // a line at a blank data line) and a grey cross on the axis.
    const bool series_gaps = r.count(PointStatus::Ok) < r.rows.size();
    const bool sim_gaps = r.options.simulate && r.count_simulated(PointStatus::Ok) < r.rows.size();
    std::vector<std::string> plots;
    int color = 1;
    for (int K = 2; K <= r.options.order; K += 2, ++color)
        plots.push_back("'-' using 1:2 with lines lw 2 lc " + std::to_string(color) + " title 'series, order r_0^{" +
                        std::to_string(K) + "}'");
    if (r.options.simulate)
        plots.push_back("'-' using 1:2 with points pt 7 ps 0.9 lc rgb 'black' title 'dimensional model, integrated'");
    if (series_gaps)
        plots.push_back(
            "'-' using 1:2 with points pt 2 ps 1.2 lc rgb '#888888' title 'series outside the model (n <= 0 or "
            "diverging)'");
    if (sim_gaps) plots.push_back("'-' using 1:2 with points pt 6 ps 1.2 lc rgb '#cc0000' title 'no periodic orbit'");
    s << "plot ";
    for (std::size_t i = 0; i < plots.size(); ++i) s << (i ? ", \\\n     " : "") << plots[i];
    s << "\n";
    for (int K = 2; K <= r.options.order; K += 2) {
        for (const SweepRow& row : r.rows) {
            if (row.status == PointStatus::Ok)
                s << fmt(row.f_hz) << " " << fmt(1e3 * row.series.vbar(K)) << "\n";
            else
                s << "\n";
        }
        s << "e\n";
    }
    if (r.options.simulate) {
        for (const SweepRow& row : r.rows)
            if (row.sim_status == PointStatus::Ok) s << fmt(row.f_hz) << " " << fmt(1e3 * row.sim.vbar) << "\n";
        s << "e\n";
    }
    if (series_gaps) {
        for (const SweepRow& row : r.rows)
            if (row.status != PointStatus::Ok) s << fmt(row.f_hz) << " 0\n";
        s << "e\n";
    }
    if (sim_gaps) {
        for (const SweepRow& row : r.rows)
            if (row.sim_status != PointStatus::Ok) s << fmt(row.f_hz) << " 0\n";
        s << "e\n";
    }
    return s.str();
}

}  // namespace bristlebot::physical
