// The exact periodic orbit of the n-given system with n = 1 + eta sin(tau)
// against the paper's asymptotic series: theta - (theta0 + eta theta1) and
// w - eta w1 must be O(eta^2) (eq. coeffone), and mean(w)/eta^2 -> w* (eq. meanv),
// mean(theta) - 1 -> eta^2 c/t (the constant of eq. twoord), at eps = c eta^2.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "support/checks.h"

#include <cmath>
#include <vector>

#include "app/bristlebot/ode_systems.h"  // the hand-written systems; numerics/periodic_orbit.h
#include "paper_formulas.h"

using namespace bristlebot;
using namespace bristlebot::testing;

TEST_CASE("series_ngiven") {
    const double xi = 2.0, lambda = 0.5, t = 0.75;
    const std::vector<double> etas = {0.1, 0.05, 0.025, 0.0125};
    const auto f1 = paper::first_order(xi, lambda);
    const double wstar = paper::w_star(xi, lambda);

    for (const double cc : {0.3, 0.0}) {
        const std::string tag = " (c=" + num(cc) + ", t=0.75, xi=2, lambda=0.5)";
        std::vector<double> err_theta, err_w, err_mean, err_theta_mean;
        for (const double eta : etas) {
            const NormalizedParams p{xi, lambda, 1.0, std::atan(t), cc * eta * eta};
            const NGivenSystem sys(p, [eta](double tau) { return 1.0 + eta * std::sin(tau); });
            const auto o = find_periodic_orbit(sys, {1.0, 0.0});
            less(o.residual, 1e-12, "shooting residual, eta=" + num(eta) + tag);
            double et = 0, ew = 0;
            for (std::size_t k = 0; k < o.samples.size(); ++k) {
                const double cs = std::cos(o.t[k]), sn = std::sin(o.t[k]);
                et = std::max(et, std::abs(o.samples[k][0] - (1.0 + eta * (f1.theta_c * cs + f1.theta_s * sn))));
                ew = std::max(ew, std::abs(o.samples[k][1] - eta * (f1.w_c * cs + f1.w_s * sn)));
            }
            err_theta.push_back(et);
            err_w.push_back(ew);
            err_mean.push_back(std::abs(o.mean[1] / (eta * eta) - wstar));
            err_theta_mean.push_back(std::abs((o.mean[0] - 1.0) / (eta * eta) - cc / t));
            std::printf(
                "  eta=%-7g max|theta-series|=%.3e max|w-series|=%.3e mean(w)/eta^2=%.10f (w*=%.10f) "
                "(mean(theta)-1)/eta^2=%.8f (c/t=%.4f) newton=%d\n",
                eta, et, ew, o.mean[1] / (eta * eta), wstar, (o.mean[0] - 1.0) / (eta * eta), cc / t,
                o.newton_iterations);
        }
        for (std::size_t i = 0; i + 1 < etas.size(); ++i) {
            const std::string range = ", eta " + num(etas[i]) + "->" + num(etas[i + 1]) + tag;
            within(std::log2(err_theta[i] / err_theta[i + 1]), 1.7, 2.3,
                   "order of theta - (theta0 + eta theta1)" + range);
            within(std::log2(err_w[i] / err_w[i + 1]), 1.7, 2.3, "order of w - eta w1" + range);
            check(std::log2(err_mean[i] / err_mean[i + 1]) >= 0.8, "mean(w)/eta^2 - w* is O(eta) or better" + range,
                  "observed order=" + num(std::log2(err_mean[i] / err_mean[i + 1])));
            if (cc != 0.0)
                check(std::log2(err_theta_mean[i] / err_theta_mean[i + 1]) >= 0.8,
                      "(mean(theta)-1)/eta^2 - c/t is O(eta) or better" + range,
                      "observed order=" + num(std::log2(err_theta_mean[i] / err_theta_mean[i + 1])));
        }
        if (cc == 0.0) {
            // At eps = 0: theta = n - (xi/lambda)(-wdot), so mean(theta) = mean(n) = 1 exactly.
            double worst = 0;
            for (std::size_t i = 0; i < etas.size(); ++i)
                worst = std::max(worst, err_theta_mean[i] * etas[i] * etas[i]);
            less(worst, 1e-12, "eps=0: mean(theta) = mean(n) = 1 (exact identity)" + tag);
        }
        less(err_mean.back(), 0.1 * std::abs(wstar) * etas.back() / 0.0125,
             "mean(w)/eta^2 within 10% of w* at eta=0.0125" + tag);
        less(err_theta.back() / (etas.back() * etas.back()), 2.0,
             "theta error constant err/eta^2 bounded at eta=0.0125" + tag);
    }
}
