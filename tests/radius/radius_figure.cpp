// Data for docs/radius.md (not a test; target radius_figure): the mean
// velocity of the bristle-bot at the default point against the amplitude
// eta, inside and beyond the radius of convergence, from
//   - direct integration: the forced system (the paper's Appendix), whose
//     forcing amplitude r0 is solved for (secant method) so that the first
//     harmonic of the normal force n(tau) along the orbit has amplitude eta,
//     which is what eta means in the tuned model; no series enters;
//   - the truncated series sum_{j<=K} eta^j mean(w_j), K = 20, 40, 80;
//   - the diagonal Pade approximants [M/M] in eta^2 of the same orders (4M = K);
// and the minimum of n along the integrated orbit. The scan stops where no
// orbit with n > 0 exists (the feet leave the ground).
// Usage: radius_figure OUT.dat
#include "engine/derivation.h"
#include "app/bristlebot/ode_systems.h"
#include "numerics/periodic_orbit.h"
#include "resum/pade.h"
#include "resum/radius_report.h"

#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <optional>

using namespace bristlebot;

namespace {

constexpr double kXi = 2, kLambda = 0.5, kOmega = 2, kTan = 0.75, kC = 1.0 / 3;

struct Forced {
    double amplitude = 0, mean_w = 0;
};

// Continuation: each orbit starts from the last one found (from rest, the
// transient of a large forcing lifts the feet, n <= 0).
std::optional<ForcedSystem::State> last_orbit;
double min_n = 0;  // of the last orbit

Forced forced_orbit(double eta, double r0) {
    const NormalizedParams p{kXi, kLambda, kOmega, std::atan(kTan), kC * eta * eta};
    const ForcedSystem sys(p, r0);
    ShootingOptions opt;
    opt.integration.abs_tol = opt.integration.rel_tol = 1e-13;
    opt.residual_tol = 1e-10;
    const auto o = find_periodic_orbit(sys, last_orbit ? *last_orbit : forced_rest_state(p), opt);
    last_orbit = o.q;
    std::complex<double> h = 0;
    min_n = 1e300;
    for (std::size_t i = 0; i < o.samples.size(); ++i) {
        const double n = sys.normal_force(o.samples[i], o.t[i]);
        min_n = std::min(min_n, n);
        h += n * std::exp(std::complex<double>(0, -o.t[i]));
    }
    return {2.0 * std::abs(h) / static_cast<double>(o.samples.size()), o.mean[2]};
}

// mean(w) at amplitude eta by direct integration; r0 from the secant method.
double integrated_mean(double eta, double& r0_guess) {
    double r_a = r0_guess, r_b = r0_guess * 1.01;
    double g_a = forced_orbit(eta, r_a).amplitude - eta;
    for (int it = 0; it < 40; ++it) {
        const Forced f = forced_orbit(eta, r_b);
        const double g_b = f.amplitude - eta;
        if (std::fabs(g_b) < 1e-12) {
            r0_guess = r_b;
            return f.mean_w;
        }
        const double r_next = r_b - g_b * (r_b - r_a) / (g_b - g_a);
        r_a = r_b, g_a = g_b, r_b = r_next;
    }
    throw std::runtime_error("secant method for r0 did not converge");
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) return 2;
    const auto model = std::make_shared<const Model>(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot.model"));
    DerivationOptions o;
    o.order = 100;
    o.reversal = false;
    o.ring = RingKind::Float;
    o.digits = 50;
    const Derivation d = derive(model, ParameterPoint::parse("xi=2,lambda=1/2,tan_alpha=3/4,c=1/3", *model), o);
    const resum::CoefficientSequence mean = resum::mean_sequence(d);
    const double R = resum::analyse_radius(d).series.at(0).best().radius;
    std::FILE* out = std::fopen(argv[1], "w");
    std::fprintf(out, "# radius of mean(w) (Pade, K = 100, 50 digits): %.5f\n", R);
    std::fprintf(out, "# eta  integrated  trunc20 trunc40 trunc80  pade5_5 pade10_10 pade20_20  min_n(orbit)\n");
    double r0 = 0.4 * 0.025;
    double eta = 0;
    for (int i = 1; eta < 0.98; ++i) {
        const double step = eta < 0.6 ? 0.025 : 0.0125;
        eta += step;
        double exact;
        try {
            exact = integrated_mean(eta, r0);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "eta = %.2f: %s\n", eta, e.what());
            break;
        }
        std::fprintf(out, "%.3f %.12e", eta, exact);
        for (int K : {20, 40, 80}) std::fprintf(out, " %.12e", static_cast<double>(mean.partial_sum(eta, K / 2)));
        for (int M : {5, 10, 20})
            std::fprintf(out, " %.12e", static_cast<double>(resum::pade(mean.b, M, M)(eta * eta)));
        std::fprintf(out, " %.6f\n", min_n);
        r0 *= eta > 0 ? (eta + step) / eta : 1;  // r0 ~ rho eta: the next guess
    }
    std::fclose(out);
    return 0;
}
