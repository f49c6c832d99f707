// bristlebot verify: the series against direct numerical integration
// (src/verify/convergence.h); tables on stdout, optional JSON.
#include "cli/command.h"
#include "emit/gnuplot_text.h"
#include "physical/gnuplot.h"
#include "app/request_point.h"
#include "app/verification.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace bristlebot::cli {

namespace {

struct VerifyOptions {
    std::string order = "4";
    std::string at;
    std::string eta;  // empty: chosen from the series (verify/eta_ladder.h)
    std::string json;
    std::string plot;
    std::string model = "bristlebot";
    bool force = false;
    bool no_reversal = false;
    bool yes = false;
};

std::vector<double> parse_etas(const std::string& text) {
    std::vector<double> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || end == item.c_str() || *end != '\0' || !(v > 0) || !std::isfinite(v))
            throw UsageError("--eta must be a comma-separated list of positive numbers (got '" + item + "')");
        out.push_back(v);
    }
    if (out.empty()) throw UsageError("--eta must be a comma-separated list of positive numbers");
    return out;
}

// Error against eta on log axes, one series per check, each with the dashed
// line of its predicted slope through its smallest-eta point: the paper's
// hand-written checks (bristle-bot) and, for every model, each unknown's
// max over the orbit and the velocity mean of its own equations.
std::string convergence_plot_script(const app::Verification& v) {
    struct Curve {
        std::string title;
        double predicted;
        std::vector<std::pair<double, double>> points;
    };
    std::vector<Curve> curves;
    if (v.paper) {
        const verify::ConvergenceReport& r = *v.paper;
        Curve th{"n-given max|theta - theta(K)|", r.ngiven_predicted, {}},
            w{"n-given max|w - w(K)|", r.ngiven_predicted, {}};
        for (const auto& row : r.ngiven) {
            th.points.push_back({row.eta, row.err_theta});
            w.points.push_back({row.eta, row.err_w});
        }
        Curve f{"forced |mean w - series|", r.forced_predicted, {}};
        for (const auto& row : r.forced) f.points.push_back({row.eta, row.err});
        Curve rv{"reversal |omega root - omega inv series|", r.reversal_predicted, {}};
        for (const auto& row : r.reversal) rv.points.push_back({row.eta, row.err});
        for (Curve* c : {&th, &w, &f, &rv})
            if (!c->points.empty()) curves.push_back(*c);
    }
    const verify::ModelConvergenceReport& m = v.model;
    for (const verify::ErrorSeries& e : m.errors) {
        const bool max = e.quantity.size() > 4 && e.quantity.compare(e.quantity.size() - 4, 4, " max") == 0;
        if (!max && e.quantity.rfind("mean(", 0) != 0) continue;
        Curve c{"model " + e.quantity, m.predicted, {}};
        for (std::size_t i = 0; i < e.error.size(); ++i) c.points.push_back({m.etas[i], e.error[i]});
        curves.push_back(c);
    }
    // Titles are the model's own names: gnuplot string expressions
    // (emit/gnuplot_text.h), and noenhanced keeps _ and ^ literal.
    std::ostringstream s;
    s.precision(10);
    s << "set title " << gnuplot_string("bristlebot verify, model " + m.model + ", order K = " + std::to_string(m.order) +
                                " at " + m.point)
      << " noenhanced\n"
      << "set logscale xy\nset format y '10^{%L}'\nset xlabel " << gnuplot_string(m.small)
      << " noenhanced\nset ylabel 'error'\nset grid\n"
      // One key entry per curve, its predicted slope (the dashed line) in its title, below the
      // plot: inside it, the key covered the largest errors.
      << "set key below noenhanced\n";
    std::string plots;
    int color = 1;
    for (const Curve& c : curves) {
        const auto [e0, y0] = c.points.back();
        if (!plots.empty()) plots += ", \\\n     ";
        std::ostringstream line;
        line.precision(10);
        std::ostringstream slope;
        slope << c.predicted;
        line << "'-' using 1:2 with linespoints pt 7 lw 2 lc " << color << " title "
             << gnuplot_string(c.title + " (dashed: slope " + slope.str() + ")") << ", " << std::max(y0, 1e-300)
             << "*(x/" << e0 << ")**" << c.predicted << " with lines dt 2 lc " << color << " notitle";
        plots += line.str();
        ++color;
    }
    s << "plot " << plots << "\n";
    for (const Curve& c : curves) {
        for (const auto& [e, y] : c.points) s << e << " " << std::max(y, 1e-300) << "\n";
        s << "e\n";
    }
    return s.str();
}

}  // namespace

Runner add_verify_command(CLI::App& app) {
    auto o = std::make_shared<VerifyOptions>();
    app.add_option("--order,-K", o->order, "Expansion order K to verify (non-negative integer)")->type_name("INT")->default_str("4");
    app.add_option("--at", o->at,
                   "Parameter values NAME=VALUE,... by the model's names; every parameter must be numeric. Default "
                   "if omitted: the model's example point; for the paper's bristle-bot models (no example "
                   "statement) the paper's point " + std::string(verify::kPaperPoint) + " (so omega = 2)");
    // `--at xi=2 --at lambda=1/2` is `--at xi=2,lambda=1/2`.
    app.get_option("--at")->multi_option_policy(CLI::MultiOptionPolicy::Join)->delimiter(',');
    app.add_option("--eta", o->eta,
                   "Decreasing values of the model's small parameter (eta, r0, Gamma, ...), comma-separated, at "
                   "least two. Default: eta0 (1, 1/2, 1/4, 1/8) with eta0 the largest of 0.2, 0.1, 0.05, ... where "
                   "the series' own orders K+1..K+3 predict every observed order in range (the output says which "
                   "and why)");
    app.add_option("--json", o->json,
                   "Also write the results as JSON to FILE ('-' for stdout, tables then go to stderr)");
    app.add_option("--model", o->model, "Model file, or a name under derivations/")->default_str("bristlebot");
    app.add_option("--plot", o->plot,
                   "Plot the errors against eta (log axes, predicted slopes) to FILE.svg or FILE.png: each "
                   "unknown's max error and the velocity mean (and the bristle-bot's hand-written checks)");
    app.add_flag("--no-reversal", o->no_reversal,
                 "Skip the bristle-bot's reversal-frequency check (the paper's models only)");
    app.add_flag("--force", o->force, "Overwrite an existing --json file");
    app.add_flag("--yes", o->yes,
                 "Run even if the request is estimated to take longer than the limit (README, Limits)");
    app.footer(
        "Any model: its own equations, solved for the highest derivatives and integrated to the periodic\n"
        "orbit (given functions truncated at eta^K); every unknown's max error and per-harmonic error and the\n"
        "velocity mean against the series: O(eta^(K+1)). The bristle-bot model also gets, against the\n"
        "hand-written systems (RKF78, tol 1e-14):\n"
        "  n-given system (n = tuned ansatz through eta^K): max|theta - theta_K|, max|w - w_K| = O(eta^(K+1));\n"
        "  forced system (f = omega^2 r0 sin tau, r0 = sum r_j eta^j): mean(w) error O(eta^(K+1)), O(eta^(K+2)) for "
        "even K;\n"
        "  reversal (xi = lambda omega^2): root of mean(w) in omega vs 1 + eta^2 delta_2 (+ ...): O(eta^4).\n"
        "An order passes if observed >= predicted - 0.3 (parity can make it one higher).\n"
        "Exit status: 0 all passed, 1 an observed order misses its prediction or a Floquet multiplier\n"
        "is outside the unit circle, 2 bad input or numerical failure (e.g. n(tau) <= 0 for large eta).");
    return [o]() {
        auto model = load_model(o->model);
        const int order = parse_order(o->order);
        app::VerificationOptions opts;
        opts.order = order;
        if (!o->eta.empty()) opts.etas = parse_etas(o->eta);
        opts.reversal = !o->no_reversal;
        const ParameterPoint point = app::numeric_point(*model, o->at, "verify", app::kCommandLine);
        check_cost("verify --order " + std::to_string(order),
                   app::estimated_verify_seconds(order, opts.etas.empty(), verify::is_paper_model(*model)),
                   o->yes);
        if (!o->plot.empty()) physical::check_plot_path(o->plot, o->force);
        check_output_paths({{"--json", o->json}, {"--plot", o->plot}}, o->force);
        const app::Verification v = app::run_verification(model, point, opts);
        if (!o->plot.empty()) physical::render_gnuplot(convergence_plot_script(v), o->plot, o->force);
        if (!o->json.empty()) write_output_file(o->json, v.json().dump(1) + "\n", o->force);
        const std::string tables_text = v.tables();
        const bool ok = v.ok();
        // With --json - the document owns stdout and the tables go to stderr.
        if (o->json == "-")
            std::cerr << tables_text;
        else
            write_stdout(tables_text);
        return ok ? 0 : 1;
    };
}

}  // namespace bristlebot::cli
