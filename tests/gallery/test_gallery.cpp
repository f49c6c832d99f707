// The model-file verification path and the gallery (derivations/, docs/models.md):
//  - exact coefficients of two non-bristle-bot models against closed forms
//    derived by hand here (forced Duffing; the modulated pole 1/(a + eta cos tau));
//  - the shaken-floor robot against the forced bristle-bot (an exact identity);
//  - the bristle-bot's model-file right-hand sides, Jacobians and periodic
//    orbits against the hand-written systems of src/numerics/ode_systems.h;
//  - observed convergence orders of every gallery model (verify's rule);
//  - models the verifier cannot integrate: one ModelError in the user's terms.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "base/errors.h"
#include "numerics/compiled_system.h"
#include "app/bristlebot/ode_systems.h"
#include "numerics/periodic_orbit.h"
#include "numerics/variational.h"
#include "verify/model_convergence.h"
#include "verify/model_system.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

using namespace bristlebot;
using GiNaC::ex;

namespace {

std::shared_ptr<const Model> gallery(const std::string& name) {
    return std::make_shared<const Model>(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/" + name + ".model"));
}

Derivation derived(const std::shared_ptr<const Model>& m, const std::string& at, int order) {
    DerivationOptions o;
    o.order = order;
    o.reversal = false;
    return derive(m, ParameterPoint::parse(at, *m), o);
}

bool same(const ex& a, const ex& b) { return GiNaC::normal(a - b).is_zero(); }

// Complex numbers with exact real and imaginary parts, for closed forms.
struct Complex {
    ex re, im;
};
Complex operator*(const Complex& a, const Complex& b) { return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; }
Complex operator/(const Complex& a, const Complex& b) {
    const ex d = b.re * b.re + b.im * b.im;
    return {(a.re * b.re + a.im * b.im) / d, (a.im * b.re - a.re * b.im) / d};
}
Complex scale(const ex& s, const Complex& a) { return {s * a.re, s * a.im}; }

}  // namespace

// x'' + mu x' + kappa x + nu x^3 = eta cos(tau), x_0 = 0. Re(c e^{ik tau})
// = Re(c) cos k tau - Im(c) sin k tau, and L x = Re(c e^{ik tau}) has the
// solution Re(c/L(k) e^{ik tau}), L(k) = kappa - k^2 + i mu k. x_1 = Re(a e^{i tau}),
// a = 1/L(1); x_1^3 = (3/4)|a|^2 Re(a e^{i tau}) + (1/4) Re(a^3 e^{3i tau}), so
// x_3 = -nu [(3/4)|a|^2 Re(a^2 e^{i tau}) + (1/4) Re(a^3/L(3) e^{3i tau})].
TEST_CASE("duffing_closed_form") {
    auto m = gallery("duffing");
    const Derivation d = derived(m, "", 3);  // every parameter symbolic
    const ex mu = *m->parameter_symbol("mu"), kappa = *m->parameter_symbol("kappa"), nu = *m->parameter_symbol("nu");
    auto L = [&](int k) { return Complex{kappa - k * k, mu * k}; };
    const Complex a = Complex{1, 0} / L(1);
    const ex abs2 = a.re * a.re + a.im * a.im;
    const Complex x31 = scale(-nu * GiNaC::numeric(3, 4) * abs2, a * a);
    const Complex x33 = scale(-nu * GiNaC::numeric(1, 4), (a * a * a) / L(3));
    for (int k = 0; k <= 3; ++k) {
        CHECK(d.cos_coefficient("x", 0, k).is_zero());
        CHECK(d.cos_coefficient("x", 2, k).is_zero());
        CHECK(d.sin_coefficient("x", 2, k).is_zero());
    }
    CHECK(same(d.cos_coefficient("x", 1, 1), a.re));
    CHECK(same(d.sin_coefficient("x", 1, 1), -a.im));
    CHECK(same(d.cos_coefficient("x", 3, 1), x31.re));
    CHECK(same(d.sin_coefficient("x", 3, 1), -x31.im));
    CHECK(same(d.cos_coefficient("x", 3, 3), x33.re));
    CHECK(same(d.sin_coefficient("x", 3, 3), -x33.im));
    CHECK(d.cos_coefficient("x", 3, 0).is_zero());
    CHECK(d.cos_coefficient("x", 3, 2).is_zero());
}

// x = 1/(a + eta cos tau) = sum_j (-1)^j eta^j cos^j(tau) / a^(j+1), and
// cos^j = 2^-j sum_m C(j, m) cos((j - 2m) tau).
TEST_CASE("modulated_pole_closed_form") {
    auto m = gallery("modulated_pole");
    const int K = 6;
    const Derivation d = derived(m, "", K);
    const ex a = *m->parameter_symbol("a");
    for (int j = 0; j <= K; ++j) {
        for (int k = 0; k <= K + 1; ++k) {
            ex want = 0;
            if (k <= j && (j - k) % 2 == 0) {
                const GiNaC::numeric binom = GiNaC::binomial(GiNaC::numeric(j), GiNaC::numeric((j - k) / 2));
                want = (k == 0 ? 1 : 2) * binom * GiNaC::pow(GiNaC::numeric(2), -j) * GiNaC::pow(-1, j) /
                       GiNaC::pow(a, j + 1);
            }
            CHECK_MESSAGE(same(d.cos_coefficient("x", j, k), want), "order ", j, " harmonic ", k);
            CHECK(d.sin_coefficient("x", j, k).is_zero());
        }
    }
}

// The floor's acceleration Gamma sin(tau) is the internal force omega^2 r0 sin(tau)
// with Gamma = omega^2 r0 (shaken_floor.model): with eps = c Gamma^2 = c' r0^2,
// c' = c omega^4, the mean velocity's Gamma^j coefficient is the forced
// bristle-bot's r0^j coefficient divided by omega^(2j).
TEST_CASE("shaken_floor_is_the_forced_bristlebot") {
    const int K = 4;
    const Derivation s = derived(gallery("shaken_floor"), "xi=2,lambda=1/2,omega=2,tan_alpha=3/4,c=1/3", K);
    const Derivation f = derived(gallery("bristlebot_forced"), "xi=2,lambda=1/2,omega=2,tan_alpha=3/4,c=16/3", K);
    REQUIRE(s.mean_velocity.size() == std::size_t(K + 1));
    REQUIRE(f.mean_velocity.size() == std::size_t(K + 1));
    for (int j = 0; j <= K; ++j)
        CHECK(same(s.mean_velocity[std::size_t(j)], f.mean_velocity[std::size_t(j)] / GiNaC::pow(4, j)));
    CHECK(!s.mean_velocity[2].is_zero());
}

namespace {

const char* kPaperPoint = "xi=2,lambda=1/2,tan_alpha=3/4,c=1/3";  // omega = 2 from xi = lambda omega^2

double rel(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

}  // namespace

// The model file's n-given equations (bristlebot.model, solved for theta', w'
// and compiled) against NGivenSystem: right-hand side, Jacobian, orbit.
TEST_CASE("bristlebot_model_file_matches_ngiven_system") {
    auto m = gallery("bristlebot");
    const int K = 4;
    const Derivation d = derived(m, kPaperPoint, K);
    const verify::ModelSystem sys(m);
    REQUIRE(sys.state().size() == 2);
    const double alpha = std::atan(0.75);
    for (double eta : {0.2, 0.05}) {
        const CompiledRhs rhs = sys.instantiate(d, eta, K);
        const TrigSeries n = verify::ModelSystem::truncated(d, "n", eta, K);
        const NGivenSystem hand(NormalizedParams{2.0, 0.5, 2.0, alpha, eta * eta / 3.0},
                                [&](double t) { return n.value(t); });
        const CompiledSystem<2> model(rhs);
        double worst = 0;
        for (double theta : {0.7, 1.0, 1.3})
            for (double w : {-0.2, 0.0, 0.15})
                for (double tau : {0.0, 1.0, 2.5, 4.0}) {
                    const std::array<double, 2> x{theta, w};
                    std::array<double, 2> a{}, b{};
                    model(x, a, tau);
                    hand(x, b, tau);
                    for (int i = 0; i < 2; ++i) worst = std::max(worst, rel(a[i], b[i]));
                    const auto Ja = rhs_jacobian(model, x, tau), Jb = rhs_jacobian(hand, x, tau);
                    for (int i = 0; i < 4; ++i) worst = std::max(worst, rel(Ja[i], Jb[i]));
                }
        CHECK(worst <= 1e-12);
        ShootingOptions so = verify::verify_shooting();
        const auto th = verify::ModelSystem::truncated(d, "theta", eta, K),
                   wk = verify::ModelSystem::truncated(d, "w", eta, K);
        const auto oh = find_periodic_orbit(hand, {th.value(0), wk.value(0)}, so);
        const CompiledOrbit om = find_compiled_orbit(rhs, {th.value(0), wk.value(0)}, so);
        double orbit = 0;
        for (std::size_t s = 0; s < oh.samples.size(); ++s)
            for (int i = 0; i < 2; ++i) orbit = std::max(orbit, std::abs(oh.samples[s][i] - om.samples[s][i]));
        MESSAGE("eta=", eta, ": max relative RHS/Jacobian difference ", worst, ", max orbit difference ", orbit);
        CHECK(orbit <= 1e-12);
        CHECK(std::abs(oh.spectral_radius() - om.spectral_radius) <= 1e-12);
    }
}

// bristlebot_forced.model (n enters without derivatives: solved
// algebraically) against ForcedSystem: state (theta, theta', w), and n.
TEST_CASE("bristlebot_forced_model_file_matches_forced_system") {
    auto m = gallery("bristlebot_forced");
    const int K = 3;
    const Derivation d = derived(m, kPaperPoint, K);
    const verify::ModelSystem sys(m);
    REQUIRE(sys.state().size() == 3);
    REQUIRE(sys.algebraic().size() == 1);
    const double alpha = std::atan(0.75);
    for (double r0 : {0.05, 0.0125}) {
        const CompiledRhs rhs = sys.instantiate(d, r0, K);
        const ForcedSystem hand(NormalizedParams{2.0, 0.5, 2.0, alpha, r0 * r0 / 3.0}, r0);
        const CompiledSystem<3> model(rhs);
        double worst = 0;
        for (double theta : {0.8, 1.0, 1.2})
            for (double y : {-0.3, 0.1})
                for (double w : {-0.1, 0.05})
                    for (double tau : {0.0, 1.5, 3.0, 5.5}) {
                        const std::array<double, 3> x{theta, y, w};
                        std::array<double, 3> a{}, b{};
                        model(x, a, tau);
                        hand(x, b, tau);
                        for (int i = 0; i < 3; ++i) worst = std::max(worst, rel(a[i], b[i]));
                        double results[4];
                        rhs.evaluate(x.data(), tau, results);
                        worst = std::max(worst, rel(results[3], hand.normal_force(x, tau)));
                        const auto Ja = rhs_jacobian(model, x, tau), Jb = rhs_jacobian(hand, x, tau);
                        for (int i = 0; i < 9; ++i) worst = std::max(worst, rel(Ja[i], Jb[i]));
                    }
        MESSAGE("r0=", r0, ": max relative RHS/n/Jacobian difference ", worst);
        CHECK(worst <= 1e-12);
    }
}

namespace {

// Runs the verifier on a gallery model and asserts its pass rule held with
// an observed order for every unknown's maximum error.
void check_orders(const std::string& name, const std::string& at, int K, double eta_scale = 1.0) {
    verify::ModelConvergenceOptions o;
    o.order = K;
    for (double& eta : o.etas) eta *= eta_scale;
    auto m = gallery(name);
    const verify::ModelConvergenceReport r = verify::run_model_convergence(m, ParameterPoint::parse(at, *m), o);
    MESSAGE(verify::format_tables(r));
    CHECK(r.ok());
    for (const auto& e : r.errors) {
        const bool is_max = e.quantity.size() > 4 && e.quantity.substr(e.quantity.size() - 4) == " max";
        if (!is_max && e.quantity.rfind("mean(", 0) != 0) continue;
        int judged = 0;
        for (double order : e.order)
            if (!std::isnan(order)) {
                ++judged;
                CHECK_MESSAGE(order >= K + 1 - 0.3, e.quantity);
            }
        CHECK_MESSAGE(judged >= 2, e.quantity, ": fewer than two observed orders above the round-off floor");
    }
}

}  // namespace

TEST_CASE("orders_duffing") { check_orders("duffing", "mu=1/2,kappa=2,nu=1", 4); }
TEST_CASE("orders_duffing_odd") { check_orders("duffing", "mu=1/2,kappa=2,nu=1", 3); }
TEST_CASE("orders_shaken_floor") { check_orders("shaken_floor", "xi=2,lambda=1/2,omega=2,tan_alpha=3/4,c=1/3", 4); }
TEST_CASE("orders_bristlebot_transverse") {
    // r0 = Gamma/omega^2: the shaken floor's Gamma = 0.2 .. 0.025 is r0 = 0.05 .. 0.00625.
    check_orders("bristlebot_transverse", "xi=2,lambda=1/2,omega=2,tan_alpha=3/4,c=1/3,s=1", 4, 0.25);
}
TEST_CASE("orders_twoleg") {
    check_orders("twoleg", "xi=2,lambda=1/2,c1=1/3,c2=2/9,rho=1/2,tan_alpha=3/4,tan_alpha2=4/3", 4);
}
TEST_CASE("orders_pendulum") { check_orders("pendulum", "p=1/2,d=1/2,c=1/2,tan_alpha=3/4", 4); }
TEST_CASE("orders_bristlebot") { check_orders("bristlebot", kPaperPoint, 4); }
TEST_CASE("orders_bristlebot_forced") { check_orders("bristlebot_forced", kPaperPoint, 3, 0.25); }
TEST_CASE("orders_modulated_pole") { check_orders("modulated_pole", "a=3/2", 4); }

namespace {
std::string system_error(const std::string& text) {
    try {
        verify::ModelSystem sys(std::make_shared<const Model>(Model::from_text(text, "test.model")));
    } catch (const ModelError& e) {
        return e.what();
    }
    return "(no error)";
}
}  // namespace

TEST_CASE("unintegrable_models") {
    const std::string head = "model m \"m\"\nsmall eta\nparameter a > 0\nunknown x = 0\nunknown y = 0\n";
    CHECK(system_error(head + "equation x'^2 + x - eta*cos(tau)\nequation y' + y\n") ==
          "model 'm': equation 1 is not linear in x', y' (verify solves the equations for the highest derivatives)");
    CHECK(system_error(head + "equation x' + y\nequation x - eta*cos(tau)\n") ==
          "model 'm': equation 2 involves none of x', y (an algebraic relation between the unknowns cannot be "
          "integrated)");
    CHECK(system_error(head + "equation x' + y' + x - eta*cos(tau)\nequation 2*x' + 2*y' + y\n") ==
          "model 'm': the equations cannot be solved for x', y' (their coefficient matrix is singular)");
    CHECK(system_error(head + "equation x*x'' + a*x - eta*cos(tau)\nequation y' + y\n") ==
          "model 'm': the equations cannot be solved for x'', y' at the zero-order state (their coefficient matrix is "
          "singular there)");
    CHECK(system_error(head + "equation x' + a*x - eta*cos(tau)\n") ==
          "test.model: 1 equation for 2 unknown functions (the model needs one equation per unknown)");
    CHECK(system_error(
              "model m \"m\"\nsmall eta\nunknown x = 0\nunknown y = 0\nequation x - eta*cos(tau)\nequation y - x\n") ==
          "model 'm': no unknown is differentiated; there is no ODE to integrate");
}
