#include "app/bristlebot/paper_notation.h"

#include "app/bristlebot/paper_errata.h"

namespace bristlebot::app {

Application cicconofri_desimone() {
    Application a;
    a.name = "cicconofri_desimone";
    a.errata = paper_errata();
    // The paper's w^*, Theta_2, rho_omega, phi_omega and eps = c eta^2 are
    // quantities of its expansion in eta (section 3); the Appendix's
    // expansion in r0 (bristlebot_forced) has other coefficients.
    Notation& n = a.notation_by_small["eta"];
    n.latex.mean_velocity_names[2] = "w^{*}";
    n.latex.mean_velocity_remarks[2] = "the paper's $w^{*}$";
    n.latex.tuning_matrix = "\\Theta";
    n.latex.tuning_remark = " (the paper's $\\Theta_2$)";
    n.latex.forcing_subscript = "\\omega";
    n.latex.model_remark = "The deformation is ordered as $\\varepsilon = c\\,\\eta^{2}$. ";
    n.text.mean_velocity_names[2] = "the paper's w*";
    n.text.phase = "phi_omega";
    return a;
}

}  // namespace bristlebot::app
