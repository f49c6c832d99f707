// Two models exported at the same order link into one program: the
// generated namespaces are named after the model (bristlebot_order4,
// modulated_pole_order4), so their Parameters, coefficients(), entries...
// do not collide. The modulated pole's values are held against its closed
// form x(tau) = 1/(a + eta cos tau), mean(x) = 1/sqrt(a^2 - eta^2).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "bristlebot_order4.h"
#include "modulated_pole_order4.h"

#include <cmath>
#include <cstring>

namespace bot = bristlebot::generated::bristlebot_order4;
namespace {
// |got - want| <= tol |want| (doctest::Approx adds an absolute scale of 1).
bool relative(double got, double want, double tol) { return std::fabs(got - want) <= tol * std::fabs(want); }
}  // namespace
namespace pole = bristlebot::generated::modulated_pole_order4;

TEST_CASE("both_namespaces") {
    static_assert(bot::order == 4 && pole::order == 4, "both exported at order 4");
    CHECK(std::strcmp(bot::entries[0].name, "theta_0_cos_0") == 0);
    CHECK(std::strcmp(pole::entries[0].name, "x_0_cos_0") == 0);
    bot::Parameters bp;
    CHECK(bot::set_parameter(bp, "xi", 2.0));
    CHECK_FALSE(bot::set_parameter(bp, "a", 2.0));
    pole::Parameters pp;
    CHECK(pole::set_parameter(pp, "a", 1.5));
    CHECK_FALSE(pole::set_parameter(pp, "xi", 2.0));
    bp.lambda = 0.5, bp.omega = 2, bp.c = 1.0 / 3, bp.tan_alpha = 0.75;
    // theta_0 = 1 (the rest angle), w_0 = 0.
    CHECK(bot::theta(bp, 0.0, 0.3) == 1.0);
    CHECK(bot::w(bp, 0.0, 0.3) == 0.0);
}

TEST_CASE("modulated_pole_closed_form") {
    const double a = 1.5;
    pole::Parameters p;
    p.a = a;
    // mean(x) = 1/sqrt(a^2 - eta^2) = 1/a + eta^2/(2 a^3) + 3 eta^4/(8 a^5) + ...
    CHECK(relative(pole::mean_velocity_0(p), 1 / a, 1e-14));
    CHECK(pole::mean_velocity_1(p) == 0.0);
    CHECK(relative(pole::mean_velocity_2(p), 1 / (2 * a * a * a), 1e-14));
    CHECK(relative(pole::mean_velocity_4(p), 3 / (8 * std::pow(a, 5)), 1e-14));
    // x_2 = cos^2(tau)/a^3 = (1 + cos 2 tau)/(2 a^3).
    CHECK(relative(pole::x_2_cos_2(p), 1 / (2 * a * a * a), 1e-14));
    // At tau = 0 the truncation error of sum_{j<=4} (1/a)(-eta/a)^j is
    // exactly -(1/a) (-r)^5/(1 + r) = (1/a) r^5/(1 + r), r = eta/a, and the
    // generated value x_K(0) minus the exact one is minus that tail.
    for (double eta : {0.2, 0.1, 0.05}) {
        const double r = eta / a;
        const double err = pole::x(p, eta, 0.0) - 1 / (a + eta);
        CHECK(relative(err, (1 / a) * std::pow(r, 5) / (1 + r), 1e-6));
    }
}
