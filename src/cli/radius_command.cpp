// bristlebot radius: the radius of convergence in eta of the derived
// series at a numeric parameter point (src/resum/radius_report.h).
#include "app/bristlebot/convergence.h"
#include "app/request_point.h"
#include "cli/command.h"
#include "resum/pade.h"
#include "resum/radius_report.h"

#include <iostream>

namespace bristlebot::cli {

namespace {
using verify::kPaperPoint;
struct RadiusOptions {
    std::string order = "100";
    std::string at;
    std::string model = "bristlebot";
    std::string json;
    unsigned digits = 50;
    bool force = false;
    bool yes = false;
};
}  // namespace

Runner add_radius_command(CLI::App& app) {
    auto o = std::make_shared<RadiusOptions>();
    app.add_option("--order,-K", o->order,
                   "Expansion order K (at least 22 for an even mean-velocity series; 100 settles the Pade poles of the "
                   "bristle-bot to ~0.2%)")->type_name("INT")->default_str("100");
    app.add_option(
        "--at", o->at,
        std::string("Parameter values NAME=VALUE,... (every parameter needs a value). Default if omitted: the "
                    "model's example point; for the bristle-bot ") +
            kPaperPoint);
    // `--at xi=2 --at lambda=1/2` is `--at xi=2,lambda=1/2`.
    app.get_option("--at")->multi_option_policy(CLI::MultiOptionPolicy::Join)->delimiter(',');
    app.add_option("--model", o->model, "Model file, or a name under derivations/")->default_str("bristlebot");
    app.add_option("--digits", o->digits,
                   "Decimal digits of the CLN float ring the coefficients are derived in (0: complex double)")
        ->default_str("50");
    app.add_option("--json", o->json, "Write the JSON document to FILE ('-' for stdout)");
    app.add_flag("--force", o->force, "Overwrite an existing --json file");
    app.add_flag("--yes", o->yes,
                 "Run even if the request is estimated to take longer than the limit (README, Limits)");
    return [o]() {
        check_output_paths({{"--json", o->json}}, o->force);
        auto model = load_model(o->model);
        const ParameterPoint point = app::numeric_point(*model, o->at, "radius", app::kCommandLine);
        DerivationOptions opts;
        opts.order = parse_order(o->order);
        opts.reversal = false;
        opts.ring = o->digits > 0 ? RingKind::Float : RingKind::Double;
        opts.digits = o->digits;
        check_cost("radius --order " + std::to_string(opts.order) + " --digits " + std::to_string(opts.digits),
                   estimated_derive_seconds(opts, true), o->yes);
        OrderProgress progress;
        progress.attach(opts);
        const Derivation d = derive(model, point, opts);
        resum::RadiusReport report;
        try {
            report = resum::analyse_radius(d);
        } catch (const resum::PadeError& e) {
            throw UsageError(e.what());
        }
        if (!o->json.empty()) {
            write_output_file(o->json, resum::to_json(report).dump(1) + "\n", o->force);
            if (o->json == "-") return 0;
        }
        write_stdout(resum::format_table(report));
        return 0;
    };
}

}  // namespace bristlebot::cli
