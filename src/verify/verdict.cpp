#include "verify/verdict.h"

#include "base/errors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace bristlebot::verify {

std::string short_number(double v, int precision) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    return buf;
}

void check_request(int order, const std::vector<double>& etas) {
    if (order < 0) throw UsageError("--order must be non-negative");
    if (etas.size() < 2) throw UsageError("verify needs at least two values of eta (--eta)");
    for (double e : etas)
        if (!(e > 0) || !std::isfinite(e))
            throw UsageError("every eta must be a positive number (got " + short_number(e) + ")");
    for (std::size_t i = 0; i + 1 < etas.size(); ++i)
        if (!(etas[i] > etas[i + 1])) throw UsageError("--eta values must be strictly decreasing");
}

double observed_order(double e0, double e1, double eta0, double eta1) {
    if (!(e0 > 0) || !(e1 > 0)) return std::numeric_limits<double>::quiet_NaN();
    return std::log(e0 / e1) / std::log(eta0 / eta1);
}

std::string eta_range(const std::string& small, double eta0, double eta1) {
    return small + " " + short_number(eta0) + " -> " + short_number(eta1);
}

void Verdict::judge_order(const std::string& what, double observed, double need, const std::string& range) {
    if (!(observed >= need))
        failures.push_back(what + ": observed order " + short_number(observed) + " < " + short_number(need) + " (" +
                           range + ")");
}

void Verdict::judge_slope(const std::string& what, double prev_err, double err, double observed, double need,
                          const std::string& range, double round_off) {
    if (prev_err <= round_off && err <= round_off) {
        exact.push_back(what + ": errors " + short_number(prev_err, 3) + ", " + short_number(err, 3) + " (" + range +
                        ") at round-off: exact at this tolerance");
        return;
    }
    judge_order(what, observed, need, range);
}

void Verdict::judge_floquet(const std::string& what, double spectral_radius) {
    max_floquet = std::max(max_floquet, spectral_radius);
    if (!(spectral_radius < 1.0))
        failures.push_back(what + ": max |Floquet multiplier| = " + short_number(spectral_radius, 6) + " >= 1");
}

std::string verdict_lines(const Verdict& v) {
    std::string s;
    for (const auto& e : v.exact) s += "exact      " + e + "\n";
    if (v.ok()) return s + "verify     passed\n";
    for (const auto& f : v.failures) s += "FAILED     " + f + "\n";
    return s;
}

void add_verdict(nlohmann::ordered_json& j, const Verdict& v) {
    j["max_floquet"] = v.max_floquet;
    j["ok"] = v.ok();
    if (!v.exact.empty()) j["exact_at_tolerance"] = v.exact;
    j["failures"] = v.failures;
}

ShootingOptions loosened(ShootingOptions s, double factor) {
    s.integration.abs_tol *= factor;
    s.integration.rel_tol *= factor;
    s.residual_tol *= factor;
    s.samples = std::max<std::size_t>(s.samples / 4, 8);
    return s;
}

}  // namespace bristlebot::verify
