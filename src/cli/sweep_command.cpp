// bristlebot sweep: a physical robot's mean speed against motor frequency,
// from the series at orders 2..K and, with --simulate, from direct
// integration of the dimensional model (src/physical/sweep.h).
#include "base/user_text.h"
#include "cli/command.h"
#include "model/model_library.h"
#include "physical/gnuplot.h"
#include "app/bristlebot/robot_file.h"
#include "app/bristlebot/sweep.h"
#include "app/bristlebot/sweep_plot.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace bristlebot::cli {

namespace {

struct SweepCliOptions {
    std::string robot, set, csv, plot, plot_script, order = "4", model = "bristlebot_forced";
    double from = NAN, to = NAN;
    int points = 41;
    unsigned threads = 0;
    bool simulate = false, force = false, yes = false;
};

std::string g(double v, int digits = 6) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

std::string summary(const physical::SweepResult& r) {
    const auto& rv = r.reversal;
    std::string s;
    s += "robot      " + printable(r.robot.name) + "\n";  // one line, whatever the name holds
    s += "scales     eps = M g L sin(a)/k = " + g(rv.eps) + ", r0 = m_e e k/(M^2 g L^2 cos^2 a) = " + g(rv.r0) +
         ", c = eps/r0^2 = " + g(rv.eps / (rv.r0 * rv.r0)) + "\n";
    const auto hz = [](double w) { return w / (2 * M_PI); };
    s += "reversal   Omega_inv = sqrt(k/M)/(L cos a) * (1 + r0^2 delta_2 + r0^4 delta_4)\n";
    s += "           leading       " + g(rv.Omega_leading, 8) + " rad/s = " + g(hz(rv.Omega_leading), 8) + " Hz\n";
    s += "           + r0^2 delta2 " + g(rv.Omega_2, 8) + " rad/s = " + g(hz(rv.Omega_2), 8) +
         " Hz  (r0^2 delta_2 = " + g(rv.r0 * rv.r0 * rv.delta2) + ")\n";
    s += "           + r0^4 delta4 " + g(rv.Omega_4, 8) + " rad/s = " + g(hz(rv.Omega_4), 8) +
         " Hz  (r0^4 delta_4 = " + g(std::pow(rv.r0, 4) * rv.delta4) + ")\n";
    for (double f : r.simulated_reversal_hz)
        s += "           simulated     " + g(2 * M_PI * f, 8) + " rad/s = " + g(f, 8) +
             " Hz  (sign change of the integrated vbar)\n";
    s += "sweep      " + std::to_string(r.rows.size()) + " points, " + g(r.options.from_hz) + " .. " +
         g(r.options.to_hz) + " Hz, series through r0^" + std::to_string(r.options.order) +
         (r.options.simulate ? ", simulated" : "") + ", " + g(r.seconds, 3) + " s\n";
    using physical::PointStatus;
    const std::size_t outside = r.rows.size() - r.count(PointStatus::Ok);
    if (outside > 0)
        s += "           " + std::to_string(outside) +
             " of them outside the model's regime (series: " + std::to_string(r.count(PointStatus::NoContact)) +
             " with n <= 0, " + std::to_string(r.count(PointStatus::Diverging)) +
             " beyond the radius of convergence): empty values, status column\n";
    if (r.options.simulate && r.count_simulated(PointStatus::NoPeriodicOrbit) > 0)
        s += "           " + std::to_string(r.count_simulated(PointStatus::NoPeriodicOrbit)) +
             " simulated points without a periodic orbit: empty values, sim_status column\n";
    const int top = r.options.order - r.options.order % 2;
    s += "      f [Hz]   vbar_K [mm/s]       [BL/s]    min n" +
         std::string(r.options.simulate ? "   vbar_sim [mm/s]" : "") + "\n";
    const std::size_t step = std::max<std::size_t>(1, r.rows.size() / 10);
    for (std::size_t i = 0; i < r.rows.size(); i += step) {
        const auto& row = r.rows[i];
        char line[160];
        if (row.status == PointStatus::Ok)
            std::snprintf(line, sizeof line, "%12.5g %15.6g %12.4g %8.4f", row.f_hz, 1e3 * row.series.vbar(top),
                          row.series.vbar(top) / r.robot.body_length, row.series.min_n);
        else
            std::snprintf(line, sizeof line, "%12.5g %28s %8.4f", row.f_hz, physical::status_name(row.status),
                          row.series.min_n);
        s += line;
        if (r.options.simulate) {
            if (row.sim_status == PointStatus::Ok)
                std::snprintf(line, sizeof line, " %17.6g", 1e3 * row.sim.vbar);
            else
                std::snprintf(line, sizeof line, " %17s", physical::status_name(row.sim_status));
            s += line;
        }
        s += "\n";
    }
    return s;
}

}  // namespace

Runner add_sweep_command(CLI::App& app) {
    auto o = std::make_shared<SweepCliOptions>();
    app.add_option("--robot", o->robot,
                   "Robot file (JSON, docs/physical.md), or the name of one under derivations/robots/ (toothbrush, "
                   "lab_robot)");
    app.add_option("--set", o->set,
                   "Robot quantities NAME=VALUE,... in SI units, overriding the file: M [kg], L [m], alpha_deg or "
                   "alpha_rad, k [N m/rad], mu [s/m], g [m/s^2], m_e [kg], e [m], body_length [m]");
    app.add_option("--from", o->from, "Lowest motor frequency [Hz]")->required();
    app.add_option("--to", o->to, "Highest motor frequency [Hz]")->required();
    app.add_option("--points", o->points, "Number of frequencies (linearly spaced)")->default_str("41");
    app.add_option("--order,-K", o->order, "Series order K (>= 2): curves for r0^2 .. r0^K")->type_name("INT")->default_str("4");
    app.add_flag("--simulate", o->simulate, "Also integrate the dimensional model at every point");
    app.add_option("--csv", o->csv, "Write the table as CSV to FILE ('-' for stdout)");
    app.add_option("--plot", o->plot, "Plot vbar against frequency with gnuplot to FILE.svg or FILE.png");
    app.add_option("--plot-script", o->plot_script,
                   "Also write the gnuplot script of the plot (with inline data) to FILE");
    app.add_option("--threads", o->threads, "Worker processes for the series and threads for --simulate (default: all cores)");
    app.add_option("--model", o->model, "Forced-route model file or name")->default_str("bristlebot_forced");
    app.add_flag("--force", o->force, "Overwrite existing output files");
    app.add_flag("--yes", o->yes,
                 "Run even if the request is estimated to take longer than the limit (README, Limits)");
    app.footer(
        "vbar = eps L cos(a) Omega sum_j r0^j mean(w_j) with c = eps/r0^2 (forced route, f = omega^2 r0 sin tau).\n"
        "Points outside the model's regime (n <= 0 on the orbit, series beyond its radius, no periodic orbit)\n"
        "are kept as rows with a status column and empty values. At most 10000 points.\n"
        "Exit status: 0 done, 2 bad input (missing/negative/absurd quantity, alpha outside (0, 90) deg, empty or\n"
        "reversed range, no point inside the model's regime, a model that is not the forced route) or a numerical "
        "failure.");
    return [o]() {
        physical::Robot robot;
        if (!o->robot.empty())
            robot = physical::read_robot_file(robot_file_path(o->robot));
        else
            robot.name = "command line";
        if (!o->set.empty()) physical::apply_overrides(robot, o->set);
        physical::validate(robot);
        physical::SweepOptions opt;
        opt.from_hz = o->from;
        opt.to_hz = o->to;
        opt.points = o->points;
        opt.order = parse_order(o->order);
        opt.simulate = o->simulate;
        opt.threads = o->threads;
        opt.progress = isatty(fileno(stderr));
        if (!o->plot.empty()) physical::check_plot_path(o->plot, o->force);
        check_output_paths({{"--csv", o->csv}, {"--plot", o->plot}, {"--plot-script", o->plot_script}}, o->force);
        physical::check_sweep_options(opt);
        {
            // One double-ring run per point, plus the reversal (exact, order 6, ~1 s).
            DerivationOptions per_point;
            per_point.order = opt.order;
            per_point.ring = RingKind::Double;
            check_cost("sweep --points " + std::to_string(opt.points) + " --order " + std::to_string(opt.order),
                       opt.points * std::max(0.015, estimated_derive_seconds(per_point, true)) + 1.0, o->yes);
        }
        const auto result = physical::run_sweep(load_model(o->model), robot, opt);
        if (!o->csv.empty()) write_output_file(o->csv, physical::sweep_csv(result), o->force);
        if (!o->plot.empty()) physical::render_gnuplot(physical::sweep_gnuplot_script(result), o->plot, o->force);
        if (!o->plot_script.empty())
            write_output_file(o->plot_script, physical::sweep_gnuplot_script(result), o->force);
        if (o->csv == "-" || o->plot_script == "-")
            std::cerr << summary(result);
        else
            write_stdout(summary(result));
        return 0;
    };
}

}  // namespace bristlebot::cli
