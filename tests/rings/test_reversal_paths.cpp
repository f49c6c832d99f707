// The reversal series omega_inv = sum_p delta_p small^p by its two
// independent routes, which must agree exactly (an error-detecting test,
// not a golden file):
//  * at a rational point (every parameter given): one derivation in the
//    ring of truncated Taylor series in t = omega - 1 (TaylorRing), whose
//    products keep only the coefficients the reversion can use;
//  * with xi free: the symbolic derivation's mean velocities as rational
//    functions of omega (xi = lambda*omega^2 substituted), expanded about
//    omega = 1 by GiNaC differentiation.
// The delta_p do not depend on xi (it is eliminated through omega), so the
// two must be equal coefficient by coefficient.
// Both routes end in the same reversion routine (reversal_series), so its
// result is also checked against a root found without it: the truncated
// velocity V(eta, omega) = sum_(j <= K) mean(w_j)(omega) eta^j of the
// symbolic route has a root omega*(eta) near omega = at, found by Newton's
// method in 60-digit floats, and sum_(p <= P) delta_p eta^p must agree with
// it to O(eta^(P+1)), P = K - L: the error must shrink at least that fast
// between eta = 1/40 and 1/80 (observed order above P + 1/2).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "engine/derivation.h"

#include "series/scoped_digits.h"

#include <cmath>
#include <memory>
#include <string>

using namespace bristlebot;

namespace {

using GiNaC::ex;

// The root omega*(eta) of the truncated velocity (Newton from omega = at),
// minus the partial sum of the reversal series, in absolute value.
double root_minus_series(const std::vector<ex>& mean_velocity, const std::vector<ex>& omega_inv, const ex& omega,
                         const ex& at, const GiNaC::numeric& eta) {
    ex V = 0;
    for (std::size_t j = 0; j < mean_velocity.size(); ++j) V += mean_velocity[j] * GiNaC::pow(eta, static_cast<int>(j));
    const ex dV = V.diff(GiNaC::ex_to<GiNaC::symbol>(omega));
    GiNaC::numeric w = GiNaC::ex_to<GiNaC::numeric>(at.evalf());
    for (int it = 0; it < 60; ++it) {
        const GiNaC::numeric step = GiNaC::ex_to<GiNaC::numeric>((V.subs(omega == w) / dV.subs(omega == w)).evalf());
        w -= step;
        if (GiNaC::abs(step) < GiNaC::numeric("1e-55")) break;
    }
    ex series = 0;
    for (std::size_t p = 0; p < omega_inv.size(); ++p) series += omega_inv[p] * GiNaC::pow(eta, static_cast<int>(p));
    return GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>((w - series).evalf())).to_double();
}

void check_against_root(const Model& model, const Derivation& omega_free, const Derivation& at_point) {
    const ScopedDigits precision(60);
    const Reversal& r = *model.reversal();
    const ex omega = *model.parameter_symbol(r.parameter);
    const ex xi = *model.parameter_symbol(r.eliminated);
    GiNaC::exmap values = omega_free.point.substitutions();  // omega free, xi = lambda*omega^2
    values.erase(omega);
    values[xi] = r.elimination.subs(values);
    std::vector<ex> velocity;  // mean(w_j) as functions of omega alone
    int leading = -1;
    for (std::size_t j = 0; j < omega_free.mean_velocity.size(); ++j) {
        velocity.push_back(GiNaC::normal(omega_free.mean_velocity[j].subs(values)));
        if (leading < 0 && !velocity.back().is_zero()) leading = static_cast<int>(j);
    }
    REQUIRE(leading >= 0);
    const int P = omega_free.order - leading;
    const double e1 = root_minus_series(velocity, at_point.omega_inv, omega, r.at, GiNaC::numeric(1, 40));
    const double e2 = root_minus_series(velocity, at_point.omega_inv, omega, r.at, GiNaC::numeric(1, 80));
    const double observed = std::log2(e1 / e2);
    INFO("root minus series: " << e1 << " at eta = 1/40, " << e2 << " at 1/80, observed order " << observed
                               << ", at least " << P + 1 << " expected");
    CHECK(observed > P + 0.5);
}

void check_two_routes(const std::string& model_file, const std::string& without_xi, int order) {
    auto model = std::make_shared<const Model>(Model::from_file(model_file));
    DerivationOptions o;
    o.order = order;
    const Derivation at_point = derive(model, ParameterPoint::parse("xi=3/2," + without_xi, *model), o);
    const Derivation omega_free = derive(model, ParameterPoint::parse(without_xi, *model), o);
    REQUIRE(at_point.ring == "exact");
    REQUIRE(omega_free.ring == "symbolic");
    REQUIRE(at_point.omega_inv.size() == omega_free.omega_inv.size());
    REQUIRE(at_point.omega_inv.size() >= 3);
    int nonzero = 0;
    for (std::size_t p = 0; p < at_point.omega_inv.size(); ++p) {
        INFO(model_file << ": delta_" << p << " = " << at_point.omega_inv[p] << " against " << omega_free.omega_inv[p]);
        CHECK(GiNaC::is_a<GiNaC::numeric>(at_point.omega_inv[p]));
        CHECK(GiNaC::normal(at_point.omega_inv[p] - omega_free.omega_inv[p]).is_zero());
        nonzero += !at_point.omega_inv[p].is_zero();
    }
    CHECK(nonzero >= 2);  // not only delta_0 = 1
    check_against_root(*model, omega_free, at_point);
}

}  // namespace

const char* rest = "lambda=1/2,tan_alpha=3/4,c=1/3";
TEST_CASE("bristlebot_tuned") { check_two_routes(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot.model", rest, 10); }
TEST_CASE("bristlebot_forced") { check_two_routes(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot_forced.model", rest, 8); }
TEST_CASE("shaken_floor") { check_two_routes(BRISTLEBOT_DERIVATIONS_DIR "/shaken_floor.model", rest, 6); }
// Odd orders of the velocity present (the bristle-bot's are zero), so the
// odd Taylor coefficients and the valuation found at order L + 1 are used.
TEST_CASE("odd_orders") { check_two_routes(ODD_ORDERS_MODEL, rest, 9); }
