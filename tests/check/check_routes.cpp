// The two routes through the engine describe the same robot (issue 7):
// the tuned route (n an ansatz, tuned so the force is sinusoidal) and the
// forced route (f = omega^2 r0 sin tau given, n unknown), with eps held
// fixed (c' r0^2 = c eta^2). src/engine/route_correspondence.h writes the
// forced route's series in eta; here they must equal the tuned route's
// coefficient by coefficient, exactly.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "check_util.h"

#include "app/bristlebot/route_correspondence.h"
#include "series/scoped_digits.h"

#include <chrono>
#include <cmath>

using namespace GiNaC;
using namespace check;
using bristlebot::PowerSeries;
using bristlebot::RouteCorrespondence;

namespace {

// First order at which the series differ, or -1.
int first_difference(const PowerSeries& a, const PowerSeries& b, std::string& detail) {
    for (int j = 0; j <= std::min(a.order(), b.order()); ++j)
        if (!same(a[j], b[j])) {
            detail = "order " + std::to_string(j) + ": tuned " + bristlebot::exact_string(a[j]) + " vs forced " +
                     bristlebot::exact_string(b[j]);
            return j;
        }
    return -1;
}

void mean_velocity_agrees(int K, const std::string& at, const std::string& label) {
    const auto start = std::chrono::steady_clock::now();
    const auto tuned = derive_at(K, at, false);
    const auto forced = derive_forced(K, at);
    const RouteCorrespondence map(tuned, forced);
    std::string detail;
    const int diff = first_difference(map.tuned_mean_velocity(), map.forced_mean_velocity(), detail);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    verify(diff < 0,
           "eps fixed, " + label +
               ": forced mean velocity in r0, composed with r0(eta) and c' = c eta^2/r0^2, "
               "equals the tuned series exactly through eta^" +
               std::to_string(K) + " (" + std::to_string(seconds).substr(0, 5) + " s)",
           detail);
    // Not vacuous: mean(w_4) depends on c, and c' = c/Q differs from c, so
    // the eps relation between the orderings is exercised.
    if (K >= 4) {
        const ex c = sym("c");
        verify(!normal(map.tuned_mean_velocity()[4].diff(ex_to<symbol>(c))).is_zero() &&
                   !same(map.ordering_parameter_forced()[0], c),
               label + ": mean(w_4) depends on c and c'_0 = c/Q_0 != c");
    }
}

void eps_fixed_symbolic() { mean_velocity_agrees(4, "", "all parameters symbolic"); }

void eps_fixed_point() {
    mean_velocity_agrees(8, "xi=2,lambda=1/2,tan_alpha=3/4", "xi=2, lambda=1/2, tan_alpha=3/4, c symbolic");
    mean_velocity_agrees(8, "xi=1/3,lambda=5/2,omega=3/7,tan_alpha=2",
                         "xi=1/3, lambda=5/2, omega=3/7, tan_alpha=2, c symbolic");
}

void time_shift(int K, const std::string& at, const std::string& label) {
    const auto tuned = derive_at(K, at, false);
    const auto forced = derive_forced(K, at);
    const RouteCorrespondence map(tuned, forced);
    for (const std::string name : {"theta", "w", "n"})
        for (int k = 0; k <= K; ++k) {
            std::string detail;
            const int diff = first_difference(map.tuned_harmonic(name, k), map.forced_harmonic(name, k), detail);
            verify(diff < 0,
                   label + ": harmonic " + std::to_string(k) + " of " + name +
                       ": forced route at tau - Phi equals the tuned route through eta^" + std::to_string(K),
                   detail);
        }
}

void time_shift_symbolic() { time_shift(3, "", "all symbolic"); }
void time_shift_point() {
    time_shift(6, "xi=2,lambda=1/2,tan_alpha=3/4", "xi=2, lambda=1/2, tan_alpha=3/4, c symbolic");
    time_shift(8, "xi=1/3,lambda=5/2,omega=3/7,tan_alpha=2", "xi=1/3, lambda=5/2, omega=3/7, tan_alpha=2, c symbolic");
}

// sum_p coefficients[p] s^p with the given substitutions, in 30 digits.
numeric evaluate(const std::vector<ex>& coefficients, const ex& s, const exmap& values) {
    ex total = 0;
    for (std::size_t p = 0; p < coefficients.size(); ++p)
        total += coefficients[p].subs(values) * pow(s, static_cast<int>(p));
    return ex_to<numeric>(total.evalf());
}

// The reversal frequency from both routes for the same robot: the tuned
// route at amplitude eta (eps = c eta^2) reverses at omega_T(eta); there
// its force amplitude is r0 = |sum_j r_j(omega_T) eta^j|, and the forced
// route at that r0 with the same eps (c' = eps/r0^2) must reverse at the
// same omega. Both are truncated at order K = 6 (delta_0..delta_4), so the
// difference must fall as eta^6.
void reversal_amplitudes() {
    const int K = 6;
    const std::string at = "lambda=1/2,tan_alpha=3/4";  // xi = lambda omega^2, omega symbolic
    const numeric c(1, 3);
    bristlebot::DerivationOptions o;
    o.order = K;
    const auto tuned =
        bristlebot::derive(bristlebot_model(), bristlebot::ParameterPoint::parse(at, *bristlebot_model()), o);
    const auto forced = bristlebot::derive(forced_model(), bristlebot::ParameterPoint::parse(at, *forced_model()), o);
    const ex omega = sym("omega"), c_tuned = sym("c"), c_forced = forced_model()->symbols().at("c");
    verify(tuned.omega_inv.size() == 5 && forced.omega_inv.size() == 5 && !tuned.omega_inv[4].is_zero(),
           "both routes give omega_inv through the 4th power of their amplitude at order 6");
    const bristlebot::ScopedDigits precision(30);
    std::vector<double> etas{0.2, 0.1, 0.05}, gaps;
    for (const double eta_d : etas) {
        const numeric eta = ex_to<numeric>(numeric(eta_d).evalf());
        const numeric omega_T = evaluate(tuned.omega_inv, eta, {{c_tuned, c}});
        const numeric r0 = abs(evaluate(tuned.forcing_amplitude, eta, {{c_tuned, c}, {omega, omega_T}}));
        const numeric c_prime = c * eta * eta / (r0 * r0);
        const numeric omega_F = evaluate(forced.omega_inv, r0, {{c_forced, c_prime}});
        gaps.push_back(abs(omega_T - omega_F).to_double());
        std::cout << "      eta = " << eta_d << ": omega_T = " << omega_T.to_double() << ", r0 = " << r0.to_double()
                  << ", omega_F = " << omega_F.to_double() << ", |difference| = " << gaps.back() << "\n";
    }
    bool rate_ok = true;
    std::string orders;
    for (std::size_t i = 1; i < gaps.size(); ++i) {
        const double order = std::log(gaps[i - 1] / gaps[i]) / std::log(etas[i - 1] / etas[i]);
        orders += std::to_string(order).substr(0, 5) + " ";
        rate_ok = rate_ok && order >= 6 - 0.3;
    }
    verify(rate_ok && gaps.back() < 1e-6,
           "reversal frequency: tuned and forced routes agree for the same r0 and eps, "
           "the difference falling as eta^6 (observed orders " +
               orders + ")");
}

}  // namespace

TEST_CASE("eps_fixed_symbolic") { eps_fixed_symbolic(); }
TEST_CASE("eps_fixed_point") { eps_fixed_point(); }
TEST_CASE("time_shift_symbolic") { time_shift_symbolic(); }
TEST_CASE("time_shift_point") { time_shift_point(); }
TEST_CASE("reversal_amplitudes") { reversal_amplitudes(); }
