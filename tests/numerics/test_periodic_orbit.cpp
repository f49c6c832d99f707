// Shooting solver checks: residual, true periodicity, Floquet multipliers vs
// exp(2 pi eig(DG0)) at small forcing, the transient fallback, and every
// failure mode (n <= 0, contact loss, step/wall budgets, underflow, blow-up).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "support/checks.h"

#include <string>
#include <vector>

#include "app/bristlebot/ode_systems.h"  // the hand-written systems; numerics/periodic_orbit.h
#include "numerics/integrate.h"  // flow
#include "paper_formulas.h"

using namespace bristlebot;
using namespace bristlebot::testing;

namespace {

template <class F>
std::string failure_message(F&& f) {
    try {
        f();
    } catch (const NumericFailure& e) {
        return e.what();
    } catch (...) {
        return "<other exception>";
    }
    return "";
}

bool contains(const std::string& s, const std::string& sub) { return s.find(sub) != std::string::npos; }

// x' = x^2 blows up at t = 1 from x(0) = 1: the driver must stop, not hang.
struct BlowUp {
    static constexpr std::size_t dim = 1;
    using State = std::array<double, 1>;
    void operator()(const State& x, State& dx, double) const { dx[0] = x[0] * x[0]; }
    double normal_force(const State&, double) const { return 1.0; }
    double period() const { return 2.0; }
    std::string describe() const { return "blow-up toy system x'=x^2"; }
};

}  // namespace

TEST_CASE("periodic_orbit") {
    // Floquet multipliers at small forcing approach exp(2 pi eig(DG0)).
    struct Point {
        double xi, lambda, alpha, omega;
    };
    for (const Point pt : {Point{2.0, 0.5, std::atan(0.75), 1.0}, Point{0.7, 1.4, 0.5, 1.6}}) {
        const std::string tag = " (xi=" + num(pt.xi) + ", lambda=" + num(pt.lambda) + ", alpha=" + num(pt.alpha) +
                                ", omega=" + num(pt.omega) + ", eps=0, r0=1e-3)";
        const NormalizedParams p{pt.xi, pt.lambda, pt.omega, pt.alpha, 0.0};
        const ForcedSystem sys(p, 1e-3);
        const auto orbit = find_periodic_orbit(sys, {1.0, 0.0, 0.0});
        const Eigen::Vector3cd eig =
            Eigen::EigenSolver<Eigen::Matrix3d>(paper::DG0(pt.xi, pt.lambda, pt.alpha, pt.omega), false).eigenvalues();
        double worst = 0;
        for (int i = 0; i < 3; ++i) {
            const std::complex<double> expected = std::exp(kTwoPi * eig(i));
            double best = 1e300;
            for (int j = 0; j < 3; ++j) best = std::min(best, std::abs(orbit.floquet_multipliers(j) - expected));
            worst = std::max(worst, best);
        }
        less(worst, 1e-3, "Floquet multipliers ~ exp(2 pi eig(DG0))" + tag);
        less(orbit.spectral_radius(), 1.0, "Floquet multipliers inside the unit circle" + tag);
        less(orbit.residual, 1e-12, "shooting residual |s(q,2pi)-q|" + tag);
        // The orbit is O(r0) from q0.
        less(std::abs(orbit.q[0] - 1.0) + std::abs(orbit.q[1]) + std::abs(orbit.q[2]), 50 * 1e-3,
             "orbit O(r0)-close to q0" + tag);
    }

    // Residual and genuine periodicity at a generic point, both normalized systems.
    const NormalizedParams p{2.0, 0.5, 1.0, std::atan(0.75), 0.3 * 0.01};
    {
        const ForcedSystem sys(p, 0.1);
        const auto o = find_periodic_orbit(sys, forced_rest_state(p));
        less(o.residual, 1e-12, "forced: shooting residual < 1e-12");
        check(o.transient_periods == 0 && o.newton_iterations <= 8, "forced: Newton alone converges in <= 8 steps",
              "newton=" + std::to_string(o.newton_iterations) + ", transient=" + std::to_string(o.transient_periods));
        const auto s = flow(sys, o.q, 0.0, kTwoPi);
        less(std::max({std::abs(s[0] - o.q[0]), std::abs(s[1] - o.q[1]), std::abs(s[2] - o.q[2])}), 1e-11,
             "forced: independent re-integration closes to 1e-11");
        const auto s2 = flow(sys, o.q, 0.0, 20 * kTwoPi);
        less(std::max({std::abs(s2[0] - o.q[0]), std::abs(s2[1] - o.q[1]), std::abs(s2[2] - o.q[2])}), 1e-11,
             "forced: still closed after 20 periods (stable orbit)");
        check(o.samples.size() == 256 && std::abs(o.t[1] - kTwoPi / 256) < 1e-15, "forced: 256 uniform samples",
              "n=" + std::to_string(o.samples.size()));
        less(o.spectral_radius(), 1.0, "forced: orbit is asymptotically stable (|mu|<1)");
        // Trapezoid on the periodic grid is spectrally accurate: 32 samples already
        // reproduce the 256-sample means to rounding.
        ShootingOptions coarse;
        coarse.samples = 32;
        const auto oc = find_periodic_orbit(sys, forced_rest_state(p), coarse);
        less(std::max({std::abs(oc.mean[0] - o.mean[0]), std::abs(oc.mean[1] - o.mean[1]),
                       std::abs(oc.mean[2] - o.mean[2])}),
             1e-13, "forced: period means from 32 and 256 samples agree (spectral trapezoid)");

        // Fallback: with Newton disabled the transient alone must reach the same orbit.
        ShootingOptions no_newton;
        no_newton.max_newton_iterations = 0;
        const auto t = find_periodic_orbit(sys, forced_rest_state(p), no_newton);
        check(t.transient_periods > 0, "fallback: transient integration used when Newton is unavailable",
              "periods=" + std::to_string(t.transient_periods));
        less(t.residual, 1e-12, "fallback: residual < 1e-12");
        less(std::max({std::abs(t.q[0] - o.q[0]), std::abs(t.q[1] - o.q[1]), std::abs(t.q[2] - o.q[2])}), 1e-11,
             "fallback: same orbit as Newton");
        less((t.monodromy - o.monodromy).cwiseAbs().maxCoeff(), 1e-9, "fallback: same monodromy as Newton");

        // A poor guess: Newton must still land on the same orbit (damped or via fallback).
        const auto far = find_periodic_orbit(sys, {1.3, 0.2, -0.2});
        less(std::max({std::abs(far.q[0] - o.q[0]), std::abs(far.q[1] - o.q[1]), std::abs(far.q[2] - o.q[2])}), 1e-11,
             "poor initial guess converges to the same orbit");
    }
    {
        const double eta = 0.1;
        const NGivenSystem sys(p, [eta](double t) { return 1.0 + eta * std::sin(t); });
        const auto o = find_periodic_orbit(sys, {1.0, 0.0});
        less(o.residual, 1e-12, "n-given: shooting residual < 1e-12");
        less(o.spectral_radius(), 1.0, "n-given: orbit is asymptotically stable (|mu|<1)");
        const auto s = flow(sys, o.q, 0.0, kTwoPi);
        less(std::max(std::abs(s[0] - o.q[0]), std::abs(s[1] - o.q[1])), 1e-11,
             "n-given: re-integration closes to 1e-11");
    }

    // Failure modes.
    {
        const std::string m =
            failure_message([&] { NGivenSystem s(p, [](double t) { return 1.0 + 1.2 * std::sin(t); }); });
        check(contains(m, "n(tau)") && contains(m, "xi=2"),
              "n = 1 + 1.2 sin(tau) rejected before integrating, message names cause and parameters", m);
        // A dip below zero only 0.01 wide must still be caught by the dense sampling.
        const std::string m2 = failure_message(
            [&] { NGivenSystem s(p, [](double t) { return 1.0 - 1.05 * std::exp(-std::pow((t - 2.0) / 0.01, 2)); }); });
        check(contains(m2, "feet leave the ground"), "narrow dip of n below 0 detected", m2);
    }
    {
        const ForcedSystem strong(p, 3.0);  // |f| up to 3 M g: the robot must hop
        const std::string m = failure_message([&] { find_periodic_orbit(strong, forced_rest_state(p)); });
        check(contains(m, "feet leave the ground") && contains(m, "r0=3"),
              "forced: loss of contact reported as NumericFailure", m);
    }
    {
        const ForcedSystem sys(p, 0.1);
        ShootingOptions o;
        o.integration.max_steps = 50;
        const std::string m = failure_message([&] { find_periodic_orbit(sys, forced_rest_state(p), o); });
        check(contains(m, "step budget"), "step budget exhaustion reported", m);
        ShootingOptions w;
        w.integration.max_wall_seconds = 0.0;
        const std::string mw = failure_message([&] { find_periodic_orbit(sys, forced_rest_state(p), w); });
        check(contains(mw, "wall-time"), "wall-time budget exhaustion reported", mw);
        IntegrationOptions u;
        u.initial_step_fraction = 0.9;
        u.min_step_fraction = 0.5;
        const std::string mu = failure_message([&] { flow(sys, forced_rest_state(p), 0.0, kTwoPi, u); });
        check(contains(mu, "step-size underflow") && contains(mu, "forced system"), "step-size underflow reported", mu);
    }
    {
        const std::string m = failure_message([] { flow(BlowUp{}, {1.0}, 0.0, 2.0); });
        check(contains(m, "underflow") || contains(m, "non-finite") || contains(m, "budget"),
              "finite-time blow-up stops with NumericFailure", m);
    }
}
