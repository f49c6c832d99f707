// Benchmark of the resonant models (issue 22; not a test): wall time, the
// median of repeats, of derive() for van der Pol exact to K = 32 and 64,
// Mathieu a_1 exact to K = 40, and van der Pol in complex double to K = 200,
// against the targets (1 s, 30 s, 1 s, 2 s). The numeric run
// includes the exact run through order 3 that decides its solvability rows.
// Usage: bench_resonance [repeats]   (docs/benchmarks.md, "Resonance")
#include "engine/derivation.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace bristlebot;

namespace {

double median_seconds(const std::string& name, int K, RingKind ring, int repeats, double target) {
    auto model = std::make_shared<const Model>(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/" + name + ".model"));
    DerivationOptions o;
    o.order = K;
    o.ring = ring;
    o.reversal = false;
    const ParameterPoint pt = ParameterPoint::parse("", *model);
    std::vector<double> times;
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const Derivation d = derive(model, pt, o);
        times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(times.begin(), times.end());
    const double m = times[times.size() / 2];
    std::printf("%-12s %-15s K=%-4d median %8.3f s  (min %.3f, max %.3f, %d runs)  target < %g s: %s\n",
                name.c_str(), ring == RingKind::Double ? "complex double" : "exact", K, m, times.front(),
                times.back(), repeats, target, m < target ? "met" : "MISSED");
    std::fflush(stdout);
    return m;
}

}  // namespace

int main(int argc, char** argv) {
    const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
    median_seconds("van_der_pol", 32, RingKind::Automatic, repeats, 1);
    median_seconds("van_der_pol", 64, RingKind::Automatic, std::min(repeats, 3), 30);
    median_seconds("mathieu", 40, RingKind::Automatic, repeats, 1);
    median_seconds("van_der_pol", 200, RingKind::Double, repeats, 2);
    return 0;
}
