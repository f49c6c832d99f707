// verify_order_K: the order-K series of the bristle-bot against periodic
// orbits of the integrated equations at xi=2, lambda=1/2, tan_alpha=3/4,
// c=1/3 (omega=2), eta = 0.2, 0.1, 0.05, 0.025: n-given and forced orders,
// integration error, Floquet multipliers, and with "reversal" the reversal
// frequency. One doctest case per order (order_1 ... order_6), each with
// the reversal frequency. Every check prints PASS/FAIL with its numbers.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "support/checks.h"

#include "model/model_library.h"
#include "app/bristlebot/convergence.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

using namespace bristlebot;
using bristlebot::testing::check;

namespace {
std::string f(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

void run(const int K, const bool reversal) {
    // An explicit path: a bare name would pick up a file called "bristlebot" in the cwd.
    auto model = load_model(std::string(BRISTLEBOT_DERIVATIONS_DIR) + "/bristlebot.model");
    const ParameterPoint point = ParameterPoint::parse("xi=2,lambda=1/2,tan_alpha=3/4,c=1/3", *model);
    verify::ConvergenceOptions opt;
    opt.order = K;
    opt.etas = {0.2, 0.1, 0.05, 0.025};
    opt.reversal = reversal;
    const verify::ConvergenceReport r = verify::run_convergence(model, point, opt);
    std::cout << verify::format_tables(r) << "\n";

    const double need = K + 1 - 0.3;
    for (std::size_t i = 1; i < r.ngiven.size(); ++i) {
        const auto& x = r.ngiven[i];
        const std::string range =
            " (eta " + f(r.ngiven[i - 1].eta) + " -> " + f(x.eta) + ", K=" + std::to_string(K) + ")";
        check(x.order_theta >= need, "n-given max|theta - theta_K| observed order >= K+1-0.3" + range,
              "observed " + f(x.order_theta) + ", predicted " + std::to_string(K + 1) + " (parity: may be K+2)");
        check(x.order_w >= need, "n-given max|w - w_K| observed order >= K+1-0.3" + range,
              "observed " + f(x.order_w) + ", predicted " + std::to_string(K + 1) + " (parity: may be K+2)");
    }
    for (std::size_t i = 1; i < r.forced.size(); ++i) {
        const auto& x = r.forced[i];
        const std::string range =
            " (eta " + f(r.forced[i - 1].eta) + " -> " + f(x.eta) + ", K=" + std::to_string(K) + ")";
        check(x.order >= need, "forced |mean(w) - sum eta^j mean(w_j)| observed order >= K+1-0.3" + range,
              "observed " + f(x.order) + ", predicted " + f(r.forced_predicted));
    }
    for (const auto& x : r.ngiven) {
        check(x.floquet < 1, "n-given Floquet multipliers inside the unit circle, eta=" + f(x.eta),
              "max |mu| = " + f(x.floquet));
        check(x.residual < 1e-12, "n-given shooting residual, eta=" + f(x.eta), "residual " + f(x.residual));
    }
    for (const auto& x : r.forced) {
        check(x.floquet < 1, "forced Floquet multipliers inside the unit circle, eta=" + f(x.eta),
              "max |mu| = " + f(x.floquet));
        check(x.residual < 1e-12, "forced shooting residual, eta=" + f(x.eta), "residual " + f(x.residual));
    }
    const double small_ng = std::min(r.ngiven.back().err_theta, r.ngiven.back().err_w);
    check(r.ngiven_tolerance_check / 100 < 1e-2 * small_ng,
          "n-given integration error 100x below the smallest series error",
          "error estimate |tol - 100 tol|/100 = " + f(r.ngiven_tolerance_check / 100) + ", smallest error " +
              f(small_ng));
    check(r.forced_tolerance_check / 100 < 1e-2 * r.forced.back().err,
          "forced integration error 100x below the smallest series error",
          "error estimate |tol - 100 tol|/100 = " + f(r.forced_tolerance_check / 100) + ", smallest error " +
              f(r.forced.back().err));
    if (reversal) {
        for (std::size_t i = 1; i < r.reversal.size(); ++i) {
            const auto& x = r.reversal[i];
            check(x.order >= r.reversal_predicted - 0.3,
                  "reversal |omega_root - sum eta^p delta_p| observed order >= " + f(r.reversal_predicted) +
                      "-0.3 (eta " + f(r.reversal[i - 1].eta) + " -> " + f(x.eta) + ")",
                  "observed " + f(x.order));
        }
        for (const auto& x : r.reversal) {
            check(x.err < 0.1 * x.leading_correction || x.eta > 0.05,
                  "reversal error < 0.1 eta^2 delta_2 (for eta <= 0.05), eta=" + f(x.eta),
                  "error " + f(x.err) + ", eta^2 delta_2 " + f(x.leading_correction));
            check(x.floquet < 1, "reversal orbit Floquet multipliers inside the unit circle, eta=" + f(x.eta),
                  "max |mu| = " + f(x.floquet));
        }
    }
    check(r.ok(), "report has no failures", std::to_string(r.failures.size()) + " failure(s)");
}

}  // namespace

TEST_CASE("order_1") { run(1, true); }
TEST_CASE("order_2") { run(2, true); }
TEST_CASE("order_3") { run(3, true); }
TEST_CASE("order_4") { run(4, true); }
TEST_CASE("order_6") { run(6, true); }
