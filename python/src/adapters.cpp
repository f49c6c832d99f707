#include "adapters.h"

#include "base/errors.h"
#include "emit/json_writer.h"
#include "model/model_library.h"
#include "app/bristlebot/robot_file.h"
#include "app/bristlebot/sweep.h"
#include "app/bristlebot/convergence.h"
#include "app/request_cost.h"
#include "app/request_point.h"
#include "app/verification.h"

#include <filesystem>

#include <limits>

namespace bristlebot::python {

namespace fs = std::filesystem;

std::string derivation_document(const DeriveRequest& request) {
    auto model = load_model(request.model);
    DerivationOptions opts;
    opts.order = request.order;
    opts.reversal = request.reversal;
    const ParameterPoint point = app::derivation_point(*model, request.at, request.symbolic, app::kPython);
    if (request.numeric) {
        if (!point.all_numeric()) throw UsageError("numeric=True needs a value for every parameter (at=...); none for " + point.missing(*model));
        opts.ring = request.digits > 0 ? RingKind::Float : RingKind::Double;
        opts.digits = request.digits;
    } else if (request.digits > 0) {
        throw UsageError("digits needs numeric=True");
    }
    app::check_cost("derive(order=" + std::to_string(opts.order) + (request.numeric ? ", numeric=True" : "") + ")" +
                        (point.all_numeric() ? "" : " with symbolic parameters"),
                    app::estimated_derive_seconds(*model, opts, point.all_numeric()), request.yes, app::kPython);
    return to_json(derive(model, point, opts)).dump(1) + "\n";
}

std::string verify_document(const VerifyRequest& request) {
    auto model = load_model(request.model);
    app::VerificationOptions opts;
    opts.order = request.order;
    opts.etas = request.etas;
    opts.reversal = request.reversal;
    const ParameterPoint point = app::numeric_point(*model, request.at, "verify", app::kPython);
    app::check_cost("verify(order=" + std::to_string(opts.order) + ")",
                    app::estimated_verify_seconds(opts.order, opts.etas.empty(),
                                                  verify::is_paper_model(*model)),
                    request.yes, app::kPython);
    return app::run_verification(model, point, opts).json().dump(1) + "\n";
}

SweepTable sweep_table(const SweepRequest& request) {
    physical::Robot robot;
    if (!request.robot.empty())
        robot = physical::read_robot_file(robot_file_path(request.robot));
    else
        robot.name = "set=...";
    if (!request.set.empty()) physical::apply_overrides(robot, request.set);
    physical::validate(robot);
    physical::SweepOptions opt;
    opt.from_hz = request.from_hz;
    opt.to_hz = request.to_hz;
    opt.points = request.points;
    opt.order = request.order;
    opt.simulate = request.simulate;
    opt.threads = request.threads;
    const physical::SweepResult r = physical::run_sweep(load_model(request.model), robot, opt);

    // The columns of physical::sweep_csv, in its order.
    SweepTable t;
    t.robot_name = r.robot.name;
    t.columns = physical::sweep_csv_columns(r);
    const int top = r.options.order - r.options.order % 2;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const physical::SweepRow& row : r.rows) {
        const physical::SeriesAtPoint& s = row.series;
        // As in the CSV: outside the model's regime the speeds are missing (NaN here, empty there).
        const bool series_ok = row.status == physical::PointStatus::Ok,
                   sim_ok = row.sim_status == physical::PointStatus::Ok;
        std::vector<double> v = {row.f_hz,      s.Omega, s.normalized.omega, s.normalized.xi, s.normalized.lambda,
                                 s.eta_leading, s.min_n};
        for (int K = 2; K <= r.options.order; K += 2) v.push_back(series_ok ? s.vbar(K) : nan);
        v.push_back(series_ok ? s.vbar(top) / r.robot.body_length : nan);
        if (r.options.simulate)
            for (double x : {row.sim.vbar, row.sim.vbar / r.robot.body_length, row.sim.max_floquet, row.sim.min_n})
                v.push_back(sim_ok ? x : nan);
        std::vector<std::string> status{physical::status_name(row.status)};
        if (r.options.simulate) status.push_back(physical::status_name(row.sim_status));
        if (v.size() + status.size() != t.columns.size())
            throw InternalError("sweep table: columns and values disagree");
        for (std::size_t c = 0; c < v.size(); ++c) t.values[t.columns[c]].push_back(v[c]);
        for (std::size_t c = 0; c < status.size(); ++c) t.labels[t.columns[v.size() + c]].push_back(status[c]);
    }
    const auto& rv = r.reversal;
    t.reversal = {{"Omega_leading", rv.Omega_leading},
                  {"Omega_2", rv.Omega_2},
                  {"Omega_4", rv.Omega_4},
                  {"delta2", rv.delta2},
                  {"delta4", rv.delta4},
                  {"r0", rv.r0},
                  {"eps", rv.eps}};
    t.simulated_reversal_hz = r.simulated_reversal_hz;
    return t;
}

}  // namespace bristlebot::python
