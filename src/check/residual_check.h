// The independent self-check: the truncated series, written as Laurent
// polynomials in z = e^{i tau}, are substituted into the model equations
// as plain GiNaC expressions (no engine code involved) and expanded with
// GiNaC's own series(); every coefficient through order K must vanish.
#pragma once

#include "engine/derivation.h"

#include <string>
#include <vector>

namespace bristlebot {

struct ResidualReport {
    bool ok = true;
    // first nonzero (equation/output, order, harmonic) when !ok
    std::string failure;
    std::size_t checked_orders = 0;
};

// Checks the equations, and for each tuning that the tuned harmonics of
// its output vanish, through order derivation.order.
ResidualReport check_residual(const Derivation& d);

}  // namespace bristlebot
