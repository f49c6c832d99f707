#include "app/bristlebot/paper_errata.h"

namespace bristlebot::app {

std::vector<Erratum> paper_errata() {
    return {
        {"E1: phase of $f_1$ (section Tuning the parameters)",
         R"(\phi_\omega=\arctan\Bigl(\frac{\chi^2/(\sigma^2\omega^2)-\theta_1^s}{\theta_1^c}\Bigr))",
         R"(\tan\phi_\omega=\frac{\theta_1^c}{\chi^2/(\sigma^2\omega^2)-\theta_1^s}=-\frac{f_1^c}{f_1^s})",
         "The printed argument is the reciprocal: it gives $\\pi/2-\\phi_\\omega$. Test paper.forcing_first_order."},
        {"E2: tuning condition for $n_2$",
         R"(\frac{\sigma^2\omega^2}{\chi^2}\theta_2^{c,s}-n_2^{c,s}=0,\quad \frac{\sigma^2\omega^2}{\chi^2}\Theta_2-\mathrm{Id})",
         R"(4\,\frac{\sigma^2\omega^2}{\chi^2}\theta_2^{c,s}-n_2^{c,s}=0,\quad 4\,\frac{\sigma^2\omega^2}{\chi^2}\Theta_2-\mathrm{Id})",
         "$\\ddot\\theta$ carries $k^2=4$ on the second harmonic; with the engine's $n_2$, $f_2=0$ exactly. Tests "
         "paper.tuning_matrix, engine.residual_point_a."},
        {"E3: characteristic polynomial of $DG_0(q_0)$ (Appendix)",
         R"(x^3+\frac{\chi^2(\lambda+\xi)}{\sigma^2\omega^2}x^2+x+\frac{\chi^2\lambda}{\sigma^2\omega^2})",
         R"(x^3+(\lambda+a\xi)\,x^2+a\,x+a\lambda,\quad a=\frac{\chi^2}{\sigma^2\omega^2})",
         "Both agree only if $\\omega\\tan\\alpha=1$; Routh--Hurwitz still holds ($p_1p_2-p_0p_3=a^2\\xi>0$). Test "
         "numerics_test_linearization."},
    };
}

}  // namespace bristlebot::app
