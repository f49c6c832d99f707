// LaTeX form of a Derivation: a standalone article (amsmath, amssymb,
// mathtools, geometry) with the model equations, the ansatz, and for every
// order the coefficients of the series named as in Cicconofri & DeSimone
// (theta_1^c, w_2^s, n_2^c, w^*, Theta_2, rho_omega, phi_omega, ...).
// Recurring polynomial factors (denominators and radicands) are named
// D_1, D_2, ... once, in a table; long sums are broken over lines.
#pragma once

#include "engine/derivation.h"

#include <string>
#include <vector>

namespace bristlebot {

// A discrepancy between the paper and the engine. `what` and `note` are
// text (LaTeX specials are escaped outside $...$); `printed_latex` and
// `engine_latex` are LaTeX math (no surrounding $).
struct Erratum {
    std::string what, printed_latex, engine_latex, note;
};

std::string latex_document(const Derivation& d, const std::vector<Erratum>& errata = {});

}  // namespace bristlebot
