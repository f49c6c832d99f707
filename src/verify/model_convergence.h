// Verification of any model by direct integration of its own equations
// (`bristlebot verify --model FILE`). At a fully numeric point and order K,
// for each eta of a decreasing list:
//   - the model's equations, solved for the highest derivatives
//     (model_system.h) with given functions truncated at order K, are
//     integrated to their 2pi-periodic orbit by shooting (Newton on the
//     period map, variational equations, Floquet multipliers), starting
//     from the series at tau = 0;
//   - every unknown x is compared with x_K = sum_{j<=K} eta^j x_j: the
//     maximum over the orbit of |x - x_K|, and per harmonic k the size
//     |c_k - c_k,K| of the difference of the complex Fourier coefficients
//     (c_k = a_k - i b_k of the sampled orbit, a spectrally accurate DFT);
//   - the velocity mean (if the model declares one) against
//     sum_{j<=K} eta^j mean(velocity_j).
// Every error is O(eta^(K+1)), so the predicted order is K+1 (a parity can
// make the observed one higher); an order passes if observed >= K+1 - slack.
// An error below the round-off floor (the integration error estimate, from
// re-solving at 100x looser tolerance, or 1e-12 of the size of the
// unknown) cannot show an order: such pairs are reported, not judged.
// Every orbit's Floquet multipliers must lie inside the unit circle.
//
// A resonant model (unknown constants and normalizations, Model::constants)
// is shot with its constants as extra unknowns and its normalizations as
// extra conditions (numerics/resonant_orbit.h): the integrated constants
// (a frequency, a characteristic value, a detuning) are compared with their
// series, c_0 + ... + eta^(L-1) c_(L-1) with error O(eta^L) (L = K+1 when
// c_j is fixed at order j). For a linear eigenproblem (rates linear in the
// state, e.g. Mathieu), the monodromy matrix at the series' constants must
// have the multiplier 1 of the series' periodic solution: |det(M - I)|
// (= |2 - tr M| when det M = 1) is O(eta^(K+1)). Resonant orbits need not
// attract (autonomous: a multiplier 1; the middle branch of a forced
// response: unstable), so their multipliers are reported, not judged.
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

struct ModelConvergenceOptions {
    int order = 2;
    std::vector<double> etas = {0.2, 0.1, 0.05, 0.025};
    double slack = 0.3;
    ShootingOptions shooting = verify_shooting();
    bool tolerance_check = true;
};

// One measured error per eta and the order observed from the previous eta
// (NaN for the first, and where either error is below the floor).
struct ErrorSeries {
    std::string quantity;  // "theta max", "theta k=1", "mean(w)", "omega", "|det(M - I)|"
    std::vector<double> error, order;
    std::vector<bool> below_floor;
    double predicted = 0;  // its predicted order; 0: the report's (K+1)
};

struct OrbitRow {
    double eta = 0, floquet = 0, residual = 0;
    int newton_iterations = 0;
};

struct ModelConvergenceReport : Verdict {
    std::string model, point, small;
    int order = 0;
    double predicted = 0, tolerance = 0, slack = 0.3;
    std::vector<double> etas;
    std::vector<std::string> state, solved_for;
    std::size_t program_size = 0;
    std::vector<std::string> constants;  // a resonant model's unknown constants
    // Every unknown (max, harmonics), the mean velocity, each constant, and
    // for a linear eigenproblem |det(M - I)| at the series' constants.
    std::vector<ErrorSeries> errors;
    std::vector<OrbitRow> orbits;
    std::vector<double> mean_measured, mean_series;  // the velocity mean, if declared
    double tolerance_check = 0;                      // max |orbit(tol) - orbit(100 tol)| at the smallest eta
    double floor = 0;                                // errors below it are not judged
};

// The series verify compares with: derive() to `order` at a numeric point,
// reversal off, in the exact ring, or in CLN floats of 40 digits for a
// constant the exact rings cannot hold (sqrt(2) at a rational point), which
// the comparison, done in doubles, cannot tell from the exact one.
Derivation derivation_at_point(std::shared_ptr<const Model> model, const ParameterPoint& point, int order);

ModelConvergenceReport run_model_convergence(std::shared_ptr<const Model> model, const ParameterPoint& point,
                                             const ModelConvergenceOptions& options);

nlohmann::ordered_json to_json(const ModelConvergenceReport& report);
std::string format_tables(const ModelConvergenceReport& report);

// "NAME=VALUE, ..." of a point in the model's declaration order (parameters,
// then angles; an entry the model does not declare, such as a derived
// omega, stays where the point has it relative to the others), as the derive
// summary lists them; "" for an empty point.
std::string point_in_declaration_order(const ParameterPoint& point, const Model& model);

}  // namespace bristlebot::verify
