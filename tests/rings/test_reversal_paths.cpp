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
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "engine/derivation.h"

#include <memory>
#include <string>

using namespace bristlebot;

namespace {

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
}

}  // namespace

const char* rest = "lambda=1/2,tan_alpha=3/4,c=1/3";
TEST_CASE("bristlebot_tuned") { check_two_routes(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot.model", rest, 10); }
TEST_CASE("bristlebot_forced") { check_two_routes(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot_forced.model", rest, 8); }
TEST_CASE("shaken_floor") { check_two_routes(BRISTLEBOT_DERIVATIONS_DIR "/shaken_floor.model", rest, 6); }
// Odd orders of the velocity present (the bristle-bot's are zero), so the
// odd Taylor coefficients and the valuation found at order L + 1 are used.
TEST_CASE("odd_orders") { check_two_routes(ODD_ORDERS_MODEL, rest, 9); }
