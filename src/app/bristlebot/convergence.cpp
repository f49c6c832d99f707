#include "app/bristlebot/convergence.h"

#include <cln/float.h>
#include <cln/rational.h>
#include <cln/dfloat.h>

#include "emit/json_writer.h"
#include "app/bristlebot/ode_systems.h"
#include "verify/model_convergence.h"
#include "verify/verdict.h"

#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace bristlebot::verify {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Term {
    int k;
    double c, s;
};
// Per order j, the harmonics of one series as doubles.
using NumericSeries = std::vector<std::vector<Term>>;

template <class Value>
NumericSeries to_numeric(const std::vector<HarmonicList>& s, int order, Value value) {
    NumericSeries out;
    for (int j = 0; j <= order && j < int(s.size()); ++j) {
        std::vector<Term> terms;
        for (const auto& h : s[j]) terms.push_back({h.k, value(h.cos), value(h.sin)});
        out.push_back(std::move(terms));
    }
    return out;
}

// sum_{j<=K} eta^j x_j(tau), collapsed to one trigonometric polynomial.
struct TrigPoly {
    std::vector<double> a, b;  // a_k cos k tau + b_k sin k tau
    double operator()(double tau) const {
        double v = 0;
        for (std::size_t k = 0; k < a.size(); ++k) {
            if (a[k] == 0 && b[k] == 0) continue;
            v += a[k] * std::cos(double(k) * tau) + b[k] * std::sin(double(k) * tau);
        }
        return v;
    }
    double derivative(double tau) const {
        double v = 0;
        for (std::size_t k = 1; k < a.size(); ++k)
            v += double(k) * (b[k] * std::cos(double(k) * tau) - a[k] * std::sin(double(k) * tau));
        return v;
    }
};

TrigPoly truncate(const NumericSeries& s, double eta, int order) {
    TrigPoly p;
    double e = 1;
    for (int j = 0; j <= order && j < int(s.size()); ++j, e *= eta) {
        for (const auto& t : s[j]) {
            if (std::size_t(t.k) >= p.a.size()) {
                p.a.resize(t.k + 1, 0.0);
                p.b.resize(t.k + 1, 0.0);
            }
            p.a[t.k] += e * t.c;
            p.b[t.k] += e * t.s;
        }
    }
    if (p.a.empty()) p.a = p.b = {0.0};
    return p;
}

double power_sum(const std::vector<double>& coeff, double eta, int order) {
    double v = 0, e = 1;
    for (int j = 0; j <= order && j < int(coeff.size()); ++j, e *= eta) v += coeff[j] * e;
    return v;
}

double min_on_grid(const TrigPoly& p, int samples = 4096) {
    double m = std::numeric_limits<double>::infinity();
    for (int i = 0; i < samples; ++i) m = std::min(m, p(kTwoPi * i / samples));
    return m;
}

const GiNaC::realsymbol& symbol(const Model& m, const std::string& name) {
    const GiNaC::realsymbol* s = m.parameter_symbol(name);
    if (!s)
        throw UsageError("model '" + m.name() + "' has no parameter '" + name +
                         "' (verify needs the bristle-bot model)");
    return *s;
}

// Max difference on the common grid points (b's grid is a sub-grid of a's).
template <std::size_t N>
double sample_distance(const PeriodicOrbit<N>& a, const PeriodicOrbit<N>& b) {
    double d = 0;
    const std::size_t stride = a.samples.size() / b.samples.size();
    for (std::size_t i = 0; i < b.samples.size(); ++i)
        for (std::size_t c = 0; c < N; ++c) d = std::max(d, std::abs(a.samples[i * stride][c] - b.samples[i][c]));
    return d;
}

}  // namespace

bool is_paper_model(const Model& model) { return model.name() == "bristlebot"; }

ConvergenceReport run_convergence(std::shared_ptr<const Model> model, const ParameterPoint& point,
                                  const ConvergenceOptions& opt) {
    if (!point.all_numeric()) throw UsageError("verify needs a numeric value for every parameter (--at); none for " + point.missing(*model));
    check_request(opt.order, opt.etas);

    const Model& m = *model;
    const int K = opt.order;
    ConvergenceReport rep;
    rep.order = K;
    rep.etas = opt.etas;
    rep.tolerance = opt.shooting.integration.abs_tol;

    DerivationOptions dopt;
    dopt.order = K;
    dopt.reversal = false;
    const Derivation d = derive(model, point, dopt);
    auto value = [&](const GiNaC::ex& e) { return d.value(e); };

    rep.xi = value(symbol(m, "xi"));
    rep.lambda = value(symbol(m, "lambda"));
    rep.omega = value(symbol(m, "omega"));
    rep.c = value(symbol(m, "c"));
    if (m.angles().empty()) throw UsageError("verify needs the bristle-bot model (an angle parameter)");
    rep.tan_alpha = value(m.angles().front().tan_symbol);
    rep.point = point_in_declaration_order(point, m);
    const double alpha = std::atan(rep.tan_alpha);
    for (const char* name : {"theta", "w", "n", "f"})
        if (!d.series.count(name)) throw UsageError(std::string("model has no series '") + name + "'");

    const NumericSeries theta_s = to_numeric(d.series.at("theta"), K, value);
    const NumericSeries w_s = to_numeric(d.series.at("w"), K, value);
    const NumericSeries n_s = to_numeric(d.series.at("n"), K, value);
    const NumericSeries f_s = to_numeric(d.series.at("f"), K, value);
    std::vector<double> mean_w, r;
    for (const auto& e : d.mean_velocity) mean_w.push_back(value(e));
    for (const auto& e : d.forcing_amplitude) r.push_back(value(e));

    const double need = K + 1 - opt.slack;
    // Errors at both ends of a slope at the integration's round-off (at most
    // 100 times its tolerance, e.g. order 0, or a series exact at this point):
    // the slope measures noise, reported as exact at this tolerance.
    const double round_off = 100 * rep.tolerance;

    // 1. n-given system with the truncated tuned ansatz.
    if (opt.ngiven) {
        rep.ngiven_predicted = K + 1;
        for (std::size_t i = 0; i < opt.etas.size(); ++i) {
            const double eta = opt.etas[i];
            const TrigPoly n = truncate(n_s, eta, K), th = truncate(theta_s, eta, K), w = truncate(w_s, eta, K);
            const NormalizedParams p{rep.xi, rep.lambda, rep.omega, alpha, rep.c * eta * eta};
            const NGivenSystem sys = in_context(
                "n-given system at eta=" + short_number(eta) + " (tuned n through eta^" + std::to_string(K) + ")",
                [&] { return NGivenSystem(p, n); });
            const auto o = in_context("n-given system at eta=" + short_number(eta), [&] {
                return find_periodic_orbit(sys, {th(0.0), w(0.0)}, opt.shooting);
            });
            NGivenRow row;
            row.eta = eta;
            for (std::size_t k = 0; k < o.samples.size(); ++k) {
                row.err_theta = std::max(row.err_theta, std::abs(o.samples[k][0] - th(o.t[k])));
                row.err_w = std::max(row.err_w, std::abs(o.samples[k][1] - w(o.t[k])));
            }
            row.floquet = o.spectral_radius();
            row.residual = o.residual;
            row.min_n = min_on_grid(n);
            row.order_theta = row.order_w = kNaN;
            if (i > 0) {
                const auto& prev = rep.ngiven.back();
                row.order_theta = observed_order(prev.err_theta, row.err_theta, prev.eta, eta);
                row.order_w = observed_order(prev.err_w, row.err_w, prev.eta, eta);
                const std::string range = eta_range("eta", prev.eta, eta);
                rep.judge_slope("n-given theta", prev.err_theta, row.err_theta, row.order_theta, need, range,
                                round_off);
                rep.judge_slope("n-given w", prev.err_w, row.err_w, row.order_w, need, range, round_off);
            }
            rep.judge_floquet("n-given orbit at eta=" + short_number(eta), row.floquet);
            rep.ngiven.push_back(row);
            if (opt.tolerance_check && i + 1 == opt.etas.size()) {
                const auto loose = find_periodic_orbit(sys, o.q, loosened(opt.shooting, 100.0));
                rep.ngiven_tolerance_check = sample_distance(o, loose);
            }
        }
    }

    // 2. forced system, f = omega^2 r0 sin tau, r0 = sum_{j<=K} r_j eta^j.
    if (opt.forced) {
        rep.forced_predicted = (K % 2 == 0) ? K + 2 : K + 1;
        for (std::size_t i = 0; i < opt.etas.size(); ++i) {
            const double eta = opt.etas[i];
            ForcedRow row;
            row.eta = eta;
            row.r0 = power_sum(r, eta, K);
            const NormalizedParams p{rep.xi, rep.lambda, rep.omega, alpha, rep.c * eta * eta};
            const ForcedSystem sys(p, row.r0);
            // The series' forcing is A cos + B sin = R sin(tau + beta); the forced
            // orbit is the series shifted by beta: guess x_series(-beta).
            const TrigPoly f = truncate(f_s, eta, K), th = truncate(theta_s, eta, K), w = truncate(w_s, eta, K);
            const double A = f.a.size() > 1 ? f.a[1] : 0.0, B = f.b.size() > 1 ? f.b[1] : 0.0;
            const double tau0 = -std::atan2(A, B);
            const auto o =
                in_context("forced system at eta=" + short_number(eta) + ", r0=" + short_number(row.r0, 10), [&] {
                    return find_periodic_orbit(sys, {th(tau0), th.derivative(tau0), w(tau0)}, opt.shooting);
                });
            row.mean_measured = o.mean[2];
            row.mean_series = power_sum(mean_w, eta, K);
            row.err = std::abs(row.mean_measured - row.mean_series);
            row.floquet = o.spectral_radius();
            row.residual = o.residual;
            row.order = kNaN;
            if (i > 0) {
                const auto& prev = rep.forced.back();
                row.order = observed_order(prev.err, row.err, prev.eta, eta);
                rep.judge_slope("forced mean(w)", prev.err, row.err, row.order, need, eta_range("eta", prev.eta, eta),
                                round_off);
            }
            rep.judge_floquet("forced orbit at eta=" + short_number(eta), row.floquet);
            rep.forced.push_back(row);
            if (opt.tolerance_check && i + 1 == opt.etas.size()) {
                const auto loose = find_periodic_orbit(sys, o.q, loosened(opt.shooting, 100.0));
                rep.forced_tolerance_check = std::abs(loose.mean[2] - o.mean[2]);
            }
        }
    }

    // 3. reversal frequency, xi = lambda omega^2, omega symbolic in the derivation.
    if (opt.reversal) {
        std::map<std::string, GiNaC::numeric> given;  // the point without xi and omega
        for (const auto& e : point.entries()) {
            if (e.derived() || e.name == "xi" || e.name == "omega") continue;
            if (!GiNaC::is_a<GiNaC::numeric>(e.value))
                throw std::logic_error("given parameter " + e.name + " not a number");
            given.emplace(e.name, GiNaC::ex_to<GiNaC::numeric>(e.value));
        }
        const ParameterPoint rpoint = ParameterPoint::from_values(given, m);
        DerivationOptions ropt;
        ropt.order = std::max(K, 4);
        ropt.reversal = true;
        rep.reversal_order = ropt.order;
        const Derivation dr = derive(model, rpoint, ropt);
        const GiNaC::realsymbol& omega_sym = symbol(m, "omega");
        const GiNaC::ex lambda_ex = GiNaC::ex(symbol(m, "lambda")).subs(rpoint.substitutions());
        const GiNaC::ex c_ex = GiNaC::ex(symbol(m, "c")).subs(rpoint.substitutions());
        const double lam = dr.value(lambda_ex), cc = dr.value(c_ex);
        const double tan_a = dr.value(GiNaC::ex(m.angles().front().tan_symbol).subs(rpoint.substitutions()));
        const double alpha_r = std::atan(tan_a);

        int top = 0;  // highest even p with delta_p
        for (std::size_t p = 0; p < dr.omega_inv.size(); ++p) {
            rep.delta.push_back(dr.value(dr.omega_inv[p]));
            if (p % 2 == 0) top = int(p);
        }
        if (rep.delta.size() < 3) throw std::runtime_error("engine gave no delta_2 for the reversal frequency");
        rep.reversal_predicted = top + 2;

        // The tuned n as a polynomial in eta with coefficients evaluated at omega.
        const auto& n_sym = dr.series.at("n");
        auto n_at = [&](double omega) {
            // omega as the exact rational value of the double: a floating
            // numeric here would make GiNaC evaluate in double precision, in
            // its hash order, before Derivation::value rounds from 40 digits.
            const GiNaC::exmap sub{{omega_sym, GiNaC::numeric(cln::rational(cln::cl_DF(omega)))}};
            return to_numeric(n_sym, ropt.order, [&](const GiNaC::ex& e) { return dr.value(e.subs(sub)); });
        };
        for (std::size_t i = 0; i < opt.etas.size(); ++i) {
            const double eta = opt.etas[i];
            ReversalRow row;
            row.eta = eta;
            double last_floquet = 0;
            auto mean_w_at = [&](double omega) {
                ++row.evaluations;
                const NumericSeries ns = n_at(omega);
                const TrigPoly n = truncate(ns, eta, ropt.order);
                const NormalizedParams p{lam * omega * omega, lam, omega, alpha_r, cc * eta * eta};
                const std::string where =
                    "reversal search at eta=" + short_number(eta) + ", omega=" + short_number(omega, 12);
                const NGivenSystem sys = in_context(where, [&] { return NGivenSystem(p, n); });
                const auto o = in_context(where, [&] { return find_periodic_orbit(sys, {1.0, 0.0}, opt.shooting); });
                last_floquet = o.spectral_radius();
                rep.judge_floquet("reversal orbit at eta=" + short_number(eta) + ", omega=" + short_number(omega, 10),
                                  last_floquet);
                return o.mean[1];
            };
            row.omega_series = power_sum(rep.delta, eta, int(rep.delta.size()) - 1);
            // Bracket around the series value, widening up to [0.5, 2].
            double lo = row.omega_series, hi = row.omega_series, flo = 0, fhi = 0;
            bool bracketed = false;
            for (double h = 4 * std::max(std::abs(rep.delta[2]) * eta * eta, 1e-6); !bracketed; h *= 4) {
                lo = std::max(0.5, row.omega_series - h);
                hi = std::min(2.0, row.omega_series + h);
                flo = mean_w_at(lo);
                fhi = mean_w_at(hi);
                bracketed = (flo <= 0) != (fhi <= 0);
                if (!bracketed && lo <= 0.5 && hi >= 2.0)
                    throw NumericFailure("mean(w) does not change sign for omega in [0.5, 2] at eta=" +
                                         short_number(eta) + " (" + rep.point + ")");
            }
            std::uintmax_t iters = 100;
            const auto root = boost::math::tools::toms748_solve(
                mean_w_at, lo, hi, flo, fhi, [](double a, double b) { return std::abs(a - b) <= 1e-14; }, iters);
            row.omega_numeric = 0.5 * (root.first + root.second);
            mean_w_at(row.omega_numeric);
            row.floquet = last_floquet;
            row.err = std::abs(row.omega_numeric - row.omega_series);
            row.leading_correction = std::abs(rep.delta[2] * eta * eta);
            row.order = kNaN;
            if (i > 0) {
                const auto& prev = rep.reversal.back();
                row.order = observed_order(prev.err, row.err, prev.eta, eta);
                rep.judge_slope("reversal omega", prev.err, row.err, row.order, rep.reversal_predicted - opt.slack,
                                eta_range("eta", prev.eta, eta), round_off);
            }
            if (eta <= 0.05 && !(row.err < 0.1 * row.leading_correction))
                rep.failures.push_back("reversal omega at eta=" + short_number(eta) + ": error " +
                                       short_number(row.err) + " not far below the leading correction " +
                                       short_number(row.leading_correction));
            rep.reversal.push_back(row);
        }
    }

    // Integration error must be 100x below the smallest measured series error.
    // The global error scales like the tolerance (measured: 10x per decade of
    // tol, forced and n-given, eta = 0.025), so the tight solve's error is about
    // |orbit(tol) - orbit(100 tol)| / 100: require that difference < smallest.
    if (opt.tolerance_check && !rep.ngiven.empty()) {
        const double smallest = std::min(rep.ngiven.back().err_theta, rep.ngiven.back().err_w);
        if (!(rep.ngiven_tolerance_check < smallest))
            rep.failures.push_back(
                "n-given: integration error estimate " + short_number(rep.ngiven_tolerance_check / 100) +
                " (|tol - 100 tol| / 100) not 100x below the smallest series error " + short_number(smallest));
    }
    if (opt.tolerance_check && !rep.forced.empty()) {
        const double smallest = rep.forced.back().err;
        if (!(rep.forced_tolerance_check < smallest))
            rep.failures.push_back(
                "forced: integration error estimate " + short_number(rep.forced_tolerance_check / 100) +
                " (|tol - 100 tol| / 100) not 100x below the smallest series error " + short_number(smallest));
    }
    return rep;
}

nlohmann::ordered_json to_json(const ConvergenceReport& r) {
    nlohmann::ordered_json j;
    j["point"] = r.point;
    j["parameters"] = {{"xi", r.xi}, {"lambda", r.lambda}, {"omega", r.omega}, {"tan_alpha", r.tan_alpha}, {"c", r.c}};
    j["order"] = r.order;
    j["eta"] = r.etas;
    j["integration_tolerance"] = r.tolerance;
    j["slack"] = 0.3;
    if (!r.ngiven.empty()) {
        auto& s = j["ngiven"];
        s["predicted_order"] = int(r.ngiven_predicted);
        s["tolerance_vs_100x_difference"] = r.ngiven_tolerance_check;
        s["rows"] = nlohmann::ordered_json::array();
        for (const auto& x : r.ngiven)
            s["rows"].push_back({{"eta", x.eta},
                                 {"err_theta", x.err_theta},
                                 {"err_w", x.err_w},
                                 {"order_theta", json_number(x.order_theta)},
                                 {"order_w", json_number(x.order_w)},
                                 {"max_floquet", x.floquet},
                                 {"residual", x.residual},
                                 {"min_n", x.min_n}});
    }
    if (!r.forced.empty()) {
        auto& s = j["forced"];
        s["predicted_order"] = int(r.forced_predicted);
        s["tolerance_vs_100x_difference"] = r.forced_tolerance_check;
        s["rows"] = nlohmann::ordered_json::array();
        for (const auto& x : r.forced)
            s["rows"].push_back({{"eta", x.eta},
                                 {"r0", x.r0},
                                 {"mean_w", x.mean_measured},
                                 {"mean_w_series", x.mean_series},
                                 {"err", x.err},
                                 {"order", json_number(x.order)},
                                 {"max_floquet", x.floquet},
                                 {"residual", x.residual}});
    }
    if (!r.reversal.empty()) {
        auto& s = j["reversal"];
        s["series_order"] = r.reversal_order;
        s["delta"] = r.delta;
        s["predicted_order"] = int(r.reversal_predicted);
        s["rows"] = nlohmann::ordered_json::array();
        for (const auto& x : r.reversal)
            s["rows"].push_back({{"eta", x.eta},
                                 {"omega_numeric", x.omega_numeric},
                                 {"omega_series", x.omega_series},
                                 {"err", x.err},
                                 {"order", json_number(x.order)},
                                 {"leading_correction", x.leading_correction},
                                 {"max_floquet", x.floquet}});
    }
    add_verdict(j, r);
    return j;
}

std::string format_tables(const ConvergenceReport& r) {
    std::ostringstream os;
    char buf[512];
    auto ord = [](double v) { return std::isnan(v) ? std::string("     -") : short_number(v, 4); };
    os << "verify     order K = " << r.order << " at " << r.point << "\n";
    std::snprintf(buf, sizeof buf,
                  "           xi=%.10g lambda=%.10g omega=%.10g tan_alpha=%.10g c=%.10g, eps = c eta^2; "
                  "integration tol %.0e\n",
                  r.xi, r.lambda, r.omega, r.tan_alpha, r.c, r.tolerance);
    os << buf;
    if (!r.ngiven.empty()) {
        os << "\nn-given system, n = tuned ansatz through eta^" << r.order << "; max over the orbit of |x - x_K|"
           << " (predicted order " << r.ngiven_predicted << ", pass if >= " << r.ngiven_predicted - 0.3 << ")\n";
        std::snprintf(buf, sizeof buf, "%8s %12s %8s %12s %8s %10s %10s\n", "eta", "err theta", "order", "err w",
                      "order", "|Floquet|", "min n");
        os << buf;
        for (const auto& x : r.ngiven) {
            std::snprintf(buf, sizeof buf, "%8g %12.4e %8s %12.4e %8s %10.6f %10.6f\n", x.eta, x.err_theta,
                          ord(x.order_theta).c_str(), x.err_w, ord(x.order_w).c_str(), x.floquet, x.min_n);
            os << buf;
        }
        os << "  integration check at the smallest eta: |orbit(tol) - orbit(100 tol)| = "
           << short_number(r.ngiven_tolerance_check, 3) << " (error of the tol run ~ 1/100 of it)\n";
    }
    if (!r.forced.empty()) {
        os << "\nforced system, f = omega^2 r0 sin tau, r0 = sum_{j<=K} r_j eta^j; |mean(w) - sum_{j<=K} eta^j "
              "mean(w_j)|"
           << " (predicted order " << r.forced_predicted << ", pass if >= " << r.order + 1 - 0.3 << ")\n";
        std::snprintf(buf, sizeof buf, "%8s %12s %18s %18s %12s %8s %10s\n", "eta", "r0", "mean(w)", "series", "error",
                      "order", "|Floquet|");
        os << buf;
        for (const auto& x : r.forced) {
            std::snprintf(buf, sizeof buf, "%8g %12.8f %18.12e %18.12e %12.4e %8s %10.6f\n", x.eta, x.r0,
                          x.mean_measured, x.mean_series, x.err, ord(x.order).c_str(), x.floquet);
            os << buf;
        }
        os << "  integration check at the smallest eta: |mean(tol) - mean(100 tol)| = "
           << short_number(r.forced_tolerance_check, 3) << " (error of the tol run ~ 1/100 of it)\n";
    }
    if (!r.reversal.empty()) {
        os << "\nreversal, xi = lambda omega^2, n-given system with the tuned n through eta^" << r.reversal_order
           << "; root of mean(w) in omega vs sum_p eta^p delta_p (";
        for (std::size_t p = 0; p < r.delta.size(); ++p)
            if (r.delta[p] != 0) os << (p ? ", " : "") << "delta_" << p << "=" << short_number(r.delta[p], 10);
        os << "; predicted order " << r.reversal_predicted << ")\n";
        std::snprintf(buf, sizeof buf, "%8s %18s %18s %12s %8s %12s %10s\n", "eta", "omega (root)", "omega (series)",
                      "error", "order", "eta^2 d2", "|Floquet|");
        os << buf;
        for (const auto& x : r.reversal) {
            std::snprintf(buf, sizeof buf, "%8g %18.14f %18.14f %12.4e %8s %12.4e %10.6f\n", x.eta, x.omega_numeric,
                          x.omega_series, x.err, ord(x.order).c_str(), x.leading_correction, x.floquet);
            os << buf;
        }
    }
    os << "\nmax |Floquet multiplier| over all orbits: " << short_number(r.max_floquet, 6) << "\n";
    os << verdict_lines(r);
    return os.str();
}

}  // namespace bristlebot::verify
