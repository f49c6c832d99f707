#include "verify/model_convergence.h"

#include "emit/json_writer.h"
#include "series/irrational_constant.h"
#include "series/scoped_digits.h"
#include "numerics/compiled_system.h"
#include "verify/model_system.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace bristlebot::verify {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The highest harmonic of a series up to order K (at least 1).
int highest_harmonic(const Derivation& d, const std::string& name, int order) {
    int k = 1;
    const auto& s = d.series.at(name);
    for (int j = 0; j <= order && j < int(s.size()); ++j)
        for (const Harmonic& h : s[std::size_t(j)]) k = std::max(k, h.k);
    return k;
}

// Fourier coefficients a_k, b_k of uniform samples over one period.
std::pair<double, double> fourier(const std::vector<double>& x, const std::vector<double>& t, int k) {
    double a = 0, b = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        a += x[i] * std::cos(double(k) * t[i]);
        b += x[i] * std::sin(double(k) * t[i]);
    }
    const double scale = (k == 0 ? 1.0 : 2.0) / double(x.size());
    return {a * scale, b * scale};
}

}  // namespace

Derivation derivation_at_point(std::shared_ptr<const Model> model, const ParameterPoint& point, int order) {
    DerivationOptions dopt;
    dopt.order = order;
    dopt.reversal = false;
    try {
        return derive(model, point, dopt);
    } catch (const IrrationalConstant&) {
        dopt.ring = RingKind::Float;
        dopt.digits = ScopedDigits::for_double;
        return derive(model, point, dopt);
    }
}

ModelConvergenceReport run_model_convergence(std::shared_ptr<const Model> model, const ParameterPoint& point,
                                             const ModelConvergenceOptions& opt) {
    // (An empty point of a model without parameters is numeric too.)
    const bool parameterless = model->parameters().empty() && model->angles().empty();
    if (!point.all_numeric() && !parameterless)
        throw UsageError("verify needs a numeric value for every parameter (--at); none for " + point.missing(*model));
    check_request(opt.order, opt.etas);

    const Model& m = *model;
    const int K = opt.order;
    const ModelSystem system(model);
    const Derivation d = derivation_at_point(model, point, K);

    ModelConvergenceReport rep;
    rep.model = m.name();
    rep.small = m.small().get_name();
    rep.order = K;
    rep.predicted = K + 1;
    rep.slack = opt.slack;
    rep.etas = opt.etas;
    rep.tolerance = opt.shooting.integration.abs_tol;
    rep.program_size = system.program_size();
    for (const auto& s : system.state()) rep.state.push_back(s.function + std::string(std::size_t(s.derivative), '\''));
    rep.solved_for = system.solved_for();
    rep.point = point.entries().empty() ? std::string("(no parameters)") : point_in_declaration_order(point, *model);

    struct Tracked {
        std::string unknown;
        int harmonic;  // -1: max over the orbit
    };
    std::vector<Tracked> tracked;
    for (const std::string& u : system.unknowns()) {
        tracked.push_back({u, -1});
        rep.errors.push_back({u + " max", {}, {}, {}});
        for (int k = 0; k <= highest_harmonic(d, u, K); ++k) {
            tracked.push_back({u, k});
            rep.errors.push_back({u + " k=" + std::to_string(k), {}, {}, {}});
        }
    }
    const bool has_velocity = m.velocity().has_value();
    std::vector<double> mean_coefficients;
    if (has_velocity) {
        rep.errors.push_back({"mean(" + *m.velocity() + ")", {}, {}, {}});
        for (const auto& e : d.mean_velocity) mean_coefficients.push_back(d.value(e));
    }

    const std::size_t n = system.state().size();
    double scale = 1.0;  // max |unknown| over all orbits
    CompiledRhs smallest;
    CompiledOrbit smallest_orbit;
    for (std::size_t i = 0; i < opt.etas.size(); ++i) {
        const double eta = opt.etas[i];
        const std::string where = "model '" + m.name() + "' at " + rep.small + "=" + short_number(eta);
        CompiledRhs rhs = system.instantiate(d, eta, K);
        std::vector<double> guess;
        for (const auto& s : system.state())
            guess.push_back(ModelSystem::truncated(d, s.function, eta, K).value(0.0, s.derivative));
        const CompiledOrbit o = in_context(where, [&] { return find_compiled_orbit(rhs, guess, opt.shooting); });

        // Every unknown on the sample grid (algebraic ones from the program).
        const std::size_t samples = o.samples.size();
        std::vector<std::vector<double>> results(samples, std::vector<double>(rhs.results()));
        for (std::size_t s = 0; s < samples; ++s) rhs.evaluate(o.samples[s].data(), o.t[s], results[s].data());
        auto unknown_samples = [&](const std::string& u) {
            const std::size_t loc = system.locate(u);
            std::vector<double> x(samples);
            for (std::size_t s = 0; s < samples; ++s) x[s] = loc < n ? o.samples[s][loc] : results[s][loc];
            return x;
        };
        std::size_t row = 0;
        for (const std::string& u : system.unknowns()) {
            const std::vector<double> x = unknown_samples(u);
            const TrigSeries series = ModelSystem::truncated(d, u, eta, K);
            double max_err = 0;
            for (std::size_t s = 0; s < samples; ++s) {
                max_err = std::max(max_err, std::abs(x[s] - series.value(o.t[s])));
                scale = std::max(scale, std::abs(x[s]));
            }
            rep.errors[row++].error.push_back(max_err);
            while (row < tracked.size() && tracked[row].unknown == u && tracked[row].harmonic >= 0) {
                const int k = tracked[row].harmonic;
                const auto [a, b] = fourier(x, o.t, k);
                const double A = std::size_t(k) < series.a.size() ? series.a[std::size_t(k)] : 0.0;
                const double B = std::size_t(k) < series.b.size() ? series.b[std::size_t(k)] : 0.0;
                rep.errors[row++].error.push_back(std::hypot(a - A, b - B));
            }
        }
        if (has_velocity) {
            const std::vector<double> v = unknown_samples(*m.velocity());
            const double measured = periodic_mean(v);
            double series = 0, power = 1;
            for (int j = 0; j <= K && j < int(mean_coefficients.size()); ++j, power *= eta)
                series += power * mean_coefficients[std::size_t(j)];
            rep.mean_measured.push_back(measured);
            rep.mean_series.push_back(series);
            rep.errors.back().error.push_back(std::abs(measured - series));
        }
        OrbitRow orow{eta, o.spectral_radius, o.residual, o.newton_iterations};
        rep.orbits.push_back(orow);
        rep.judge_floquet("orbit at " + rep.small + "=" + short_number(eta), o.spectral_radius);
        if (i + 1 == opt.etas.size()) {
            smallest = std::move(rhs);
            smallest_orbit = o;
        }
    }

    // Integration error: the smallest-eta orbit re-solved at 100x looser
    // tolerance (its error is ~1/100 of the difference; the floor keeps 10x margin).
    if (opt.tolerance_check) {
        const CompiledOrbit loose = in_context("model '" + m.name() + "' (tolerance check)", [&] {
            return find_compiled_orbit(smallest, smallest_orbit.q, loosened(opt.shooting, 100.0));
        });
        const std::size_t stride = smallest_orbit.samples.size() / loose.samples.size();
        for (std::size_t s = 0; s < loose.samples.size(); ++s)
            for (std::size_t c = 0; c < n; ++c)
                rep.tolerance_check = std::max(rep.tolerance_check,
                                               std::abs(smallest_orbit.samples[s * stride][c] - loose.samples[s][c]));
    }
    rep.floor = std::max(rep.tolerance_check / 10.0, 1e-12 * scale);

    const double need = rep.predicted - opt.slack;
    for (ErrorSeries& e : rep.errors) {
        for (std::size_t i = 0; i < e.error.size(); ++i) {
            e.below_floor.push_back(!(e.error[i] > rep.floor));
            double order = kNaN;
            if (i > 0 && !e.below_floor[i] && !e.below_floor[i - 1]) {
                order = observed_order(e.error[i - 1], e.error[i], opt.etas[i - 1], opt.etas[i]);
                rep.judge_order(e.quantity, order, need, eta_range(rep.small, opt.etas[i - 1], opt.etas[i]));
            }
            e.order.push_back(order);
        }
    }
    return rep;
}

nlohmann::ordered_json to_json(const ModelConvergenceReport& r) {
    nlohmann::ordered_json j;
    j["model"] = r.model;
    j["point"] = r.point;
    j["order"] = r.order;
    j["small"] = r.small;
    j["eta"] = r.etas;
    j["state"] = r.state;
    j["solved_for"] = r.solved_for;
    j["integration_tolerance"] = r.tolerance;
    j["predicted_order"] = int(r.predicted);
    j["slack"] = r.slack;
    j["tolerance_vs_100x_difference"] = r.tolerance_check;
    j["roundoff_floor"] = r.floor;
    auto& errs = j["errors"];
    errs = nlohmann::ordered_json::array();
    for (const auto& e : r.errors) {
        nlohmann::ordered_json x;
        x["quantity"] = e.quantity;
        x["error"] = e.error;
        x["order"] = nlohmann::ordered_json::array();
        for (double o : e.order) x["order"].push_back(json_number(o));
        x["below_floor"] = e.below_floor;
        errs.push_back(x);
    }
    if (!r.mean_measured.empty()) {
        j["mean_velocity"] = {{"measured", r.mean_measured}, {"series", r.mean_series}};
    }
    j["orbits"] = nlohmann::ordered_json::array();
    for (const auto& o : r.orbits)
        j["orbits"].push_back({{"eta", o.eta},
                               {"max_floquet", o.floquet},
                               {"residual", o.residual},
                               {"newton_iterations", o.newton_iterations}});
    add_verdict(j, r);
    return j;
}

std::string point_in_declaration_order(const ParameterPoint& point, const Model& model) {
    const auto rank = [&](const std::string& name) -> std::size_t {
        std::size_t i = 0;
        for (const auto& p : model.parameters()) {
            if (p.name == name) return i;
            ++i;
        }
        for (const auto& a : model.angles()) {
            if (a.name == name || a.tan_symbol.get_name() == name) return i;
            ++i;
        }
        return i;  // not declared: after the declared ones
    };
    std::vector<ParameterEntry> entries = point.entries();
    std::stable_sort(entries.begin(), entries.end(),
                     [&](const ParameterEntry& a, const ParameterEntry& b) { return rank(a.name) < rank(b.name); });
    std::string out;
    for (const auto& e : entries) out += (out.empty() ? "" : ", ") + e.name + "=" + exact_string(e.value);
    return out;
}

std::string format_tables(const ModelConvergenceReport& r) {
    std::ostringstream os;
    char buf[256];
    auto join = [](const std::vector<std::string>& v) {
        std::string s;
        for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
        return s;
    };
    os << "verify     model '" << r.model << "' (its own equations, integrated), order K = " << r.order << " at "
       << r.point << "\n";
    os << "           solved for " << join(r.solved_for) << "; state (" << join(r.state) << "); " << r.program_size
       << " instructions; integration tol " << short_number(r.tolerance, 1) << "\n";
    os << "\n|x - x_K|: max over the orbit and per harmonic k (|c_k - c_k,K|), observed order in parentheses"
       << " (predicted " << r.predicted << ", pass if >= " << r.predicted - r.slack
       << "; * = below the round-off floor " << short_number(r.floor, 3) << ", not judged)\n";
    std::snprintf(buf, sizeof buf, "%-14s", "quantity");
    os << buf;
    for (double e : r.etas) {
        std::snprintf(buf, sizeof buf, " %19s", (r.small + "=" + short_number(e)).c_str());
        os << buf;
    }
    os << "\n";
    for (const auto& e : r.errors) {
        std::snprintf(buf, sizeof buf, "%-14s", e.quantity.c_str());
        os << buf;
        // A starred (below-floor) cell's '*' takes the place of the next column's
        // separating blank, so its digits stay aligned with the column's others.
        bool starred = false;
        for (std::size_t i = 0; i < e.error.size(); ++i) {
            char tmp[64];
            std::snprintf(tmp, sizeof tmp, "%.3e", e.error[i]);
            std::string cell = tmp;
            if (!std::isnan(e.order[i])) {
                std::snprintf(tmp, sizeof tmp, " (%.2f)", e.order[i]);
                cell += tmp;
            }
            std::snprintf(buf, sizeof buf, starred ? "%19s" : " %19s", cell.c_str());
            os << buf;
            starred = e.below_floor[i];
            if (starred) os << '*';
        }
        os << "\n";
    }
    if (!r.mean_measured.empty()) {
        os << "\nmean velocity: integrated vs series\n";
        for (std::size_t i = 0; i < r.etas.size(); ++i) {
            std::snprintf(buf, sizeof buf, "%8g %22.15e %22.15e\n", r.etas[i], r.mean_measured[i], r.mean_series[i]);
            os << buf;
        }
    }
    os << "\norbits: max |Floquet multiplier| ";
    for (const auto& o : r.orbits) os << short_number(o.floquet, 6) << " ";
    os << "; integration check at the smallest " << r.small
       << ": |orbit(tol) - orbit(100 tol)| = " << short_number(r.tolerance_check, 3) << "\n";
    os << verdict_lines(r);
    return os.str();
}

}  // namespace bristlebot::verify
