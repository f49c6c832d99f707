// bristlebot derive: run the engine and print a summary or the JSON document.
#include "app/application.h"
#include "app/request_point.h"
#include "check/residual_check.h"
#include "cli/command.h"
#include "cli/summary.h"
#include "emit/json_writer.h"
#include "model/canonical_print.h"

#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace bristlebot::cli {

namespace {

struct DeriveOptions {
    std::string order = "4";
    std::string at;
    std::string json;
    std::string model;
    std::string route;
    bool numeric = false;
    unsigned digits = 0;
    bool check = false;
    bool force = false;
    bool no_reversal = false;
    bool yes = false;
    bool symbolic = false;
};

}  // namespace

Runner add_derive_command(CLI::App& app) {
    auto o = std::make_shared<DeriveOptions>();
    app.add_option("--order,-K", o->order, "Expansion order K (non-negative integer)")->type_name("INT")->default_str("4");
    app.add_option(
        "--at", o->at,
        "Parameter values NAME=VALUE,... by the model's names (an angle in radians, or its tangent); exact "
        "rationals (3/2) or decimals. Left-out parameters stay symbolic; with --at, a model's `reversal` "
        "relation fills in its eliminated parameter (the bristle-bot's xi = lambda*omega^2) unless given. "
        "Default if omitted: the model's example point, if it declares one (the summary and the JSON say so)");
    // `--at xi=2 --at lambda=1/2` is `--at xi=2,lambda=1/2`.
    app.get_option("--at")->multi_option_policy(CLI::MultiOptionPolicy::Join)->delimiter(',');
    app.add_flag("--symbolic", o->symbolic, "Every parameter symbolic, even for a model with an example point");
    app.add_option("--json", o->json, "Write the JSON document to FILE ('-' for stdout)");
    app.add_option("--route", o->route,
                   "tuned: n an ansatz tuned so that f is sinusoidal, series in eta (section 3, the default); "
                   "forced: f = omega^2 r0 sin(tau) given and n unknown, series in r0 (the Appendix)")
        ->check(CLI::IsMember({"tuned", "forced"}));
    app.add_option("--model", o->model, "Model file, or a name under derivations/ (instead of --route)")
        ->default_str("bristlebot");
    app.add_flag("--numeric", o->numeric, "Floating-point coefficients (complex double, or CLN floats with --digits)");
    app.add_option("--digits", o->digits, "Decimal digits of the CLN floating-point ring (with --numeric)");
    app.add_flag("--check", o->check, "Also run the independent residual self-check");
    app.add_flag("--no-reversal", o->no_reversal, "Skip the reversal series (models with a `reversal` statement)");
    app.add_flag("--force", o->force, "Overwrite an existing --json file");
    app.add_flag("--yes", o->yes,
                 "Run even if the request is estimated to take longer than the limit (README, Limits)");
    return [o]() {
        if (!o->route.empty() && !o->model.empty()) throw UsageError("give either --route or --model, not both");
        const std::string model_name = !o->model.empty()      ? o->model
                                       : o->route == "forced" ? "bristlebot_forced"
                                                              : "bristlebot";
        auto model = load_model(model_name);
        DerivationOptions opts;
        opts.order = parse_order(o->order);
        opts.reversal = !o->no_reversal;
        const ParameterPoint point = app::derivation_point(*model, o->at, o->symbolic, app::kCommandLine);
        if (o->numeric) {
            if (!point.all_numeric()) throw UsageError("--numeric needs a value for every parameter (--at); none for " + point.missing(*model));
            opts.ring = o->digits > 0 ? RingKind::Float : RingKind::Double;
            opts.digits = o->digits;
        } else if (o->digits > 0) {
            throw UsageError("--digits needs --numeric");
        }
        check_cost("derive --order " + std::to_string(opts.order) + (o->numeric ? " --numeric" : "") +
                       (o->check ? " --check" : "") + (point.all_numeric() ? "" : " with symbolic parameters"),
                   estimated_derive_seconds(*model, opts, point.all_numeric()) +
                       (o->check ? app::estimated_check_seconds(opts.order, point.all_numeric()) : 0.0),
                   o->yes);
        check_output_paths({{"--json", o->json}}, o->force);
        OrderProgress progress;
        progress.attach(opts);
        const Derivation d = derive(model, point, opts);
        ResidualReport report;
        if (o->check) {
            // The self-check has no per-order progress of its own: say that it runs.
            if (progress.enabled()) {
                std::fprintf(stderr, "\rself-check: substituting the series into the equations ...   ");
                progress.mark_drawn();
            }
            report = check_residual(d);
        }
        progress.clear();
        if (!o->json.empty()) {
            write_output_file(o->json, to_json(d).dump(1) + "\n", o->force);
            if (o->json == "-") return (o->check && !report.ok) ? 1 : 0;
        }
        std::ostringstream text;
        print_summary(d, o->check ? &report : nullptr, text);
        if (o->json.empty())
            write_stdout(text.str());
        else
            std::cerr << text.str();
        return (o->check && !report.ok) ? 1 : 0;
    };
}

}  // namespace bristlebot::cli
