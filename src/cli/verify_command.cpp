// bristlebot verify: the series against direct numerical integration
// (src/verify/convergence.h); tables on stdout, optional JSON.
#include "cli/command.h"
#include "verify/convergence.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace bristlebot::cli {

namespace {

constexpr const char* kDefaultPoint = "xi=2,lambda=1/2,tan_alpha=3/4,c=1/3";

struct VerifyOptions {
    std::string order = "2";
    std::string at;
    std::string eta = "0.2,0.1,0.05,0.025";
    std::string json;
    std::string model = "bristlebot";
    bool force = false;
    bool no_reversal = false;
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

}  // namespace

Runner add_verify_command(CLI::App& app) {
    auto o = std::make_shared<VerifyOptions>();
    app.add_option("--order,-K", o->order, "Expansion order K to verify (non-negative integer)")->default_str("2");
    app.add_option("--at", o->at,
                   std::string("Parameter values NAME=VALUE,...; every parameter must be numeric (xi = lambda*omega^2 "
                               "unless given). Default if omitted: ") +
                       kDefaultPoint + " (so omega = 2)");
    app.add_option("--eta", o->eta, "Decreasing values of eta, comma-separated")->default_str("0.2,0.1,0.05,0.025");
    app.add_option("--json", o->json, "Also write the results as JSON to FILE ('-' for stdout, tables then go to stderr)");
    app.add_option("--model", o->model, "Model file, or a name under derivations/")->default_str("bristlebot");
    app.add_flag("--no-reversal", o->no_reversal, "Skip the reversal-frequency check");
    app.add_flag("--force", o->force, "Overwrite an existing --json file");
    app.footer(
        "Checks, against periodic orbits of the integrated equations (RKF78, tol 1e-14):\n"
        "  n-given system (n = tuned ansatz through eta^K): max|theta - theta_K|, max|w - w_K| = O(eta^(K+1));\n"
        "  forced system (f = omega^2 r0 sin tau, r0 = sum r_j eta^j): mean(w) error O(eta^(K+1)), O(eta^(K+2)) for even K;\n"
        "  reversal (xi = lambda omega^2): root of mean(w) in omega vs 1 + eta^2 delta_2 (+ ...): O(eta^4).\n"
        "An order passes if observed >= predicted - 0.3 (parity can make it one higher).\n"
        "Exit status: 0 all passed, 1 an observed order misses its prediction or a Floquet multiplier\n"
        "is outside the unit circle, 2 bad input or numerical failure (e.g. n(tau) <= 0 for large eta).");
    return [o]() {
        auto model = load_model(o->model);
        verify::ConvergenceOptions opts;
        opts.order = parse_order(o->order);
        opts.etas = parse_etas(o->eta);
        opts.reversal = !o->no_reversal;
        const ParameterPoint point = ParameterPoint::parse(o->at.empty() ? kDefaultPoint : o->at, *model);
        if (!point.all_numeric()) throw UsageError("verify needs a numeric value for every parameter (--at)");
        if (!o->json.empty() && o->json != "-") {
            // Fail early on an existing file rather than after the computation.
            if (std::ifstream(o->json) && !o->force)
                throw UsageError("output file " + o->json + " exists (use --force to overwrite)");
        }
        const verify::ConvergenceReport report = verify::run_convergence(model, point, opts);
        if (!o->json.empty()) write_output(o->json, verify::to_json(report).dump(1) + "\n", o->force);
        (o->json == "-" ? std::cerr : std::cout) << verify::format_tables(report);
        return report.ok() ? 0 : 1;
    };
}

}  // namespace bristlebot::cli
