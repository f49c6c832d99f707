#include "verify/model_convergence.h"

#include "emit/json_writer.h"
#include "series/irrational_constant.h"
#include "series/scoped_digits.h"
#include "numerics/compiled_system.h"
#include "verify/model_system.h"

// The determinant of a monodromy (Eigen's LU); Eigen 3.4's triangular kernels
// trip a GCC 12 -Wmaybe-uninitialized false positive.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/LU>
#pragma GCC diagnostic pop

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

// sum_{j <= K} eta^j c_j over the coefficients there are.
double partial_sum(const std::vector<double>& c, double eta, int K) {
    double sum = 0, power = 1;
    for (int j = 0; j <= K && j < int(c.size()); ++j, power *= eta) sum += power * c[std::size_t(j)];
    return sum;
}

// A periodic orbit of the compiled system, samples over the full
// dimension (state, then constants), resonant or not.
struct Orbit {
    std::vector<double> u;  // at tau = 0
    std::vector<double> t;
    std::vector<std::vector<double>> samples;
    double residual = 0, spectral_radius = 0;
    int newton_iterations = 0;
};

Orbit solve_orbit(const CompiledRhs& rhs, std::size_t constants, const std::vector<FourierCondition>& conditions,
                  const std::vector<double>& guess, const ShootingOptions& shooting) {
    Orbit out;
    if (constants == 0 && conditions.empty()) {
        CompiledOrbit o = find_compiled_orbit(rhs, guess, shooting);
        out.u = std::move(o.q);
        out.t = std::move(o.t);
        out.samples = std::move(o.samples);
        out.residual = o.residual;
        out.spectral_radius = o.spectral_radius;
        out.newton_iterations = o.newton_iterations;
        return out;
    }
    ResonantOrbit o = find_compiled_resonant_orbit(rhs, constants, conditions, guess, shooting);
    const std::vector<double> c(o.u.end() - std::ptrdiff_t(constants), o.u.end());
    for (auto& s : o.samples) s.insert(s.end(), c.begin(), c.end());
    out.u = std::move(o.u);
    out.t = std::move(o.t);
    out.samples = std::move(o.samples);
    out.residual = o.residual;
    for (const auto& mu : o.floquet_multipliers) out.spectral_radius = std::max(out.spectral_radius, std::abs(mu));
    out.newton_iterations = o.newton_iterations;
    return out;
}

// The model's normalizations as conditions on the integrated orbit: the
// coefficient's total value is its order-0 value (0 at every order above).
std::vector<FourierCondition> normalization_conditions(const ModelSystem& system, const Derivation& d) {
    const Model& m = system.model();
    std::vector<FourierCondition> out;
    for (const Normalization& nz : m.normalizations()) {
        const std::size_t loc = system.locate(nz.function);
        if (loc >= system.state().size())
            throw ModelError("model '" + m.name() + "': verify cannot impose the normalization of " + nz.function +
                             ", which enters without derivatives (it is not part of the integrated state)");
        out.push_back({loc, nz.harmonic, nz.sine, d.value(nz.zero_order_value)});
    }
    return out;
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

    // A resonant model: its constants are shooting unknowns too, fixed by
    // its normalizations (numerics/resonant_orbit.h).
    const bool resonant = m.resonant();
    const std::vector<FourierCondition> conditions = resonant ? normalization_conditions(system, d) : std::vector<FourierCondition>{};
    std::vector<std::vector<double>> constant_coefficients;
    for (const std::string& c : system.constants()) {
        const auto it = d.constants.find(c);
        if (it == d.constants.end()) throw InternalError("verify: the derivation has no constant " + c);
        std::vector<double> v;
        for (const auto& e : it->second) v.push_back(d.value(e));
        constant_coefficients.push_back(v);
        // c_0 .. c_{L-1} known: the error of their sum is O(eta^L).
        rep.errors.push_back({c, {}, {}, {}, double(v.size())});
    }
    rep.constants = system.constants();
    const bool monodromy_check = resonant && system.linear_in_state();
    if (monodromy_check) rep.errors.push_back({"|det(M - I)|", {}, {}, {}, 0.0});

    const std::size_t n = system.state().size();
    double scale = 1.0;  // max |unknown| over all orbits
    CompiledRhs smallest;
    Orbit smallest_orbit;
    for (std::size_t i = 0; i < opt.etas.size(); ++i) {
        const double eta = opt.etas[i];
        const std::string where = "model '" + m.name() + "' at " + rep.small + "=" + short_number(eta);
        CompiledRhs rhs = system.instantiate(d, eta, K);
        std::vector<double> guess;
        for (const auto& s : system.state())
            guess.push_back(ModelSystem::truncated(d, s.function, eta, K).value(0.0, s.derivative));
        std::vector<double> constants_series;
        for (const auto& v : constant_coefficients) constants_series.push_back(partial_sum(v, eta, K));
        guess.insert(guess.end(), constants_series.begin(), constants_series.end());
        const Orbit o =
            in_context(where, [&] { return solve_orbit(rhs, system.constants().size(), conditions, guess, opt.shooting); });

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
            const double series = partial_sum(mean_coefficients, eta, K);
            rep.mean_measured.push_back(measured);
            rep.mean_series.push_back(series);
            rep.errors[row++].error.push_back(std::abs(measured - series));
        }
        for (std::size_t c = 0; c < constants_series.size(); ++c) {
            const double measured = o.u[n + c];
            const double series = partial_sum(constant_coefficients[c], eta, K);
            scale = std::max(scale, std::abs(measured));
            rep.errors[row++].error.push_back(std::abs(measured - series));
        }
        if (monodromy_check) {
            // At the series' constants the monodromy matrix of the linear
            // system has the multiplier 1 the series' 2pi-periodic solution
            // predicts, up to the series error: det(M - I) = O(eta^(K+1)).
            std::vector<double> u(n, 0.0);
            u.insert(u.end(), constants_series.begin(), constants_series.end());
            const Eigen::MatrixXd M = in_context(where + " (monodromy at the series' constants)", [&] {
                return compiled_state_monodromy(rhs, constants_series.size(), u, opt.shooting.integration);
            });
            rep.errors[row++].error.push_back(
                std::abs((M - Eigen::MatrixXd::Identity(M.rows(), M.cols())).determinant()));
        }
        OrbitRow orow{eta, o.spectral_radius, o.residual, o.newton_iterations};
        rep.orbits.push_back(orow);
        // A resonant orbit need not attract: an autonomous one has the
        // multiplier 1, an eigenproblem's lie on the unit circle, and the
        // middle branch of a forced response is unstable. Reported, not judged.
        if (!resonant) rep.judge_floquet("orbit at " + rep.small + "=" + short_number(eta), o.spectral_radius);
        else rep.max_floquet = std::max(rep.max_floquet, o.spectral_radius);
        if (i + 1 == opt.etas.size()) {
            smallest = std::move(rhs);
            smallest_orbit = o;
        }
    }

    // Integration error: the smallest-eta orbit re-solved at 100x looser
    // tolerance (its error is ~1/100 of the difference; the floor keeps 10x margin).
    if (opt.tolerance_check) {
        const Orbit loose = in_context("model '" + m.name() + "' (tolerance check)", [&] {
            return solve_orbit(smallest, system.constants().size(), conditions, smallest_orbit.u,
                               loosened(opt.shooting, 100.0));
        });
        const std::size_t stride = smallest_orbit.samples.size() / loose.samples.size();
        for (std::size_t s = 0; s < loose.samples.size(); ++s)
            for (std::size_t c = 0; c < system.dimension(); ++c)
                rep.tolerance_check = std::max(rep.tolerance_check,
                                               std::abs(smallest_orbit.samples[s * stride][c] - loose.samples[s][c]));
    }
    rep.floor = std::max(rep.tolerance_check / 10.0, 1e-12 * scale);

    for (ErrorSeries& e : rep.errors) {
        const double need = (e.predicted > 0 ? e.predicted : rep.predicted) - opt.slack;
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
    if (!r.constants.empty()) j["constants"] = r.constants;
    auto& errs = j["errors"];
    errs = nlohmann::ordered_json::array();
    for (const auto& e : r.errors) {
        nlohmann::ordered_json x;
        x["quantity"] = e.quantity;
        x["error"] = e.error;
        x["order"] = nlohmann::ordered_json::array();
        for (double o : e.order) x["order"].push_back(json_number(o));
        x["below_floor"] = e.below_floor;
        if (e.predicted > 0) x["predicted_order"] = e.predicted;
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
        const std::string name =
            e.predicted > 0 && e.predicted != r.predicted ? e.quantity + " (p " + short_number(e.predicted) + ")" : e.quantity;
        std::snprintf(buf, sizeof buf, "%-14s", name.c_str());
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
    if (!r.constants.empty())
        os << "\nresonant: constants " << join(r.constants)
           << " shot with the orbit (normalizations as conditions); multipliers reported, not judged\n";
    os << "\norbits: max |Floquet multiplier| ";
    for (const auto& o : r.orbits) os << short_number(o.floquet, 6) << " ";
    os << "; integration check at the smallest " << r.small
       << ": |orbit(tol) - orbit(100 tol)| = " << short_number(r.tolerance_check, 3) << "\n";
    os << verdict_lines(r);
    return os.str();
}

}  // namespace bristlebot::verify
