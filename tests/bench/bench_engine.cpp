// Benchmark of the perturbation engine (not a test): wall time (median of
// repeats) and peak resident memory of the derivation, fully symbolic and
// at a rational point, and the size of the expressions it produces.
// Usage: bench_engine [max_symbolic_order] [max_rational_order]
#include "engine/derivation.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace bristlebot;

namespace {

double peak_mib() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
}

std::size_t terms(const GiNaC::ex& e) {
    const GiNaC::ex n = GiNaC::numer_denom(e).op(0);
    return GiNaC::is_a<GiNaC::add>(n) ? n.nops() : 1;
}

void run(const std::shared_ptr<const Model>& model, const char* label, const std::string& at, int K, int repeats,
         bool reversal) {
    DerivationOptions o;
    o.order = K;
    o.reversal = reversal;
    const ParameterPoint pt = ParameterPoint::parse(at, *model);
    std::vector<double> times;
    std::size_t size = 0;
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const Derivation d = derive(model, pt, o);
        times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        size = terms(d.mean_velocity.back());
    }
    std::sort(times.begin(), times.end());
    std::printf(
        "%-10s K=%-3d reversal=%d  median %9.4f s (%d runs)  peak RSS %8.1f MiB  numerator terms of mean(w_K): %zu\n",
        label, K, reversal ? 1 : 0, times[times.size() / 2], repeats, peak_mib(), size);
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    const int max_symbolic = argc > 1 ? std::atoi(argv[1]) : 6;
    const int max_rational = argc > 2 ? std::atoi(argv[2]) : 32;
    auto model = std::make_shared<const Model>(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot.model"));
    for (int K : {2, 4, 6, 8})
        if (K <= max_symbolic) run(model, "symbolic", "", K, K <= 4 ? 3 : 1, false);
    run(model, "symbolic", "", 4, 1, true);
    for (int K : {8, 16, 32})
        if (K <= max_rational) run(model, "rational", "xi=2,lambda=1/2,tan_alpha=3/4,c=1/3", K, K <= 16 ? 3 : 1, false);
    // The two routes side by side (issue 7): at a rational point, and with
    // omega left symbolic (xi = lambda omega^2) so that omega_inv is derived.
    auto forced =
        std::make_shared<const Model>(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot_forced.model"));
    for (const auto& [label, m] : {std::pair{"tuned", model}, std::pair{"forced", forced}}) {
        run(m, label, "xi=2,lambda=1/2,tan_alpha=3/4,c=1/3", 8, 5, false);
        run(m, label, "lambda=1/2,tan_alpha=3/4,c=1/3", 8, 5, true);
    }
    return 0;
}
