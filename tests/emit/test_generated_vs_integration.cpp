// The generated C++ itself against direct integration (issue 16): for the
// bristle-bot exported at orders K = 2, 4, 6 (tests/emit/CMakeLists.txt),
// the compiled functions give theta_K, w_K over a period and the mean
// velocity sum_{j<=K} eta^j <w_j>; the numerics integrate the n-given
// system (src/numerics/ode_systems.h) with n = the generated tuned ansatz
// through eta^K to its periodic orbit (shooting, as `bristlebot verify`).
// At xi=2, lambda=1/2, omega=2, c=1/3, tan_alpha=3/4 and decreasing eta the
// errors max|theta - theta_K|, max|w - w_K| and |mean(w) - sum eta^j <w_j>|
// must fall with observed order >= K+1 - 0.3 (the verify rule; by the
// parity tau -> tau + pi, eta -> -eta an error can fall like eta^(K+2)).
// The integration error (orbit at 100x looser tolerances) must be 100x
// below the smallest error measured, and every orbit must be stable.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "bristlebot_order2.h"
#include "bristlebot_order4.h"
#include "bristlebot_order6.h"
#include "app/bristlebot/ode_systems.h"  // the hand-written systems; numerics/periodic_orbit.h

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

// The generated functions of one order, as function pointers (each order
// has its own namespace and types).
template <class Parameters, class Coefficients>
struct Generated {
    int order;
    bool (*set_parameter)(Parameters&, const char*, double);
    Coefficients (*coefficients)(const Parameters&);
    double (*theta)(const Coefficients&, double, double);
    double (*w)(const Coefficients&, double, double);
    double (*n)(const Coefficients&, double, double);
    double (*mean_velocity_sum)(const Parameters&, double);
};

#define BRISTLEBOT_GENERATED(ns)                                                                       \
    Generated<ns::Parameters, ns::Coefficients> {                                                      \
        ns::order, ns::set_parameter, ns::coefficients, ns::theta, ns::w, ns::n, ns::mean_velocity_sum \
    }

struct Point {
    double xi = 2, lambda = 0.5, omega = 2, c = 1.0 / 3, tan_alpha = 0.75;
};

struct Row {
    double eta, err_theta, err_w, err_mean, floquet, residual;
};

double slope(double e0, double e1, double eta0, double eta1) { return std::log(e0 / e1) / std::log(eta0 / eta1); }

template <class Parameters, class Coefficients>
void check_against_integration(const Generated<Parameters, Coefficients>& g, const std::vector<double>& etas) {
    const Point pt;
    Parameters p;
    // The point fixed at export (order 6) leaves no free parameter: set_parameter is then false.
    g.set_parameter(p, "xi", pt.xi);
    g.set_parameter(p, "lambda", pt.lambda);
    g.set_parameter(p, "omega", pt.omega);
    g.set_parameter(p, "c", pt.c);
    g.set_parameter(p, "tan_alpha", pt.tan_alpha);
    const Coefficients coefficients = g.coefficients(p);

    bristlebot::ShootingOptions shooting;  // as bristlebot verify (verify::ConvergenceOptions)
    shooting.integration.abs_tol = 1e-14;
    shooting.integration.rel_tol = 1e-14;
    shooting.residual_tol = 1e-13;

    const int K = g.order;
    const double need = K + 1 - 0.3;
    std::vector<Row> rows;
    double tolerance_check_state = 0, tolerance_check_mean = 0;
    for (std::size_t i = 0; i < etas.size(); ++i) {
        const double eta = etas[i];
        const bristlebot::NormalizedParams np{pt.xi, pt.lambda, pt.omega, std::atan(pt.tan_alpha), pt.c * eta * eta};
        const bristlebot::NGivenSystem system(np, [&](double tau) { return g.n(coefficients, eta, tau); });
        const auto orbit = bristlebot::find_periodic_orbit(
            system, {g.theta(coefficients, eta, 0.0), g.w(coefficients, eta, 0.0)}, shooting);
        Row r{eta, 0, 0, 0, orbit.spectral_radius(), orbit.residual};
        for (std::size_t k = 0; k < orbit.samples.size(); ++k) {
            r.err_theta =
                std::max(r.err_theta, std::fabs(orbit.samples[k][0] - g.theta(coefficients, eta, orbit.t[k])));
            r.err_w = std::max(r.err_w, std::fabs(orbit.samples[k][1] - g.w(coefficients, eta, orbit.t[k])));
        }
        r.err_mean = std::fabs(orbit.mean[1] - g.mean_velocity_sum(p, eta));
        rows.push_back(r);
        if (i + 1 == etas.size()) {
            bristlebot::ShootingOptions loose = shooting;
            loose.integration.abs_tol *= 100;
            loose.integration.rel_tol *= 100;
            loose.residual_tol *= 100;
            // On a 4x coarser grid: the sampled pass stops at every grid point,
            // which would otherwise cap the step and hide the tolerance (as verify).
            loose.samples = shooting.samples / 4;
            const auto other = bristlebot::find_periodic_orbit(system, orbit.q, loose);
            for (std::size_t k = 0; k < other.samples.size(); ++k)
                for (std::size_t c = 0; c < 2; ++c)
                    tolerance_check_state =
                        std::max(tolerance_check_state, std::fabs(other.samples[k][c] - orbit.samples[4 * k][c]));
            tolerance_check_mean = std::fabs(other.mean[1] - orbit.mean[1]);
        }
    }

    std::printf(
        "generated bristlebot_order%d against the integrated n-given orbit "
        "(xi=2, lambda=1/2, omega=2, c=1/3, tan_alpha=3/4; predicted order %d, pass >= %.1f)\n",
        K, K + 1, need);
    std::printf("%8s %12s %7s %12s %7s %12s %7s %9s %9s\n", "eta", "err theta", "order", "err w", "order", "err mean w",
                "order", "|Floquet|", "residual");
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Row& r = rows[i];
        if (i == 0) {
            std::printf("%8.4g %12.4e %7s %12.4e %7s %12.4e %7s %9.4f %9.2e\n", r.eta, r.err_theta, "-", r.err_w, "-",
                        r.err_mean, "-", r.floquet, r.residual);
            continue;
        }
        const Row& q = rows[i - 1];
        const double ot = slope(q.err_theta, r.err_theta, q.eta, r.eta), ow = slope(q.err_w, r.err_w, q.eta, r.eta),
                     om = slope(q.err_mean, r.err_mean, q.eta, r.eta);
        std::printf("%8.4g %12.4e %7.3f %12.4e %7.3f %12.4e %7.3f %9.4f %9.2e\n", r.eta, r.err_theta, ot, r.err_w, ow,
                    r.err_mean, om, r.floquet, r.residual);
        INFO("K = ", K, ", eta ", q.eta, " -> ", r.eta);
        CHECK(ot >= need);
        CHECK(ow >= need);
        CHECK(om >= need);
    }
    std::printf("integration error estimate (|tol - 100 tol| / 100): state %.3g, mean %.3g\n\n",
                tolerance_check_state / 100, tolerance_check_mean / 100);
    for (const Row& r : rows) {
        INFO("eta = ", r.eta);
        CHECK(r.floquet < 1.0);
        CHECK(r.residual < 1e-12);
    }
    const Row& last = rows.back();
    CHECK(tolerance_check_state / 100 < 1e-2 * std::min(last.err_theta, last.err_w));
    CHECK(tolerance_check_mean / 100 < 1e-2 * last.err_mean);
}

}  // namespace

TEST_CASE("bristlebot_order2") {
    check_against_integration(BRISTLEBOT_GENERATED(bristlebot::generated::bristlebot_order2), {0.2, 0.1, 0.05, 0.025});
}

TEST_CASE("bristlebot_order4") {
    check_against_integration(BRISTLEBOT_GENERATED(bristlebot::generated::bristlebot_order4), {0.2, 0.1, 0.05, 0.025});
}

TEST_CASE("bristlebot_order6") {
    check_against_integration(BRISTLEBOT_GENERATED(bristlebot::generated::bristlebot_order6), {0.2, 0.1, 0.05, 0.025});
}
