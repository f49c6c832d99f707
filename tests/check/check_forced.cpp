// The forced route (derivations/bristlebot_forced.model: f given, n
// unknown) through the same engine: its residual vanishes exactly, and at
// eps = 0 (c = 0) its mean-velocity series in r0 equals the tuned route's
// series composed with eta(r0), coefficient by coefficient, exactly.
// (With c != 0 the routes order eps differently, eps = c eta^2 vs c r0^2;
// that comparison needs the eps re-expansion of issue 7 and is not here.)
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "check_util.h"

#include "check/residual_check.h"

using namespace GiNaC;
using namespace check;

namespace {

void residual() {
    for (int K = 1; K <= 6; ++K) {
        const auto d = derive_forced(K, "xi=2,lambda=1/2,tan_alpha=3/4,c=1/3");
        const auto r = bristlebot::check_residual(d);
        verify(r.ok, "forced route: residual vanishes exactly through order " + std::to_string(K), r.failure);
    }
}

void routes_agree() {
    const int K = 6;
    const std::string at = "xi=2,lambda=1/2,tan_alpha=3/4,c=0";
    const auto forced = derive_forced(K, at);
    const auto tuned = derive_at(K, at, false);
    const symbol r0("r0");
    ex eta = 0;
    for (int j = 1; j <= K; ++j) eta += tuned.eta_of_r0[static_cast<std::size_t>(j)] * pow(r0, j);
    ex composed = 0;
    for (int j = 0; j <= K; ++j) composed += tuned.mean_velocity[static_cast<std::size_t>(j)] * pow(eta, j);
    composed = expand(composed);
    bool ok = true;
    std::string detail;
    for (int j = 0; j <= K; ++j) {
        const ex a = normal(composed.coeff(r0, j)), b = forced.mean_velocity[static_cast<std::size_t>(j)];
        if (!same(a, b)) {
            ok = false;
            detail += "order " + std::to_string(j) + ": tuned∘eta(r0) " + bristlebot::exact_string(a) + " vs forced " +
                      bristlebot::exact_string(b) + "; ";
        }
    }
    verify(ok,
           "at c = 0: forced mean-velocity series in r0 = tuned series composed with eta(r0), exactly through order 6",
           detail);
    verify(!forced.mean_velocity[2].is_zero(), "forced route: mean(w_2) != 0");
}

}  // namespace

TEST_CASE("residual") { residual(); }
TEST_CASE("routes_agree") { routes_agree(); }
