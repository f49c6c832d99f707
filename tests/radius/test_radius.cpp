// Checks of `bristlebot radius` (src/resum):
//   known_radius  the test system derivations/modulated_pole.model, whose
//                 periodic solution 1/(a + eta cos tau) is known in closed form
//                 (docs/radius.md): every estimator recovers the radius a of
//                 mean(x) = 1/sqrt(a^2 - eta^2) and of x within 2%, for a = 3/2, 3/5.
//   bristlebot    at the default point: with R the estimated radius of mean(w),
//                 the truncated series at eta = R/2 approaches the mean velocity
//                 of the directly integrated periodic orbit monotonically as K
//                 grows, and at eta = 0.9 R the diagonal Pade approximant of
//                 mean(w) is at least as accurate as the truncated series of the
//                 same order.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "engine/derivation.h"
#include "app/bristlebot/ode_systems.h"
#include "numerics/periodic_orbit.h"
#include "resum/pade.h"
#include "resum/radius_report.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

using namespace bristlebot;

namespace {

void verify(bool ok, const std::string& what) {
    std::cout << (ok ? "PASS: " : "FAIL: ") << what << "\n";
    CHECK_MESSAGE(ok, what);
}

std::string num(double v, const char* f = "%.6g") {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

std::shared_ptr<const Model> model(const std::string& name) {
    return std::make_shared<const Model>(
        Model::from_file(std::string(BRISTLEBOT_DERIVATIONS_DIR) + "/" + name + ".model"));
}

Derivation derive_at(const std::shared_ptr<const Model>& m, const std::string& at, int K, unsigned digits) {
    DerivationOptions o;
    o.order = K;
    o.reversal = false;
    o.ring = digits ? RingKind::Float : RingKind::Double;
    o.digits = digits;
    return derive(m, ParameterPoint::parse(at, *m), o);
}

void known_radius() {
    const auto m = model("modulated_pole");
    for (const auto& [at, a] : {std::pair{"a=3/2", 1.5}, std::pair{"a=3/5", 0.6}}) {
        const resum::RadiusReport r = resum::analyse_radius(derive_at(m, at, 60, 30));
        for (const auto& s : r.series)
            for (const resum::RadiusEstimate* e : {&s.root, &s.ratio, &s.pade})
                verify(e->ok && std::fabs(e->radius / a - 1) < 0.02,
                       std::string(at) + ": " + e->method + " radius of " + s.name + " = " + num(e->radius) +
                           " (exact " + num(a) + ", within 2%)");
    }
}

// Mean of w over the periodic orbit of the n-given system, n = sum_{j<=K} eta^j n_j.
double integrated_mean(const Derivation& d, double eta) {
    auto value = [&](const GiNaC::ex& e) { return static_cast<double>(resum::to_long_double(e)); };
    const auto& n_series = d.series.at("n");
    std::vector<double> a, b;  // n = sum a_k cos k tau + b_k sin k tau
    double p = 1;
    for (std::size_t j = 0; j < n_series.size(); ++j, p *= eta)
        for (const Harmonic& h : n_series[j]) {
            if (static_cast<std::size_t>(h.k) >= a.size()) a.resize(h.k + 1, 0.0), b.resize(h.k + 1, 0.0);
            a[h.k] += p * value(h.cos);
            b[h.k] += p * value(h.sin);
        }
    const auto n = [a, b](double tau) {
        double v = 0;
        for (std::size_t k = 0; k < a.size(); ++k) v += a[k] * std::cos(k * tau) + b[k] * std::sin(k * tau);
        return v;
    };
    const NormalizedParams params{2.0, 0.5, 2.0, std::atan(0.75), eta * eta / 3.0};
    ShootingOptions opt;
    opt.integration.abs_tol = opt.integration.rel_tol = 1e-14;
    opt.residual_tol = 1e-10;  // the closing residual; the mean is needed to ~1e-9
    const auto orbit = find_periodic_orbit(NGivenSystem(params, n), {1.0, 0.0}, opt);
    return orbit.mean[1];
}

void bristle_bot() {
    const auto m = model("bristlebot");
    const int K = 160;  // n through eta^160: its truncation error at 0.9 R is ~0.9^160
    const Derivation d = derive_at(m, "xi=2,lambda=1/2,tan_alpha=3/4,c=1/3", K, 0);
    const resum::RadiusReport r = resum::analyse_radius(d);
    const resum::RadiusEstimate& est = r.series.at(0).best();
    verify(est.ok && est.radius > 0.5 && est.radius < 1.0, "radius of mean(w) = " + num(est.radius) + " +- " +
                                                               num(est.error, "%.1e") + " (" + est.method +
                                                               "), inside the physical bound eta < 1");
    const resum::CoefficientSequence mean = resum::mean_sequence(d);

    const double inner = 0.5 * est.radius;
    const double exact_inner = integrated_mean(d, inner);
    double previous = INFINITY;
    bool falling = true;
    std::string errs;
    for (int order : {8, 16, 24, 32}) {
        const double e = std::fabs(static_cast<double>(mean.partial_sum(inner, order / 2)) - exact_inner);
        falling = falling && e < previous;
        previous = e;
        errs += " K=" + std::to_string(order) + ":" + num(e, "%.2e");
    }
    verify(falling, "at eta = R/2 = " + num(inner) + " the truncated series error falls with K:" + errs);

    const double outer = 0.9 * est.radius;
    const double exact_outer = integrated_mean(d, outer);
    for (int M : {6, 10}) {  // [M/M] in eta^2 uses the coefficients through eta^(4M)
        const double trunc = std::fabs(static_cast<double>(mean.partial_sum(outer, 2 * M)) - exact_outer);
        const double pade = std::fabs(static_cast<double>(resum::pade(mean.b, M, M)(outer * outer)) - exact_outer);
        verify(pade <= trunc, "at eta = 0.9 R = " + num(outer) + ", order " + std::to_string(4 * M) + ": Pade [" +
                                  std::to_string(M) + "/" + std::to_string(M) + "] error " + num(pade, "%.2e") +
                                  " <= truncated series error " + num(trunc, "%.2e"));
    }
}

}  // namespace

TEST_CASE("known_radius") { known_radius(); }
TEST_CASE("bristlebot") { bristle_bot(); }
