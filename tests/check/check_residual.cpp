// The self-check of the brief: for K = 1..6 the truncated series,
// substituted into the full nonlinear equations (independently of the
// engine, see src/check/residual_check.h), leave a residual that vanishes
// exactly through order K, and the tuned force has no harmonic >= 2.
// Also: exact rational values at fixed points, and agreement of the
// exact-point ring with the symbolic derivation evaluated at the point.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "check_util.h"

#include "series/scoped_digits.h"

#include "check/residual_check.h"

#include <cmath>
#include <iomanip>
#include <sstream>

using namespace GiNaC;
using namespace check;

namespace {

const char* kPointA = "xi=2,lambda=1/2,tan_alpha=3/4,c=1/3";
const char* kPointB = "xi=7/5,lambda=3,omega=2/3,tan_alpha=2,c=-5/2";

void residual(const char* point, int K) {
    const auto d = derive_at(K, point, false);
    const auto r = bristlebot::check_residual(d);
    verify(r.ok && r.checked_orders > 0,
           std::string("residual vanishes exactly through order ") + std::to_string(K) + " at " + point, r.failure);
}

void residual_point_a() {
    for (int K = 1; K <= 6; ++K) residual(kPointA, K);
}
void residual_point_b() {
    for (int K = 1; K <= 6; ++K) residual(kPointB, K);
}

void exact_values() {
    // At xi = 2, lambda = 1/2: 1 + (xi - lambda)^2 = 13/4 (coeffone by hand).
    const auto d = derive_at(4, kPointA);
    verify(d.ring == "exact", "a rational point runs in the exact rational ring");
    verify_equal(d.cos_coefficient("theta", 1, 1), numeric(-8, 13), "theta_1^c = -xi/D = -8/13");
    verify_equal(d.sin_coefficient("theta", 1, 1), numeric(1, 13), "theta_1^s = 1/13");
    verify_equal(d.cos_coefficient("w", 1, 1), numeric(3, 13), "w_1^c = 3/13");
    verify_equal(d.sin_coefficient("w", 1, 1), numeric(-2, 13), "w_1^s = -2/13");
    verify_equal(d.cos_coefficient("theta", 2, 0), numeric(4, 9), "theta_2 mean = c/tan(alpha) = 4/9");
    verify_equal(d.mean_velocity[2], numeric(-3, 13), "w* = -(3/2)/(2 * 13/4) = -3/13");
}

void rings_agree() {
    // The symbolic result evaluated at the point equals the exact-point run.
    const int K = 4;
    const auto sym_d = derive_at(K, "", false);
    const auto num_d = derive_at(K, kPointA, false);
    const exmap pt = num_d.point.substitutions();
    bool ok = true;
    std::size_t compared = 0;
    for (const auto& name : sym_d.series_names)
        for (int j = 0; j <= K; ++j)
            for (int k = 0; k <= j; ++k) {
                ok = ok && same(sym_d.cos_coefficient(name, j, k).subs(pt), num_d.cos_coefficient(name, j, k));
                ok = ok && same(sym_d.sin_coefficient(name, j, k).subs(pt), num_d.sin_coefficient(name, j, k));
                compared += 2;
            }
    for (int j = 0; j <= K; ++j) ok = ok && same(sym_d.mean_velocity[j].subs(pt), num_d.mean_velocity[j]);
    verify(ok, "symbolic order-4 coefficients at the point equal the exact-ring ones (" + std::to_string(compared) +
                   " coefficients)");
}

void parity() {
    const auto d = derive_at(6, kPointB, false);
    bool ok = true;
    for (const auto& name : d.series_names)
        for (int j = 0; j <= 6; ++j)
            for (const auto& h : d.series.at(name)[static_cast<std::size_t>(j)])
                ok = ok && (h.k <= j) && ((j - h.k) % 2 == 0);
    verify(ok, "order j carries only harmonics k <= j with k = j (mod 2)");
    bool tuned = true;
    for (int j = 2; j <= 6; ++j)
        for (const auto& h : d.series.at("n")[static_cast<std::size_t>(j)]) tuned = tuned && h.k >= 2;
    verify(tuned, "n_j (j >= 2) has zero mean and no first harmonic");
    bool sinusoidal = true;
    for (int j = 0; j <= 6; ++j)
        for (const auto& h : d.series.at("f")[static_cast<std::size_t>(j)]) sinusoidal = sinusoidal && h.k == 1;
    verify(sinusoidal, "tuned f has only a first harmonic through order 6");
}

void reversion() {
    const int K = 7;
    const auto d = derive_at(K, kPointA, false);
    // eta(r0(eta)) = eta through order K, with r0(eta) = sum r_j eta^j.
    const symbol e("e");
    ex r0 = 0;
    for (int j = 1; j <= K; ++j) r0 += d.forcing_amplitude[j] * pow(e, j);
    ex back = 0;
    for (int j = 1; j <= K; ++j) back += d.eta_of_r0[j] * pow(r0, j);
    back = expand(back);
    bool ok = true;
    for (int j = 1; j <= K; ++j) ok = ok && same(back.coeff(e, j), j == 1 ? 1 : 0);
    verify(ok, "eta(r0(eta)) = eta + O(eta^8): the reversion inverts the forcing amplitude series");
    verify_equal(d.forcing_amplitude[1], d.rho, "r_1 = rho_omega");
}

// The floating-point rings run the same engine code: at K = 8 they agree
// with the exact rational derivation to 1e-12 (double) and 1e-45 (50 digits).
void numeric_rings() {
    const int K = 8;
    const auto model = bristlebot_model();
    const auto point = bristlebot::ParameterPoint::parse(kPointA, *model);
    bristlebot::DerivationOptions o;
    o.order = K;
    o.reversal = false;
    const auto exact = bristlebot::derive(model, point, o);
    o.ring = bristlebot::RingKind::Double;
    const auto dbl = bristlebot::derive(model, point, o);
    o.ring = bristlebot::RingKind::Float;
    o.digits = 50;
    const auto hp = bristlebot::derive(model, point, o);
    double worst_double = 0, worst_float_log10 = -1000;
    for (const auto& name : exact.series_names)
        for (int j = 0; j <= K; ++j)
            for (int k = 0; k <= j; ++k)
                for (bool sine : {false, true}) {
                    const ex e = sine ? exact.sin_coefficient(name, j, k) : exact.cos_coefficient(name, j, k);
                    const ex d = sine ? dbl.sin_coefficient(name, j, k) : dbl.cos_coefficient(name, j, k);
                    const ex f = sine ? hp.sin_coefficient(name, j, k) : hp.cos_coefficient(name, j, k);
                    const numeric scale = std::max(numeric(1), abs(ex_to<numeric>(e.evalf())));
                    const double rd = ex_to<numeric>(abs((d - e).evalf()) / scale).to_double();
                    worst_double = std::max(worst_double, rd);
                    const numeric nd = [&] {
                        const bristlebot::ScopedDigits precision(80);
                        return ex_to<numeric>((abs((f - e).evalf()) / scale).evalf());
                    }();
                    if (!nd.is_zero())
                        worst_float_log10 =
                            std::max(worst_float_log10, ex_to<numeric>(log(nd).evalf()).to_double() / std::log(10.0));
                }
    std::ostringstream wd;
    wd << std::scientific << std::setprecision(2) << worst_double;
    verify(worst_double < 1e-12,
           "complex<double> ring agrees with the exact ring at K = 8 (worst relative " + wd.str() + ")");
    verify(worst_float_log10 < -45, "50-digit CLN float ring agrees with the exact ring at K = 8 (worst relative 1e" +
                                        std::to_string(static_cast<int>(worst_float_log10)) + ")");
}

}  // namespace

TEST_CASE("residual_point_a") { residual_point_a(); }
TEST_CASE("residual_point_b") { residual_point_b(); }
TEST_CASE("exact_values") { exact_values(); }
TEST_CASE("rings_agree") { rings_agree(); }
TEST_CASE("parity") { parity(); }
TEST_CASE("reversion") { reversion(); }
TEST_CASE("numeric_rings") { numeric_rings(); }
