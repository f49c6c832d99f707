// Every formula of the paper's section 3 against the engine's symbolic
// derivation. The expected values are typed from the paper (equation
// labels in the case names); where the paper and the engine differ the
// case shows both and decides with an independent test (the residual
// check, or the defining property of the quantity). See docs/errata.md.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "check_util.h"

#include "check/residual_check.h"

using namespace GiNaC;
using namespace check;

namespace {

const ex xi = sym("xi"), lambda = sym("lambda"), omega = sym("omega"), c = sym("c"), t = sym("tan_alpha");

const bristlebot::Derivation& order2() {
    static const bristlebot::Derivation d = derive_at(2);
    return d;
}

// coeffone
const ex D1 = 1 + pow(xi - lambda, 2);
const ex th1c = -xi / D1, th1s = (1 - lambda * (xi - lambda)) / D1;
const ex w1c = lambda * (xi - lambda) / D1, w1s = -lambda / D1;

void zero_order() {
    const auto& d = order2();
    verify_equal(d.cos_coefficient("theta", 0, 0), 1, "(zeroord) theta_0 = 1");
    verify(d.series.at("w")[0].empty(), "(zeroord) w_0 = 0");
}

void first_order() {
    const auto& d = order2();
    verify_equal(d.cos_coefficient("theta", 1, 1), th1c, "(coeffone) theta_1^c = -xi/(1+(xi-lambda)^2)");
    verify_equal(d.sin_coefficient("theta", 1, 1), th1s,
                 "(coeffone) theta_1^s = (1-lambda(xi-lambda))/(1+(xi-lambda)^2)");
    verify_equal(d.cos_coefficient("w", 1, 1), w1c, "(coeffone) w_1^c = lambda(xi-lambda)/(1+(xi-lambda)^2)");
    verify_equal(d.sin_coefficient("w", 1, 1), w1s, "(coeffone) w_1^s = -lambda/(1+(xi-lambda)^2)");
    verify(d.series.at("theta")[1].size() == 1 && d.series.at("w")[1].size() == 1,
           "(oneord) theta_1, w_1 are pure first harmonics");
}

void second_order() {
    const auto& d = order2();
    const ex n2c = d.cos_coefficient("n", 2, 2), n2s = d.sin_coefficient("n", 2, 2);
    const ex q = 2 * xi - lambda / 2, D2 = 1 + pow(q, 2);
    // (coeff), with the engine's tuned n_2 inserted
    const ex th2c = (((1 - th1s) - th1c * q) / D2) / 2 + ((1 - lambda / 2 * q) * n2c - 2 * xi * n2s) / D2;
    const ex th2s = ((th1c + (1 - th1s) * q) / D2) / 2 + (2 * xi * n2c + (1 - lambda / 2 * q) * n2s) / D2;
    const ex w2c = -((w1s + w1c * q) / D2) / 4 + lambda * ((q * n2s - n2c) / D2);
    const ex w2s = ((w1c - w1s * q) / D2) / 4 - lambda * ((q * n2c + n2s) / D2);
    verify_equal(d.cos_coefficient("theta", 2, 0), c / t, "(twoord) theta_2 has mean c chi/sigma = c/tan(alpha)");
    verify_equal(d.cos_coefficient("theta", 2, 2), th2c, "(coeff) theta_2^c");
    verify_equal(d.sin_coefficient("theta", 2, 2), th2s, "(coeff) theta_2^s");
    verify_equal(d.cos_coefficient("w", 2, 2), w2c, "(coeff) w_2^c");
    verify_equal(d.sin_coefficient("w", 2, 2), w2s, "(coeff) w_2^s");
}

void mean_velocity() {
    const auto& d = order2();
    verify_equal(d.mean_velocity[2], -(xi - lambda) / (2 * D1), "(meanv) w* = -(xi-lambda)/(2(1+(xi-lambda)^2))");
    verify_equal(d.mean_velocity[2], -(w1s - th1c) / 2, "(wstar) w* = -(w_1^s - theta_1^c)/2");
    verify(d.mean_velocity[1].is_zero(), "mean(w_1) = 0: no net motion at first order");
}

void tuning_matrix() {
    const auto& d = order2();
    const ex q = 2 * xi - lambda / 2, D2 = 1 + pow(q, 2);
    const matrix Theta2(2, 2, lst{(1 - lambda / 2 * q) / D2, -2 * xi / D2, 2 * xi / D2, (1 - lambda / 2 * q) / D2});
    const matrix& engine = d.tuning_response.at(2);
    bool ok = true;
    for (unsigned i = 0; i < 2; ++i)
        for (unsigned j = 0; j < 2; ++j) ok = ok && same(engine(i, j), Theta2(i, j));
    verify(ok, "(tuning) Theta_2, the response of (theta_2^c, theta_2^s) to (n_2^c, n_2^s)");
    // n_2 makes the second harmonic of f vanish. Since theta'' carries k^2 = 4, the
    // condition is 4 (sigma omega/chi)^2 theta_2 - n_2 = 0; the paper prints it
    // without the 4 (erratum E2). f_2 = 0 itself is also confirmed by the
    // independent residual check of the tuned output (residual tests).
    const ex k2 = pow(t * omega, 2);
    verify_equal(4 * k2 * d.cos_coefficient("theta", 2, 2) - d.cos_coefficient("n", 2, 2), 0,
                 "(tuning, corrected) 4 (sigma omega/chi)^2 theta_2^c - n_2^c = 0");
    verify_equal(4 * k2 * d.sin_coefficient("theta", 2, 2) - d.sin_coefficient("n", 2, 2), 0,
                 "(tuning, corrected) 4 (sigma omega/chi)^2 theta_2^s - n_2^s = 0");
    verify(
        !same(k2 * d.cos_coefficient("theta", 2, 2) - d.cos_coefficient("n", 2, 2), 0),
        "erratum E2: the printed condition (sigma omega/chi)^2 theta_2^c - n_2^c = 0 does not hold for the tuned n_2");
    // Solvability: det(4 (sigma omega/chi)^2 Theta_2 - Id) != 0 for xi > 0.
    const matrix A = Theta2.mul_scalar(4 * k2).sub(ex_to<matrix>(unit_matrix(2)));
    const ex det = normal(A.determinant());
    verify(!det.subs(lst{xi, lambda, omega, t}, lst{numeric(1, 3), 2, 3, numeric(1, 5)}).is_zero(),
           "(tuning) 4 (sigma omega/chi)^2 Theta_2 - Id invertible at a sample point");
    verify(d.series.at("f")[2].empty(), "f_2 = 0 after tuning: the force is sinusoidal to O(eta^3)");
}

void forcing_first_order() {
    const auto& d = order2();
    const ex k2 = pow(t * omega, 2);
    verify_equal(d.cos_coefficient("f", 1, 1), k2 * th1c, "(f1) f_1^c = (sigma omega/chi)^2 theta_1^c");
    verify_equal(d.sin_coefficient("f", 1, 1), k2 * th1s - 1, "(f1) f_1^s = (sigma omega/chi)^2 theta_1^s - 1");
    const ex rho_paper = pow(t, 2) * sqrt(pow(th1c, 2) + pow(th1s - 1 / k2, 2));
    verify_equal(pow(d.rho, 2), pow(rho_paper, 2),
                 "(f1) rho_omega = (sigma/chi)^2 sqrt(theta_1c^2 + (theta_1s - chi^2/(sigma omega)^2)^2)");
    // phi: f_1 = omega^2 rho sin(tau - phi) means tan(phi) = -f_1^c/f_1^s.
    const ex tan_engine = -d.cos_coefficient("f", 1, 1) / d.sin_coefficient("f", 1, 1);
    const ex tan_paper =
        (1 / k2 - th1s) / th1c;  // printed: phi = arctan((chi^2/(sigma^2 omega^2) - theta_1^s)/theta_1^c)
    const exmap pt{{xi, 2}, {lambda, numeric(1, 2)}, {omega, 2}, {t, numeric(3, 4)}, {c, numeric(1, 3)}};
    const double phi = ex_to<numeric>(d.phi.subs(pt).evalf()).to_double();
    const double te = ex_to<numeric>(tan_engine.subs(pt).evalf()).to_double();
    verify(std::abs(std::tan(phi) - te) < 1e-12, "engine phi_omega satisfies tan(phi) = -f_1^c/f_1^s");
    // The printed formula is the reciprocal (it gives pi/2 - phi): erratum E1.
    verify_equal(tan_paper * tan_engine, 1, "erratum E1: printed tan(phi_omega) is 1/tan of the true phase (cot phi)");
}

void reversal() {
    const bristlebot::Derivation d = derive_at(4);
    verify(!d.omega_inv.empty() && same(d.omega_inv[0], 1),
           "(invform) omega_inv = 1 at leading order: Omega_inv = sqrt(k/M)/(L chi)");
    verify(d.omega_inv.size() == 3 && d.omega_inv[1].is_zero() && !d.omega_inv[2].is_zero(),
           "omega_inv = 1 + eta^2 delta_2 + O(eta^4): odd corrections vanish, delta_2 != 0");
    // delta_2 = -mean(w_4)(omega=1)/ d mean(w_2)/d omega (omega=1), with xi = lambda omega^2.
    const ex v2 = d.mean_velocity[2].subs(xi == lambda * pow(omega, 2));
    const ex v4 = d.mean_velocity[4].subs(xi == lambda * pow(omega, 2));
    const ex slope = normal(v2.diff(ex_to<symbol>(omega)).subs(omega == 1));
    verify_equal(slope, -lambda, "d w*/d omega = -lambda at omega = 1 (xi = lambda omega^2)");
    verify_equal(d.omega_inv[2], -normal(v4.subs(omega == 1)) / slope,
                 "delta_2 = -mean(w_4)/(d w*/d omega) at omega = 1");
}

void self_check_symbolic() {
    for (int K = 1; K <= 3; ++K) {
        const auto d = derive_at(K, "", false);
        const auto r = bristlebot::check_residual(d);
        verify(r.ok, "symbolic residual vanishes exactly through order " + std::to_string(K), r.failure);
    }
}

}  // namespace

TEST_CASE("zero_order") { zero_order(); }
TEST_CASE("first_order") { first_order(); }
TEST_CASE("second_order") { second_order(); }
TEST_CASE("mean_velocity") { mean_velocity(); }
TEST_CASE("tuning_matrix") { tuning_matrix(); }
TEST_CASE("forcing_first_order") { forcing_first_order(); }
TEST_CASE("reversal") { reversal(); }
TEST_CASE("self_check_symbolic") { self_check_symbolic(); }
