// LaTeX form of a Derivation: a standalone article (amsmath, amssymb,
// mathtools, geometry) with the model equations, the ansatz, and for every
// order the coefficients of the series named after the model's functions
// (theta_1^c, w_2^s, n_2^c, ...). Names that belong to an application (the
// bristle-bot paper's w^*, Theta_2, rho_omega, ...) and its errata come in
// through LatexAnnotations (src/app/).
// Recurring polynomial factors (denominators and radicands) are named
// D_1, D_2, ... once, in a table; long sums are broken over lines.
#pragma once

#include "engine/derivation.h"

#include <map>
#include <string>
#include <vector>

namespace bristlebot {

// A discrepancy between the paper and the engine. `what` and `note` are
// text (LaTeX specials are escaped outside $...$); `printed_latex` and
// `engine_latex` are LaTeX math (no surrounding $).
struct Erratum {
    std::string what, printed_latex, engine_latex, note;
};

// How an application names the derived quantities. The defaults are the
// generic names; every string is LaTeX (math where it is a symbol).
struct LatexNotation {
    // Order j -> name of the mean-velocity coefficient <v_j> (e.g. "w^{*}"),
    // and the phrase shown after it (e.g. "the paper's $w^{*}$").
    std::map<int, std::string> mean_velocity_names, mean_velocity_remarks;
    // The 2x2 tuning matrices (response to the tuned ansatz): symbol and a
    // remark ending their description (e.g. " (the paper's $\\Theta_2$)").
    std::string tuning_matrix = "R", tuning_remark;
    // First-harmonic forcing = scale * rho sin(tau - phi): subscript of rho and phi.
    std::string forcing_subscript = "1";
    // Text after the parameter list's lead-in (e.g. how eps is ordered).
    std::string model_remark;
};

struct LatexAnnotations {
    LatexNotation notation;
    // An errata section only if the model declares errata (possibly none
    // recorded, which the section then says).
    bool errata_section = false;
    std::vector<Erratum> errata;
};

std::string latex_document(const Derivation& d, const LatexAnnotations& annotations = {});

}  // namespace bristlebot
