// What the two verifiers (the hand-written systems, convergence.h, and any
// model file, model_convergence.h) share: the shooting tolerances, which
// must be far below the series errors they measure, and the JSON form of a
// value that may be missing (NaN, e.g. the order observed at the first eta).
#pragma once

#include "numerics/periodic_orbit.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace bristlebot::verify {

inline ShootingOptions verify_shooting() {
    ShootingOptions s;
    s.integration.abs_tol = 1e-14;
    s.integration.rel_tol = 1e-14;
    s.residual_tol = 1e-13;
    return s;
}

// NaN -> null.
inline nlohmann::ordered_json json_number(double v) {
    if (std::isnan(v)) return nullptr;
    return v;
}

}  // namespace bristlebot::verify
