// Benchmark: wall time of one periodic orbit (shooting + 256-point sampled pass)
// to residual < 1e-12 at default tolerances (abs = rel = 1e-13), median over
// repeats, for the n-given, forced and dimensional systems. Exits nonzero if a
// median exceeds the 20 ms goal or a residual misses 1e-12.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "app/bristlebot/ode_systems.h"  // the hand-written systems; numerics/periodic_orbit.h

using namespace bristlebot;

namespace {

template <class System>
bool bench(const char* name, const System& sys, const typename System::State& guess, int repeats) {
    std::vector<double> ms;
    PeriodicOrbit<System::dim> o;
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        o = find_periodic_orbit(sys, guess);
        const auto t1 = std::chrono::steady_clock::now();
        ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    const double median = ms[ms.size() / 2];
    std::printf(
        "%-12s median %.3f ms (min %.3f, max %.3f, %d runs)  residual %.2e  newton %d  steps %zu  |mu|max %.4f\n", name,
        median, ms.front(), ms.back(), repeats, o.residual, o.newton_iterations, o.accepted_steps, o.spectral_radius());
    std::printf("             Floquet multipliers:");
    for (int i = 0; i < o.floquet_multipliers.size(); ++i)
        std::printf(" %.6f%+.6fi", o.floquet_multipliers(i).real(), o.floquet_multipliers(i).imag());
    std::printf("\n");
    return median < 20.0 && o.residual < 1e-12;
}

}  // namespace

int main() {
    const int repeats = 101;
    const double eta = 0.1;
    const NormalizedParams p{2.0, 0.5, 1.0, std::atan(0.75), 0.3 * eta * eta};
    bool ok = true;
    ok &= bench("n-given", NGivenSystem(p, [eta](double t) { return 1.0 + eta * std::sin(t); }), {1.0, 0.0}, repeats);
    ok &= bench("forced", ForcedSystem(p, 0.1), forced_rest_state(p), repeats);
    PhysicalParams pp;
    pp.mu = 3.5;
    pp.Omega = 70.0;
    pp.m_e_e = 2e-6;
    const DimensionalSystem d(pp);
    ok &= bench("dimensional", d, d.rest_state(), repeats);
    std::printf("%s\n", ok ? "OK: all medians < 20 ms with residual < 1e-12" : "FAILED: goal missed");
    return ok ? 0 : 1;
}
