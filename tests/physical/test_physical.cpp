// Physical robots (src/physical): the SI <-> normalized map, the series' mean
// speed against direct integration of the dimensional model, and the
// reversal frequency against the simulated sign change of vbar.
//
// "Small amplitude": a robot is embedded in the one-parameter family that
// keeps the engine's (xi, lambda, omega, alpha, c = eps/r0^2) fixed and scales
// r0 -> s r0, eps -> s^2 eps (denormalize() gives k, mu, Omega, m_e e for each
// s). Along it, the mean-speed error of the series through r0^K is predicted
// O(s^(K+2)) (mean(w) is even in r0) and the reversal error O(s^4) with
// delta_2, O(s^6) with delta_4. Each case prints what it verifies.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "support/checks.h"

#include "app/bristlebot/physical_map.h"
#include "app/bristlebot/physical_series.h"
#include "app/bristlebot/robot_file.h"
#include "app/bristlebot/sweep.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace bristlebot;
using namespace bristlebot::physical;

namespace {

using bristlebot::testing::check;

std::string num(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

Robot load(const std::string& name) { return read_robot_file(std::string(ROBOTS_DIR) + "/" + name + ".json"); }
std::shared_ptr<const Model> forced_model() {
    return std::make_shared<const Model>(Model::from_file(std::string(DERIVATIONS_DIR) + "/bristlebot_forced.model"));
}

// The member of the robot's family with amplitude scale s, driven at omega (normalized).
struct Scaled {
    Robot robot;
    double Omega;
};
Scaled scaled(const Robot& r, double omega, double s) {
    NormalizedParams n = normalize(robot_at(r, unit_omega_frequency(r) * omega));
    n.eps *= s * s;
    const PhysicalParams p = denormalize(n, robot_r0(r) * s, r.M, r.L, r.g);
    Robot out = r;
    out.k = p.k;
    out.mu = p.mu;
    out.e = p.m_e_e / r.m_e;
    return {out, p.Omega};
}

void mapping() {
    std::printf("physical -> normalized -> physical reproduces every parameter to 1e-14 relative\n");
    for (const char* name : {"toothbrush", "lab_robot"}) {
        const Robot r = load(name);
        double worst = 0;
        for (double f : {3.0, 9.1, 40.0, 70.5, 250.0}) {
            const PhysicalParams p = robot_at(r, 2 * M_PI * f);
            const NormalizedParams n = normalize(p);
            const PhysicalParams b = denormalize(n, forcing_r0(p), p.M, p.L, p.g);
            for (auto [x, y] : {std::pair{b.M, p.M},
                                {b.L, p.L},
                                {b.g, p.g},
                                {b.alpha, p.alpha},
                                {b.k, p.k},
                                {b.mu, p.mu},
                                {b.Omega, p.Omega},
                                {b.m_e_e, p.m_e_e}})
                worst = std::max(worst, rel(x, y));
            worst = std::max(worst, rel(n.xi, n.lambda * n.omega * n.omega));  // xi = lambda omega^2 identically
        }
        check(worst <= 1e-14, std::string(name) + ": max relative round-trip error " + num(worst) + " <= 1e-14");
        const double c = std::cos(r.alpha);
        check(rel(robot_r0(r), r.m_e * r.e * r.k / (r.M * r.M * r.g * r.L * r.L * c * c)) < 1e-15 &&
                  rel(robot_eps(r), normalize(robot_at(r, 100.0)).eps) < 1e-15 &&
                  rel(robot_r0(r), forcing_r0(robot_at(r, 100.0))) < 1e-14,
              std::string(name) + ": eps and r0 do not depend on Omega and match normalize()/forcing_r0()");
        check(std::abs(normalize(robot_at(r, unit_omega_frequency(r))).omega - 1) < 1e-15,
              std::string(name) + ": Omega = sqrt(k/M)/(L cos a) is omega = 1");
    }
}

// Observed order between consecutive amplitude scales (halving).
double slope(double e1, double e2, double s1, double s2) { return std::log(e1 / e2) / std::log(s1 / s2); }

void speed(const std::string& name) {
    std::printf("%s: series vbar through r0^K vs integrated dimensional model, both sides of the reversal\n",
                name.c_str());
    const Robot base = load(name);
    const auto model = forced_model();
    const std::vector<double> scales = {0.5, 0.25, 0.125};
    for (double omega : {0.7, 1.4}) {
        std::vector<std::vector<double>> err(3);  // K = 2, 4, 6
        std::vector<double> next_term(3);
        for (double s : scales) {
            const Scaled sc = scaled(base, omega, s);
            const SeriesAtPoint ser = series_at(model, sc.robot, sc.Omega, 8);
            const double v = simulate(sc.robot, sc.Omega).vbar;
            for (int i = 0; i < 3; ++i) {
                const int K = 2 * i + 2;
                err[i].push_back(std::abs(v - ser.vbar(K)) / ser.velocity_scale);
                next_term[i] = std::abs(ser.vbar(K + 2) - ser.vbar(K)) / ser.velocity_scale;
            }
            if (s == scales.front())
                std::printf(
                    "    omega=%.2f s=%.3g: f=%.5g Hz, vbar_sim=%.6e m/s, series %.6e / %.6e / %.6e (K=2/4/6)\n", omega,
                    s, sc.Omega / (2 * M_PI), v, ser.vbar(2), ser.vbar(4), ser.vbar(6));
        }
        for (int i = 0; i < 3; ++i) {
            const int K = 2 * i + 2;
            std::string orders;
            double lo = 1e9;
            std::size_t used = 0;
            for (std::size_t j = 1; j < scales.size(); ++j) {
                // Below ~1e-14 in w the integration error (tol 1e-13) dominates: no order to observe.
                if (err[i][j] < 1e-14) continue;
                ++used;
                const double p = slope(err[i][j - 1], err[i][j], scales[j - 1], scales[j]);
                orders += (j > 1 ? ", " : "") + num(p);
                lo = std::min(lo, p);
            }
            if (used == 0) {
                std::printf("    omega=%.2f, K=%d: error %.3g at the integration floor, no order observed\n", omega, K,
                            err[i].back());
                continue;
            }
            check(lo >= K + 2 - 0.3, "omega=" + num(omega) + ", K=" + std::to_string(K) + ": error in w " +
                                         num(err[i].back()) + " at s=1/8, observed orders " + orders +
                                         " >= " + std::to_string(K + 2) + " - 0.3");
            // At the smallest amplitude the error is the first omitted term, within a factor 2.
            if (err[i].back() >= 1e-14)
                check(err[i].back() <= 2 * next_term[i],
                      "omega=" + num(omega) + ", K=" + std::to_string(K) +
                          ": |vbar_sim - vbar_K| <= 2 |vbar_(K+2) - vbar_K| at s=1/8 (" + num(err[i].back()) +
                          " <= 2*" + num(next_term[i]) + ")");
        }
    }
}

void physical_robot_agreement() {
    std::printf(
        "toothbrush robot as specified (r0 = 0.154, eps = 0.0019): series vs simulation at 40, 60, 80, 100 Hz\n");
    const Robot r = load("toothbrush");
    const auto model = forced_model();
    // The side of the reversal from the series' own Omega_inv, not a number
    // copied from a run.
    const double f_inv = predict_reversal(model, r).Omega_4 / (2 * M_PI);
    check(f_inv > 60 && f_inv < 80, "the series' reversal " + num(f_inv) + " Hz lies between the sampled 60 and 80 Hz");
    for (double f : {40.0, 60.0, 80.0, 100.0}) {
        const double W = 2 * M_PI * f;
        const SeriesAtPoint ser = series_at(model, r, W, 6);
        const double v = simulate(r, W).vbar;
        const double e4 = std::abs(v - ser.vbar(4)), bound = 2 * std::abs(ser.vbar(6) - ser.vbar(4));
        check(e4 <= bound && (v > 0) == (f < f_inv),
              "f=" + num(f) + " Hz: vbar_sim=" + num(v) + " m/s, |vbar_sim - vbar_4| = " + num(e4) +
                  " <= 2 |vbar_6 - vbar_4| = " + num(bound) + ", sign as predicted by the side of the reversal");
    }
}

void reversal(const std::string& name) {
    std::printf(
        "%s: simulated sign change of vbar (TOMS 748) vs Omega_inv = Omega_0 (1 + r0^2 delta_2 + r0^4 delta_4)\n",
        name.c_str());
    const Robot base = load(name);
    const ReversalPrediction pr = predict_reversal(forced_model(), base);  // delta_p are the same along the family
    const double d2 = pr.delta2, t = std::tan(base.alpha);
    check(rel(pr.r0 * pr.r0 * d2, pr.eps * (2 * t * t - 1) / (2 * t)) < 1e-12,
          "r0^2 delta_2 = eps (2 tan^2 a - 1)/(2 tan a) (amplitude-independent): " + num(pr.r0 * pr.r0 * d2));
    const std::vector<double> scales = {1.0, 0.5, 0.25};
    std::vector<double> e2, e4;
    for (double s : scales) {
        const Robot r = scaled(base, 1.0, s).robot;
        const double W0 = unit_omega_frequency(r), q = pr.r0 * s;
        const double w2 = 1 + q * q * pr.delta2, w4 = w2 + std::pow(q, 4) * pr.delta4;
        const double root = simulated_reversal(r, W0 * (w4 - 0.05), W0 * (w4 + 0.05)) / W0;
        e2.push_back(std::abs(root - w2));
        e4.push_back(std::abs(root - w4));
        std::printf(
            "    s=%.3g: omega root %.12f, 1+r0^2 d2 %.12f, +r0^4 d4 %.12f (Omega_inv %.8g Hz simulated, %.8g Hz "
            "series)\n",
            s, root, w2, w4, root * W0 / (2 * M_PI), w4 * W0 / (2 * M_PI));
        if (s == 1.0)
            check(e4.back() <= std::abs(std::pow(q, 4) * pr.delta4) + std::abs(q * q * pr.delta2) * 0.1,
                  "s=1: |omega_sim - omega_4| = " + num(e4.back()) + " <= |r0^4 delta_4| + 0.1 |r0^2 delta_2|");
    }
    const double p2 = slope(e2[1], e2[2], 0.5, 0.25), p4 = slope(e4[1], e4[2], 0.5, 0.25);
    check(p2 >= 4 - 0.3,
          "error with delta_2 alone: " + num(e2[2]) + " at s=1/4, observed order " + num(p2) + " >= 4 - 0.3");
    check(p4 >= 6 - 0.3,
          "error with delta_2, delta_4: " + num(e4[2]) + " at s=1/4, observed order " + num(p4) + " >= 6 - 0.3");
    check(e4[2] < 0.01 * std::abs(pr.r0 * pr.r0 / 16 * pr.delta2),
          "at s=1/4 the error is < 1% of the correction r0^2 delta_2");
}

}  // namespace

TEST_CASE("mapping") { mapping(); }
TEST_CASE("speed_toothbrush") {
    speed("toothbrush");
    physical_robot_agreement();
}
TEST_CASE("speed_lab") { speed("lab_robot"); }
TEST_CASE("reversal_toothbrush") { reversal("toothbrush"); }
TEST_CASE("reversal_lab") { reversal("lab_robot"); }
