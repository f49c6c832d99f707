// Data for the response-curve figure of docs/numerics.md (not a test; target
// duffing_response_figure): the forced, weakly damped Duffing oscillator at
// primary resonance, derivations/duffing_resonance.model,
//   (1 + eps sigma)^2 x'' + 2 eps mu (1 + eps sigma) x' + x + eps x^3
//       = eps (Fc cos tau + Fs sin tau),   x = A cos tau + ...,
// whose constants (Fc, Fs) are the forcing that sustains the response of
// first-harmonic amplitude A at detuning sigma. At a fixed forcing level F
// the response curve is the level set Fc^2 + Fs^2 = F^2 in (sigma, A); at
// each A it has two points (sigma below and above the backbone), and the
// curve passes through the folds. For each A of a grid and each branch:
//   - series K: sigma with Fc_K^2 + Fs_K^2 = F^2, Fc_K = sum_{j<=K} eps^j Fc_j
//     (bisection, one root on each side of the minimum of F^2 over sigma; exact
//     coefficients at each trial point), for K = 0 (the classical first-order response) and K;
//   - integrated: sigma with Fc^2 + Fs^2 = F^2 for the constants of the
//     integrated orbit (the model's own equations shot with Fc, Fs as
//     unknowns and the normalizations as conditions, verify/model_system.h),
//     no series entering except as the starting guess.
// Usage: duffing_response_figure OUT.dat  (columns: A, branch, Omega of series
// K = 0, series K, integrated; Omega = 1 + eps sigma).
#include "engine/derivation.h"
#include "model/model_library.h"
#include "numerics/compiled_system.h"
#include "verify/model_system.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

using namespace bristlebot;

namespace {

constexpr double kEps = 0.1, kMu = 0.1, kF = 0.3;
constexpr int kOrder = 4;

std::shared_ptr<const Model> model;

Derivation derive_at(double A, double sigma, int K) {
    const ParameterPoint p = ParameterPoint::from_doubles({{"A", A}, {"sigma", sigma}, {"mu", kMu}}, *model);
    DerivationOptions o;
    o.order = K;
    o.reversal = false;
    return derive(model, p, o);
}

double partial_sum(const Derivation& d, const std::string& c, int K) {
    double s = 0, power = 1;
    const auto& v = d.constants.at(c);
    for (int j = 0; j <= K && j < int(v.size()); ++j, power *= kEps) s += power * d.value(v[std::size_t(j)]);
    return s;
}

// F^2 - kF^2 from the series through order K.
double series_excess(double A, double sigma, int K) {
    const Derivation d = derive_at(A, sigma, K);
    const double fc = partial_sum(d, "Fc", K), fs = partial_sum(d, "Fs", K);
    return fc * fc + fs * fs - kF * kF;
}

// F^2 - kF^2 from the integrated orbit's constants.
double integrated_excess(double A, double sigma) {
    const Derivation d = derive_at(A, sigma, kOrder);
    const verify::ModelSystem system(model);
    const CompiledRhs rhs = system.instantiate(d, kEps, kOrder);
    std::vector<double> guess;
    for (const auto& s : system.state())
        guess.push_back(verify::ModelSystem::truncated(d, s.function, kEps, kOrder).value(0.0, s.derivative));
    for (const std::string& c : system.constants()) guess.push_back(partial_sum(d, c, kOrder));
    std::vector<FourierCondition> conditions;
    for (const Normalization& nz : model->normalizations())
        conditions.push_back({system.locate(nz.function), nz.harmonic, nz.sine, d.value(nz.zero_order_value)});
    ShootingOptions opt;
    opt.integration.abs_tol = opt.integration.rel_tol = 1e-13;
    opt.residual_tol = 1e-11;
    opt.samples = 128;
    const ResonantOrbit o = find_compiled_resonant_orbit(rhs, system.constants().size(), conditions, guess, opt);
    const std::size_t n = system.state().size();
    const double fc = o.u[n], fs = o.u[n + 1];
    return fc * fc + fs * fs - kF * kF;
}

// A root of g near x0 by the secant method.
double secant(const std::function<double(double)>& g, double x0) {
    double a = x0, b = x0 + 1e-3, ga = g(a), gb = g(b);
    for (int k = 0; k < 40 && std::abs(b - a) > 1e-12; ++k) {
        const double c = b - gb * (b - a) / (gb - ga);
        a = b;
        ga = gb;
        b = c;
        gb = g(b);
    }
    if (!(std::abs(gb) < 1e-10)) throw std::runtime_error("secant method did not converge");
    return b;
}

// The root of g in [a, b] (g(a), g(b) of opposite signs) by bisection.
double bisect(const std::function<double(double)>& g, double a, double b) {
    double ga = g(a);
    if (ga * g(b) > 0) throw std::runtime_error("no sign change in the bracket");
    for (int k = 0; k < 60 && b - a > 1e-13; ++k) {
        const double c = 0.5 * (a + b), gc = g(c);
        if ((gc > 0) == (ga > 0))
            a = c, ga = gc;
        else
            b = c;
    }
    return 0.5 * (a + b);
}

// The sigma bracket of the response at amplitude A: around the backbone
// 3 A^2/8, wide enough for the leading-order roots +- sqrt(F^2/A^2 - 4 mu^2)/2.
std::pair<double, double> bracket(double A) {
    const double half = 0.5 * kF / A + 1.0;
    return {3 * A * A / 8 - half, 3 * A * A / 8 + half};
}

// The minimizer over sigma of the series' F^2 - kF^2 at amplitude A (golden
// section; the function is a perturbed parabola in sigma).
double sigma_of_minimum(double A, int K) {
    auto [a, b] = bracket(A);
    const double r = (std::sqrt(5.0) - 1) / 2;
    double c = b - r * (b - a), d = a + r * (b - a), gc = series_excess(A, c, K), gd = series_excess(A, d, K);
    for (int k = 0; k < 80 && b - a > 1e-12; ++k) {
        if (gc < gd) {
            b = d, d = c, gd = gc;
            c = b - r * (b - a), gc = series_excess(A, c, K);
        } else {
            a = c, c = d, gc = gd;
            d = a + r * (b - a), gd = series_excess(A, d, K);
        }
    }
    return 0.5 * (a + b);
}

// The peak amplitude of the series' response curve at level kF: the largest
// A at which F^2 = kF^2 has a root in sigma (bisection on the minimum's sign).
double peak_amplitude(int K) {
    double lo = 0.5, hi = 2.0;
    for (int k = 0; k < 50; ++k) {
        const double A = 0.5 * (lo + hi);
        (series_excess(A, sigma_of_minimum(A, K), K) < 0 ? lo : hi) = A;
    }
    return lo;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: duffing_response_figure OUT.dat\n");
        return 2;
    }
    model = load_model(std::string(BRISTLEBOT_DERIVATIONS_DIR) + "/duffing_resonance.model");
    std::FILE* out = std::fopen(argv[1], "w");
    if (!out) return 2;
    std::fprintf(out, "# duffing_resonance.model at eps=%g, mu=%g, F=%g: A, branch (-1 below, +1 above the backbone),"
                      " Omega = 1 + eps sigma from the series K=0, the series K=%d, and the integrated orbits\n",
                 kEps, kMu, kF, kOrder);
    // Amplitudes from 6 % to 99.5 % of the series' own peak amplitude (the
    // classical one, F/(2 mu), is larger): at each, the two roots sigma of
    // the series K, bracketed by the minimum of F^2 over sigma, one on each
    // side (both branches, through the folds of the upper one); the classical
    // K = 0 root from its closed form as the secant's start; the integrated
    // root by the secant method from the series' root.
    const double a_peak = peak_amplitude(kOrder);
    std::fprintf(out, "# peak amplitude of the series K=%d: A = %.10f (classical: F/(2 mu) = %.10f)\n", kOrder, a_peak,
                 kF / (2 * kMu));
    for (int branch : {-1, +1})
        for (int step = 0; step < 40; ++step) {
            // One continuous curve: up the lower branch, down the upper one;
            // denser near the peak, where the branches meet.
            const int i = branch < 0 ? step : 39 - step;
            const double A = a_peak * (0.06 + 0.935 * std::sin(0.5 * M_PI * (i + 0.5) / 40.0));
            const double guess = 3 * A * A / 8 + branch * std::sqrt(kF * kF / (A * A) - 4 * kMu * kMu) / 2;
            try {
                const double s0 = secant([&](double s) { return series_excess(A, s, 0); }, guess);
                const double middle = sigma_of_minimum(A, kOrder);
                const auto [lo, hi] = bracket(A);
                const double sK = bisect([&](double s) { return series_excess(A, s, kOrder); },
                                         branch < 0 ? lo : middle, branch < 0 ? middle : hi);
                const double si = secant([&](double s) { return integrated_excess(A, s); }, sK);
                std::fprintf(out, "%.10f %d %.12f %.12f %.12f\n", A, branch, 1 + kEps * s0, 1 + kEps * sK,
                             1 + kEps * si);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "A=%g branch %d: %s\n", A, branch, e.what());
                return 1;
            }
        }
    std::fclose(out);
    return 0;
}
