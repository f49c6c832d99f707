// Benchmark (issue 4): what the series saves. In one run, at the default
// verify point (xi = 2, lambda = 1/2, omega = 2, c = 1/3, tan alpha = 3/4,
// eta = 0.1), the median time of one periodic orbit of the n-given system
// (shooting to residual < 1e-12, n the generated order-4 tuned ansatz)
// against the median time of one evaluation of the generated order-4
// series: the mean velocity sum_j eta^j <w_j>, one sample (theta, w) at a
// tau, and the 256 samples of a period that the orbit's sampled pass gives.
#include "bristlebot_order4.h"
#include "app/bristlebot/ode_systems.h"  // the hand-written systems; numerics/periodic_orbit.h

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace gen = bristlebot::generated::bristlebot_order4;
using Clock = std::chrono::steady_clock;

namespace {

volatile double sink = 0;

// Median seconds per call of f, from `repeats` batches of `batch` calls.
template <class F>
double median_seconds(F f, int repeats, int batch) {
    std::vector<double> t;
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = Clock::now();
        for (int i = 0; i < batch; ++i) f(i);
        t.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / batch);
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

}  // namespace

int main() {
    gen::Parameters p;
    p.xi = 2, p.lambda = 0.5, p.omega = 2, p.c = 1.0 / 3, p.tan_alpha = 0.75;
    const double eta = 0.1;
    const bristlebot::NormalizedParams np{p.xi, p.lambda, p.omega, std::atan(p.tan_alpha), p.c * eta * eta};
    const gen::Coefficients coefficients = gen::coefficients(p);
    const bristlebot::NGivenSystem system(np, [&](double tau) { return gen::n(coefficients, eta, tau); });

    bristlebot::PeriodicOrbit<2> orbit;
    const double t_orbit = median_seconds(
        [&](int) {
            orbit = bristlebot::find_periodic_orbit(system, {1.0, 0.0});
        },
        51, 1);
    const double t_mean =
        median_seconds([&](int i) { sink = sink + gen::mean_velocity_sum(p, eta + 1e-9 * (i & 7)); }, 51, 20000);
    const double t_sample = median_seconds(
        [&](int i) { sink = sink + gen::theta(coefficients, eta, 0.01 * i) + gen::w(coefficients, eta, 0.01 * i); }, 51,
        20000);
    const double t_period = median_seconds(
        [&](int) {
            gen::Coefficients c = gen::coefficients(p);
            double s = 0;
            for (int i = 0; i < 256; ++i)
                s += gen::theta(c, eta, 2 * M_PI * i / 256) + gen::w(c, eta, 2 * M_PI * i / 256);
            sink = sink + s;
        },
        51, 200);
    std::printf("periodic orbit (n-given, residual %.1e)        median %10.3f us\n", orbit.residual, t_orbit * 1e6);
    std::printf("series: mean velocity sum_j eta^j <w_j>, K = 4  median %10.4f us   orbit/series = %.3g\n",
                t_mean * 1e6, t_orbit / t_mean);
    std::printf("series: (theta, w) at one tau (coefficients reused) median %10.4f us   orbit/series = %.3g\n",
                t_sample * 1e6, t_orbit / t_sample);
    std::printf("series: coefficients + 256 samples of a period     median %10.3f us   orbit/series = %.3g\n",
                t_period * 1e6, t_orbit / t_period);
    return orbit.residual < 1e-12 ? 0 : 1;
}
