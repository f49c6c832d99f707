// What every verifier by direct integration shares (model_convergence.h for
// any model file, app/bristlebot/convergence.h for the paper's hand-written
// systems): the observed order between two etas, the pass rule and its
// messages, the Floquet check, the verdict lines of the tables and of the
// JSON, and the helpers around the shooting solver.
#pragma once

#include "numerics/numeric_failure.h"
#include "numerics/periodic_orbit.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace bristlebot::verify {

// UsageError unless order >= 0 and etas has at least two positive, finite,
// strictly decreasing values.
void check_request(int order, const std::vector<double>& etas);

// "%.*g": numbers in messages and tables.
std::string short_number(double v, int precision = 4);

// log(e0/e1) / log(eta0/eta1); NaN unless both errors are positive.
double observed_order(double e0, double e1, double eta0, double eta1);

// "eta 0.2 -> 0.1": the pair of small-parameter values of a slope.
std::string eta_range(const std::string& small, double eta0, double eta1);

// The verdict of a verification: every failed check as one line, the
// slopes that could not be judged (errors at round-off), and the largest
// Floquet multiplier seen. A report passes if nothing failed.
struct Verdict {
    double max_floquet = 0;
    std::vector<std::string> failures;  // empty <=> ok
    std::vector<std::string> exact;     // slopes not judged: errors at round-off
    bool ok() const { return failures.empty(); }

    // The pass rule: an observed order passes if it is >= need (the
    // predicted order less the slack); NaN fails.
    void judge_order(const std::string& what, double observed, double need, const std::string& range);
    // As judge_order, except that when both errors are at most round_off
    // the slope measures noise: it is recorded as exact at this tolerance.
    void judge_slope(const std::string& what, double prev_err, double err, double observed, double need,
                     const std::string& range, double round_off);
    // Every orbit's Floquet multipliers must lie inside the unit circle.
    void judge_floquet(const std::string& what, double spectral_radius);
};

// The closing lines of the tables: "exact ..." for each unjudged slope, then
// "verify     passed" or one "FAILED     ..." line per failure.
std::string verdict_lines(const Verdict& v);
// The closing keys of the JSON: max_floquet, ok, exact_at_tolerance (if
// any), failures.
void add_verdict(nlohmann::ordered_json& j, const Verdict& v);

// The shooting options at `factor` times looser tolerances on a 4x coarser
// grid (the sampled pass stops at every grid point, which would otherwise
// cap the step and hide the tolerance): the integration-error estimate.
ShootingOptions loosened(ShootingOptions s, double factor);

// Runs f; a NumericFailure gets the verification context prefixed.
template <class F>
auto in_context(const std::string& where, F f) -> decltype(f()) {
    try {
        return f();
    } catch (const NumericFailure& e) {
        throw NumericFailure(where + ": " + e.what());
    }
}

}  // namespace bristlebot::verify
