#include "app/request_cost.h"

#include "base/errors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bristlebot::app {

double estimated_derive_seconds(const DerivationOptions& o, bool numeric_point) {
    const double K = o.order;
    RingKind ring = o.ring;
    if (ring == RingKind::Automatic) ring = numeric_point ? RingKind::Exact : RingKind::Symbolic;
    double t = 0;
    switch (ring) {
        case RingKind::Double:  // 0.8-1.07 s user at K = 200 (issue 25, load 4-6; 0.63 s idle), ~ K^3.4
            t = 0.85 * std::pow(K / 200, 3.4);
            break;
        case RingKind::Float:  // 8 s at K = 100 with 50 digits, ~ K^3.4, about linear in the digits
            t = 8.0 * std::pow(K / 100, 3.4) * std::max(1.0, o.digits / 50.0);
            break;
        case RingKind::Exact:  // 0.4 s at K = 32, ~ K^4 below and ~ K^7 above (5.5 s at K = 48; issue 25,
                               // session 9: the heights of the values grow ~ j^2 bits)
            t = 0.4 * std::pow(K / 32, K <= 32 ? 4.0 : 7.0);
            break;
        case RingKind::Symbolic:
        case RingKind::Automatic:  // all parameters free: 0.73-0.80 s at K = 6, 18-27 s at K = 8 (issue 25), x6 per order
            // (session 9, user time, --no-reversal: 0.43 s at K = 6, 2.5 s at K = 7, 16 s at K = 8; with the
            // reversal and the JSON ~1 s at K = 6: the estimate stays an upper figure)
            t = 0.8 * std::pow(6.0, K - 6);
            break;
    }
    // The reversal at a numeric point: one means-only derivation in truncated
    // Taylor series (docs/benchmarks.md): 1.0 s at K = 32, 6 s at K = 40, 36 s at
    // K = 48 (issue 25, session 9, user time of the Taylor run), ~ K^5.5 below
    // K = 32 and ~ K^9 above (~500 s at K = 64, extrapolated).
    if (o.reversal && ring == RingKind::Exact) t += 1.0 * std::pow(K / 32, K <= 32 ? 5.5 : 9.0);
    return t;
}

double estimated_derive_seconds(const Model& model, DerivationOptions options, bool numeric_point) {
    options.reversal = options.reversal && model.reversal() && model.velocity();
    return estimated_derive_seconds(options, numeric_point);
}

double estimated_check_seconds(int order, bool numeric_point) {
    const double K = order;
    // The series substituted into the full equations and expanded, order by
    // order. Symbolic: 0.21 s at K = 2, 8.8 s at K = 3, over 600 s at K = 4
    // (audit 2026-12-18): x60 per order. At a rational point: 0.67 s at K = 12.
    if (!numeric_point) return 8.8 * std::pow(60.0, K - 3);
    return 0.67 * std::pow(K / 12, 4.0);
}

double estimated_verify_seconds(int order, bool choose_ladder, bool paper_systems) {
    const double K = order;
    DerivationOptions o;
    o.order = order + (choose_ladder ? 3 : 0);
    o.ring = RingKind::Exact;
    o.reversal = false;
    double t = 2 * estimated_derive_seconds(o, true);
    // The integrations, measured on this machine (2026-12-18): a model file's
    // own equations 0.66 s at K = 12 (duffing); the paper's hand-written
    // systems with the reversal's root search 7.5 s at K = 8 and 243 s at
    // K = 16, ~ K^5.
    t += 0.7 * std::pow(K / 12, 5.0);
    if (paper_systems) t += 7.5 * std::pow(K / 8, 5.0);
    return t;
}

void check_cost(const std::string& request, double seconds, bool yes, const Surface& surface) {
    if (yes || !(seconds > kCostLimitSeconds)) return;
    char estimate[64];
    if (seconds < 3600)
        std::snprintf(estimate, sizeof estimate, "%.0f minutes", std::ceil(seconds / 60));
    else if (seconds < 86400 * 3)
        std::snprintf(estimate, sizeof estimate, "%.0f hours", std::ceil(seconds / 3600));
    else
        std::snprintf(estimate, sizeof estimate, "more than %.0f days", std::floor(std::min(seconds, 1e12) / 86400));
    throw UsageError(request + " is estimated to take " + estimate + " (limit " +
                     std::to_string(int(kCostLimitSeconds)) + " s without " + surface.yes + "; " +
                     surface.supply + " " + surface.yes + " to run it anyway)");
}

}  // namespace bristlebot::app
