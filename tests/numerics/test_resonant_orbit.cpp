// Shooting with unknown constants (numerics/resonant_orbit.h) on hand-written
// systems, against independent values:
//   van_der_pol: x'' - mu (1 - x^2) x' + x = 0 in tau = omega t, i.e.
//     omega^2 x'' - mu omega (1 - x^2) x' + x = 0, phase b_1(x) = 0.
//     - the period 2 pi / omega at mu = 1 against the published
//       T(1) = 6.663286859323 (P. Amore, "Computing the solutions of the van
//       der Pol equation to arbitrary precision", arXiv:2111.12198, 2021;
//       the same value is the limit of the Pade-summed series of Andersen
//       and Geer, SIAM J. Appl. Math. 42 (1982) 678);
//     - omega(mu) at small mu against the Lindstedt series
//       1 - mu^2/16 + 17 mu^4/3072 + 35 mu^6/884736 (Andersen and Geer
//       1982), the error falling at the next order (8);
//     - the monodromy: one multiplier 1 (autonomous), and det M equal to
//       exp of the integrated divergence (Liouville), a second method.
//   mathieu: w'' + (a - 2 q cos 2 tau) w = 0 (DLMF 28.2.1), amplitude
//     a_1(w) = 1, a unknown:
//     - a against the even 2pi-periodic characteristic value a_1(q) from a
//       Hill matrix inside the test (the recurrence of DLMF §28.4
//       for ce_1 = sum A_{2m+1} cos (2m+1) tau, truncated at 40 terms), and
//       at q = 1 against A&S Table 20.1, a_1(1) = 1.8591081;
//     - against DLMF §28.6(i), a_1 = 1 + q - q^2/8 - q^3/64 - q^4/1536
//       + 11 q^5/36864 + ..., the error falling at order 6;
//     - the monodromy at the Hill value has tr M = 2 (multiplier +1 twice);
//       moved off it by da, |tr M - 2| grows linearly in da.
//   forced_duffing: at prescribed amplitude A (a_1(x) = A, b_1(x) = 0) the
//     frequency Omega and forcing phase phi against the first-order
//     solvability conditions (a hand derivation in the test), on both
//     branches of the response curve, errors O(eps^2) and O(eps).
//   refusals: a missing phase condition (rank-deficient Jacobian) and a
//   condition on no state component are NumericFailure, never a hang.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "support/checks.h"

#include "numerics/resonant_orbit_solver.h"

// hill_a1's reference eigenvalue; Eigen 3.4's kernels trip a GCC 12 -Wmaybe-uninitialized false positive.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Eigenvalues>
#pragma GCC diagnostic pop
#include <cmath>
#include <string>
#include <vector>

using namespace bristlebot;
using namespace bristlebot::testing;

namespace {

// State (x, x', omega); omega' = 0.
struct VanDerPol {
    static constexpr std::size_t dim = 3;
    using State = std::array<double, 3>;
    double mu;
    template <class S>
    void operator()(const std::array<S, 3>& z, std::array<S, 3>& dz, double) const {
        const S& x = z[0];
        const S& v = z[1];
        const S& w = z[2];
        dz[0] = v;
        dz[1] = (mu * w * (1.0 - x * x) * v - x) / (w * w);
        dz[2] = S(0.0);
    }
    double normal_force(const State&, double) const { return 1.0; }
    double period() const { return kTwoPi; }
    std::string describe() const { return "van der Pol system, mu=" + num(mu); }
};

// State (w, w', a); a' = 0.
struct Mathieu {
    static constexpr std::size_t dim = 3;
    using State = std::array<double, 3>;
    double q;
    template <class S>
    void operator()(const std::array<S, 3>& z, std::array<S, 3>& dz, double tau) const {
        dz[0] = z[1];
        dz[1] = -(z[2] - 2.0 * q * std::cos(2.0 * tau)) * z[0];
        dz[2] = S(0.0);
    }
    double normal_force(const State&, double) const { return 1.0; }
    double period() const { return kTwoPi; }
    std::string describe() const { return "Mathieu system, q=" + num(q); }
};

// a_1(q): the lowest eigenvalue of the symmetric tridiagonal Hill matrix
// of ce_1 (DLMF §28.4, coefficients A_{2m+1}): diagonal 1 + q, 9, 25, ...,
// off-diagonal q.
double hill_a1(double q, int terms = 40) {
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(terms, terms);
    for (int m = 0; m < terms; ++m) {
        H(m, m) = double((2 * m + 1) * (2 * m + 1)) + (m == 0 ? q : 0.0);
        if (m + 1 < terms) H(m, m + 1) = H(m + 1, m) = q;
    }
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H, Eigen::EigenvaluesOnly).eigenvalues()(0);
}

ShootingOptions tight() {
    ShootingOptions s;
    s.integration.abs_tol = s.integration.rel_tol = 1e-14;
    s.residual_tol = 1e-12;
    s.samples = 128;
    return s;
}

ResonantOrbit van_der_pol(double mu, const VanDerPol::State& guess) {
    const std::vector<FourierCondition> phase = {{0, 1, true, 0.0}};  // b_1(x) = 0
    return find_resonant_orbit(VanDerPol{mu}, 1, phase, guess, tight());
}

ResonantOrbit mathieu(double q) {
    const std::vector<FourierCondition> amplitude = {{0, 1, false, 1.0}};  // a_1(w) = 1
    return find_resonant_orbit(Mathieu{q}, 1, amplitude, {1.0, 0.0, 1.0 + q}, tight());
}

// Forced, weakly damped Duffing oscillator at primary resonance in
// tau = Omega t: Omega^2 x'' + eps mu Omega x' + x + eps x^3 = eps F cos(tau + phi).
// State (x, x', Omega, phi); the amplitude a_1(x) = A and the phase
// b_1(x) = 0 are prescribed, Omega and phi are the unknown constants.
struct ForcedDuffing {
    static constexpr std::size_t dim = 4;
    using State = std::array<double, 4>;
    double eps, mu, F;
    template <class S>
    void operator()(const std::array<S, 4>& z, std::array<S, 4>& dz, double tau) const {
        using std::cos;
        const S& x = z[0];
        const S& W = z[2];
        dz[0] = z[1];
        dz[1] = (eps * F * cos(tau + z[3]) - eps * mu * W * z[1] - x - eps * x * x * x) / (W * W);
        dz[2] = S(0.0);
        dz[3] = S(0.0);
    }
    double normal_force(const State&, double) const { return 1.0; }
    double period() const { return kTwoPi; }
    std::string describe() const { return "forced Duffing system, eps=" + num(eps); }
};

double slope(double e0, double e1, double h0, double h1) { return std::log(e0 / e1) / std::log(h0 / h1); }

}  // namespace

TEST_CASE("van_der_pol") {
    // mu = 1: far from the small-parameter regime; Newton from the
    // harmonic guess (x = 2 cos tau, omega = 1).
    const ResonantOrbit o = van_der_pol(1.0, {2.0, 0.0, 1.0});
    const double T = kTwoPi / o.u[2];
    near(T, 6.663286859323, 1e-10, "van der Pol period T(mu=1) vs Amore (2021), 6.663286859323");
    less(o.residual, 1e-12, "van der Pol shooting residual at mu=1");
    check(o.rank == 3, "Jacobian of (periodicity, phase) regular at mu=1", "rank " + std::to_string(o.rank));
    // Monodromy: one multiplier at 1; det M = exp(int div f) with
    // div f = mu (1 - x^2) / omega (Liouville), the integral by the
    // trapezoid rule on the samples.
    double div = 0;
    for (const auto& s : o.samples) div += 1.0 * (1.0 - s[0] * s[0]) / o.u[2];
    div *= kTwoPi / double(o.samples.size());
    double nearest = 1e300;
    for (const auto& mu : o.floquet_multipliers) nearest = std::min(nearest, std::abs(mu - 1.0));
    less(nearest, 1e-9, "van der Pol: a Floquet multiplier at 1 (the flow direction)");
    near(o.monodromy.determinant(), std::exp(div), 1e-9 * std::exp(div),
         "van der Pol: det M = exp(integral of the divergence) (Liouville)");

    // Small mu: omega against the Lindstedt series through mu^6; the error
    // is O(mu^8).
    std::vector<double> mus = {0.8, 0.4, 0.2}, err;
    for (double mu : mus) {
        const ResonantOrbit s = van_der_pol(mu, {2.0, 0.0, 1.0});
        const double m2 = mu * mu;
        const double series = 1 - m2 / 16 + 17 * m2 * m2 / 3072 + 35 * m2 * m2 * m2 / 884736;
        err.push_back(std::abs(s.u[2] - series));
        near(std::hypot(s.fourier[0], 0.0), 0.0, 1e-12, "phase condition b_1(x) = 0 met at mu=" + num(mu));
        // x(0) = a_1 + a_3 + ... = 2 + O(mu^2): the amplitude 2 of the zero-order solution.
        near(s.u[0], 2.0, 0.2 * m2, "van der Pol x(0) = 2 + O(mu^2) at mu=" + num(mu));
    }
    for (std::size_t i = 1; i < mus.size(); ++i)
        within(slope(err[i - 1], err[i], mus[i - 1], mus[i]), 7.7, 8.5,
               "van der Pol |omega - series through mu^6| observed order 8 (mu " + num(mus[i - 1]) + " -> " +
                   num(mus[i]) + "), errors " + num(err[i - 1]) + ", " + num(err[i]));
}

TEST_CASE("mathieu") {
    near(hill_a1(1.0), 1.8591081, 1e-7, "Hill matrix a_1(1) vs A&S Table 20.1 (1.8591081)");
    for (double q : {1.0, 0.3}) {
        const ResonantOrbit o = mathieu(q);
        near(o.u[2], hill_a1(q), 1e-11, "Mathieu a from shooting vs the Hill matrix, q=" + num(q));
        near(o.u[1], 0.0, 1e-11, "ce_1 is even: w'(0) = 0, q=" + num(q));
        double b1 = 0;
        {
            std::vector<double> w;
            for (const auto& s : o.samples) w.push_back(s[0]);
            b1 = fourier_coefficient(w, 1, true);
        }
        near(b1, 0.0, 1e-11, "ce_1 has no sin tau component, q=" + num(q));
        // The monodromy at the Hill value: tr M = 2; at a +- da it moves linearly.
        Mathieu sys{q};
        const double a = hill_a1(q);
        const auto trace_at = [&](double aa) {
            return state_monodromy(sys, 1, {1.0, 0.0, aa}, tight().integration).trace();
        };
        less(std::abs(trace_at(a) - 2.0), 1e-10, "Mathieu |tr M - 2| at a = a_1(q) (Hill), q=" + num(q));
        const double d1 = std::abs(trace_at(a + 1e-4) - 2.0), d2 = std::abs(trace_at(a + 5e-5) - 2.0);
        within(d1 / d2, 1.9, 2.1, "Mathieu |tr M - 2| linear in a - a_1 near a_1, q=" + num(q));
    }
    // The series of DLMF §28.6(i) through q^5; error O(q^6).
    std::vector<double> qs = {0.4, 0.2, 0.1}, err;
    for (double q : qs) {
        const double series =
            1 + q - q * q / 8 - std::pow(q, 3) / 64 - std::pow(q, 4) / 1536 + 11 * std::pow(q, 5) / 36864;
        err.push_back(std::abs(mathieu(q).u[2] - series));
    }
    for (std::size_t i = 1; i < qs.size(); ++i)
        within(slope(err[i - 1], err[i], qs[i - 1], qs[i]), 5.7, 6.5,
               "Mathieu |a - series through q^5| observed order 6 (q " + num(qs[i - 1]) + " -> " + num(qs[i]) +
                   "), errors " + num(err[i - 1]) + ", " + num(err[i]));
}

TEST_CASE("forced_duffing") {
    // First-order solvability (hand derivation, x = A cos tau + O(eps),
    // Omega = 1 + eps sigma): sin phi = mu A / F, and
    // sigma = (3 A^3 / 4 - F cos phi) / (2 A), cos phi = +-sqrt(1 - (mu A/F)^2):
    // the two branches of the response curve at one amplitude. The
    // integrated Omega must approach 1 + eps sigma as O(eps^2) on both.
    const double mu = 1.0, F = 1.0;
    for (double A : {0.5, 0.9})
        for (int branch : {+1, -1}) {
            const double s = mu * A / F;
            const double phi0 = branch > 0 ? std::asin(s) : kTwoPi / 2 - std::asin(s);
            const double sigma = (0.75 * A * A * A - F * std::cos(phi0)) / (2 * A);
            std::vector<double> epss = {0.04, 0.02, 0.01}, err, err_phi;
            for (double eps : epss) {
                const std::vector<FourierCondition> c = {{0, 1, false, A}, {0, 1, true, 0.0}};
                const ResonantOrbit o = find_resonant_orbit(ForcedDuffing{eps, mu, F}, 2, c,
                                                            {A, 0.0, 1 + eps * sigma, phi0}, tight());
                err.push_back(std::abs(o.u[2] - (1 + eps * sigma)));
                err_phi.push_back(std::abs(o.u[3] - phi0));
            }
            const std::string tag = " (A=" + num(A) + ", cos phi " + (branch > 0 ? ">" : "<") + " 0)";
            for (std::size_t i = 1; i < epss.size(); ++i) {
                within(slope(err[i - 1], err[i], epss[i - 1], epss[i]), 1.8, 2.3,
                       "Duffing |Omega - (1 + eps sigma)| observed order 2" + tag + ", errors " + num(err[i - 1]) +
                           ", " + num(err[i]));
                within(slope(err_phi[i - 1], err_phi[i], epss[i - 1], epss[i]), 0.8, 1.3,
                       "Duffing |phi - phi_0| observed order 1" + tag);
            }
        }
}

TEST_CASE("refusals") {
    auto message = [](auto&& f) -> std::string {
        try {
            f();
        } catch (const NumericFailure& e) {
            return e.what();
        }
        return "";
    };
    const std::string none = message([] { find_resonant_orbit(VanDerPol{0.2}, 1, {}, {2.0, 0.0, 1.0}, tight()); });
    check(none.find("do not determine") != std::string::npos,
          "van der Pol without a phase condition: NumericFailure (rank-deficient)", none);
    const std::string bad = message([] {
        find_resonant_orbit(VanDerPol{0.2}, 1, {{2, 1, true, 0.0}}, {2.0, 0.0, 1.0}, tight());
    });
    check(bad.find("names no state component") != std::string::npos,
          "a condition on the constant itself: NumericFailure", bad);
}
