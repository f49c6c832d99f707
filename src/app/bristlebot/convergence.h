// Convergence of the perturbation series against direct integration
// (`bristlebot verify`). At a fully numeric parameter point and order K:
//
//  1. n-given system: n(tau) = the tuned ansatz truncated at order K,
//     eps = c eta^2; the periodic orbit is compared sample by sample with
//     theta_K(tau) = sum_{j<=K} eta^j theta_j(tau) and w_K likewise.
//     The truncation error is O(eta^(K+1)); by the parity symmetry
//     (tau -> tau + pi, eta -> -eta) the eta^(K+1) term of a component can
//     vanish, and the observed slope is then K+2. Pass criterion:
//     observed >= K+1 - 0.3 (never "within 0.3 of K+1").
//  2. forced system: f = omega^2 r0 sin tau with r0 = sum_{j<=K} r_j eta^j
//     and eps = c eta^2; mean(w) against sum_{j<=K} eta^j mean(w_j).
//     mean(w) is even in eta, so the error is O(eta^(K+1)) for odd K and
//     O(eta^(K+2)) for even K. Pass criterion: observed >= K+1 - 0.3.
//  3. reversal: with xi = lambda omega^2 and the n-given system at fixed eta
//     (tuned n at the trial omega, truncated at order max(K, 4)), the omega
//     where mean(w) changes sign (bracketing + Brent) against
//     1 + eta^2 delta_2 (+ eta^4 delta_4 when the engine provides it).
//     Predicted O(eta^4) (O(eta^6) with delta_4); pass criterion:
//     observed >= predicted - 0.3 and error < 1e-2 |eta^2 delta_2|.
//
// Every orbit's Floquet multipliers must lie inside the unit circle.
// Numerical failures (n(tau) <= 0, no orbit, ...) propagate as NumericFailure.
#pragma once

#include "engine/derivation.h"
#include "numerics/periodic_orbit.h"
#include "verify/verdict.h"
#include "verify/verify_settings.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace bristlebot::verify {

struct ConvergenceOptions {
    int order = 2;
    std::vector<double> etas = {0.2, 0.1, 0.05, 0.025};
    bool ngiven = true, forced = true, reversal = true;
    double slack = 0.3;  // allowed shortfall of an observed order
    ShootingOptions shooting = verify_shooting();
    // Re-solve the smallest-eta orbit of each system at 100x looser
    // tolerances; the difference bounds the integration error.
    bool tolerance_check = true;
};

// NaN marks "no value" (e.g. the observed order of the first eta).
struct NGivenRow {
    double eta = 0;
    double err_theta = 0, err_w = 0;
    double order_theta = 0, order_w = 0;  // slope from the previous eta
    double floquet = 0;                   // max |Floquet multiplier|
    double residual = 0;
    double min_n = 0;  // min over the grid of n(tau)
};

struct ForcedRow {
    double eta = 0, r0 = 0;
    double mean_measured = 0, mean_series = 0, err = 0, order = 0;
    double floquet = 0, residual = 0;
};

struct ReversalRow {
    double eta = 0;
    double omega_numeric = 0, omega_series = 0, err = 0, order = 0;
    double leading_correction = 0;  // |eta^2 delta_2|
    double floquet = 0;             // at the root
    int evaluations = 0;            // orbits solved by the root finder
};

struct ConvergenceReport : Verdict {
    std::string point;  // "xi=2, lambda=1/2, ..."
    double xi = 0, lambda = 0, omega = 0, tan_alpha = 0, c = 0;
    int order = 0;
    std::vector<double> etas;
    double tolerance = 0;

    std::vector<NGivenRow> ngiven;
    double ngiven_predicted = 0;
    double ngiven_tolerance_check = 0;  // |orbit(tol) - orbit(100 tol)| at the smallest eta

    std::vector<ForcedRow> forced;
    double forced_predicted = 0;  // K+1 (odd K) or K+2 (even K)
    double forced_tolerance_check = 0;

    std::vector<ReversalRow> reversal;
    int reversal_order = 0;  // series order used for the tuned n
    double reversal_predicted = 0;
    std::vector<double> delta;  // delta_p values used
};

// The paper's parameter point (xi = 2, lambda = 1/2 so omega = 2, tan alpha =
// 3/4, c = 1/3): what verify and radius take for the bristle-bot model, which
// declares no example point (derive keeps it symbolic), when --at is omitted.
inline constexpr const char* kPaperPoint = "xi=2,lambda=1/2,tan_alpha=3/4,c=1/3";

// True for the paper's tuned bristle-bot (derivations/bristlebot.model), the
// model the hand-written systems are written for: verify runs them as an
// independent check beside the model file's own equations.
bool is_paper_model(const Model& model);

ConvergenceReport run_convergence(std::shared_ptr<const Model> model, const ParameterPoint& point,
                                  const ConvergenceOptions& options);

nlohmann::ordered_json to_json(const ConvergenceReport& report);
// Human-readable tables.
std::string format_tables(const ConvergenceReport& report);

}  // namespace bristlebot::verify
