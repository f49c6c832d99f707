// Linearization checks: the forced RHS against the paper's DG0 (finite
// differences and AD), the characteristic polynomial (which the paper misprints),
// Routh-Hurwitz stability at random parameters, and the AD-based variational
// equations against finite differences of the flow map.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "support/checks.h"

#include <random>
#include <vector>

#include "numerics/integrate.h"
#include "app/bristlebot/ode_systems.h"
#include "numerics/variational.h"
#include "paper_formulas.h"

using namespace bristlebot;
using namespace bristlebot::testing;

namespace {

// Central-difference Jacobian of the RHS, step h relative to max(1,|x_j|).
template <class System>
Eigen::MatrixXd fd_rhs_jacobian(const System& sys, const typename System::State& x, double t, double h = 1e-6) {
    constexpr std::size_t n = System::dim;
    Eigen::MatrixXd J(n, n);
    for (std::size_t j = 0; j < n; ++j) {
        auto xp = x, xm = x;
        const double hj = h * std::max(1.0, std::abs(x[j]));
        xp[j] += hj;
        xm[j] -= hj;
        typename System::State fp, fm;
        sys(xp, fp, t);
        sys(xm, fm, t);
        for (std::size_t i = 0; i < n; ++i) J(i, j) = (fp[i] - fm[i]) / (2 * hj);
    }
    return J;
}

template <class System>
Eigen::MatrixXd ad_rhs_jacobian(const System& sys, const typename System::State& x, double t) {
    constexpr std::size_t n = System::dim;
    const auto J = rhs_jacobian(sys, x, t);
    Eigen::MatrixXd M(n, n);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) M(i, j) = J[i * n + j];
    return M;
}

double rel_max_diff(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
    return (A - B).cwiseAbs().maxCoeff() / std::max(1.0, B.cwiseAbs().maxCoeff());
}

// Monodromy via the variational system vs central differences of s(q, T).
template <class System>
void check_variational(const System& sys, const typename System::State& q, const std::string& name, double h) {
    constexpr std::size_t n = System::dim;
    const double T = sys.period();
    Variational<System> var(sys);
    const auto z = flow(var, Variational<System>::augment(q), 0.0, T);
    Eigen::MatrixXd Phi(n, n), Pfd(n, n);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) Phi(i, j) = z[n + i * n + j];
    for (std::size_t j = 0; j < n; ++j) {
        auto qp = q, qm = q;
        const double hj = h * std::max(1.0, std::abs(q[j]));
        qp[j] += hj;
        qm[j] -= hj;
        const auto sp = flow(sys, qp, 0.0, T), sm = flow(sys, qm, 0.0, T);
        for (std::size_t i = 0; i < n; ++i) Pfd(i, j) = (sp[i] - sm[i]) / (2 * hj);
    }
    const auto s = flow(sys, q, 0.0, T);
    double base_err = 0;
    for (std::size_t i = 0; i < n; ++i) base_err = std::max(base_err, std::abs(s[i] - z[i]));
    less(base_err / (1.0 + std::abs(s[0])), 1e-11, name + ": variational base trajectory = plain flow");
    less(rel_max_diff(Phi, Pfd), 1e-6, name + ": monodromy from variational eqs = finite-difference monodromy");
}

}  // namespace

TEST_CASE("linearization") {
    struct Point {
        double xi, lambda, alpha, omega;
    };
    const std::vector<Point> points = {
        {2.0, 0.5, std::atan(0.75), 1.0}, {0.3, 1.7, 0.3, 0.6}, {5.0, 0.2, 1.2, 2.5}, {1.0, 3.0, 0.7, 0.4}};

    for (const auto& pt : points) {
        const std::string tag =
            "xi=" + num(pt.xi) + " lambda=" + num(pt.lambda) + " alpha=" + num(pt.alpha) + " omega=" + num(pt.omega);
        NormalizedParams p{pt.xi, pt.lambda, pt.omega, pt.alpha, 0.0};
        const ForcedSystem sys(p, 0.0);
        const ForcedSystem::State q0{1.0, 0.0, 0.0};
        ForcedSystem::State g;
        sys(q0, g, 0.7);
        less(std::max({std::abs(g[0]), std::abs(g[1]), std::abs(g[2])}), 1e-15,
             "q0=(1,0,0) is an equilibrium at eps=r0=0, " + tag);

        const Eigen::Matrix3d paper = paper::DG0(pt.xi, pt.lambda, pt.alpha, pt.omega);
        less(rel_max_diff(fd_rhs_jacobian(sys, q0, 0.7), paper), 1e-8,
             "finite-difference Jacobian = paper DG0, " + tag);
        less(rel_max_diff(ad_rhs_jacobian(sys, q0, 0.7), paper), 1e-14, "AD Jacobian = paper DG0, " + tag);

        // Characteristic polynomial of the matrix itself: x^3 - tr x^2 + m2 x - det.
        const double tr = paper.trace(), det = paper.determinant();
        const double m2 = paper(0, 0) * paper(1, 1) - paper(0, 1) * paper(1, 0) + paper(0, 0) * paper(2, 2) -
                          paper(0, 2) * paper(2, 0) + paper(1, 1) * paper(2, 2) - paper(1, 2) * paper(2, 1);
        const paper::Cubic actual{-tr, m2, -det};
        const auto derived = paper::char_poly_of_DG0(pt.xi, pt.lambda, pt.alpha, pt.omega);
        const auto printed = paper::char_poly_as_printed(pt.xi, pt.lambda, pt.alpha, pt.omega);
        double err_derived = 0, err_printed = 0;
        for (int k = 0; k < 3; ++k) {
            err_derived = std::max(err_derived, std::abs(actual[k] - derived[k]) / (1 + std::abs(actual[k])));
            err_printed = std::max(err_printed, std::abs(actual[k] - printed[k]) / (1 + std::abs(actual[k])));
        }
        less(err_derived, 1e-13, "det(xI-DG0) = x^3+(lambda+a xi)x^2+a x+a lambda, a=1/(t^2w^2), " + tag);
        const double a = paper::a_coeff(pt.alpha, pt.omega);
        // The printed polynomial is right only when a = 1 (t omega = 1).
        check((err_printed > 1e-3) == (std::abs(a - 1) > 1e-3),
              "paper's printed char. polynomial differs from det(xI-DG0) exactly when t*omega != 1, " + tag,
              fmt("a", a) + ", " + fmt("coef_err_printed", err_printed));

        // Eigenvalues of DG0 are the roots of the corrected cubic.
        const Eigen::Vector3cd eig = Eigen::EigenSolver<Eigen::Matrix3d>(paper, false).eigenvalues();
        const Eigen::Vector3cd roots = paper::cubic_roots(derived);
        double match = 0;
        for (int i = 0; i < 3; ++i) {
            double best = 1e300;
            for (int j = 0; j < 3; ++j) best = std::min(best, std::abs(eig(i) - roots(j)));
            match = std::max(match, best);
        }
        less(match, 1e-9, "eig(DG0) = roots of corrected cubic, " + tag);
        less(eig.real().maxCoeff(), 0.0, "eig(DG0) in the open left half-plane, " + tag);
    }

    // A point with t*omega = 1, where the printed polynomial is correct.
    {
        const double alpha = 0.6, omega = 1.0 / std::tan(0.6);
        const auto printed = paper::char_poly_as_printed(1.3, 0.4, alpha, omega);
        const auto derived = paper::char_poly_of_DG0(1.3, 0.4, alpha, omega);
        less(std::max({std::abs(printed[0] - derived[0]), std::abs(printed[1] - derived[1]),
                       std::abs(printed[2] - derived[2])}),
             1e-14, "printed and corrected cubic agree at t*omega = 1");
    }

    // Dual-number Jacobian of every RHS at a generic state (eps != 0, forcing on).
    {
        NormalizedParams p{1.7, 0.6, 1.3, 0.5, 0.04};
        const ForcedSystem f(p, 0.2);
        const ForcedSystem::State x{1.02, 0.13, -0.07};
        less(rel_max_diff(ad_rhs_jacobian(f, x, 1.1), fd_rhs_jacobian(f, x, 1.1)), 1e-8,
             "AD = FD Jacobian, forced RHS, eps=0.04");
        const NGivenSystem ng(p, [](double t) { return 1.0 + 0.3 * std::sin(t); });
        const NGivenSystem::State y{0.97, 0.05};
        less(rel_max_diff(ad_rhs_jacobian(ng, y, 2.3), fd_rhs_jacobian(ng, y, 2.3)), 1e-8,
             "AD = FD Jacobian, n-given RHS, eps=0.04");
        PhysicalParams pp;
        const DimensionalSystem d(pp);
        const DimensionalSystem::State z{0.1, 2.0, 0.01};
        less(rel_max_diff(ad_rhs_jacobian(d, z, 0.01), fd_rhs_jacobian(d, z, 0.01, 1e-7)), 1e-7,
             "AD = FD Jacobian, dimensional RHS");

        check_variational(f, {1.0, 0.01, -0.02}, "forced", 1e-5);
        check_variational(ng, {1.0, 0.0}, "n-given", 1e-5);
        check_variational(d, d.rest_state(), "dimensional", 1e-6);
    }

    // Routh-Hurwitz at random parameters: all roots of both cubics in Re < 0.
    {
        std::mt19937_64 rng(12345);
        std::uniform_real_distribution<double> logu(std::log(1e-2), std::log(1e2)), al(0.02, 1.55);
        int bad_printed = 0, bad_derived = 0, bad_hurwitz = 0, bad_eig = 0;
        double worst = -1e300;
        const int trials = 2000;
        for (int i = 0; i < trials; ++i) {
            const double xi = std::exp(logu(rng)), lambda = std::exp(logu(rng)), omega = std::exp(0.5 * logu(rng));
            const double alpha = al(rng);
            const auto pp = paper::char_poly_as_printed(xi, lambda, alpha, omega);
            const auto pd = paper::char_poly_of_DG0(xi, lambda, alpha, omega);
            if (paper::cubic_roots(pp).real().maxCoeff() >= 0) ++bad_printed;
            if (paper::cubic_roots(pd).real().maxCoeff() >= 0) ++bad_derived;
            if (!(pd[0] > 0 && pd[1] > 0 && pd[2] > 0 && pd[0] * pd[1] - pd[2] > 0)) ++bad_hurwitz;
            const double re = Eigen::EigenSolver<Eigen::Matrix3d>(paper::DG0(xi, lambda, alpha, omega), false)
                                  .eigenvalues()
                                  .real()
                                  .maxCoeff();
            if (re >= 0) ++bad_eig;
            worst = std::max(worst, re);
        }
        const std::string n = " (" + std::to_string(trials) + " random points)";
        check(bad_printed == 0, "printed cubic: all roots Re<0" + n, "failures=" + std::to_string(bad_printed));
        check(bad_derived == 0, "corrected cubic: all roots Re<0" + n, "failures=" + std::to_string(bad_derived));
        check(bad_hurwitz == 0, "corrected cubic: Hurwitz p2>0,p1>0,p0>0,p2 p1-p0>0" + n,
              "failures=" + std::to_string(bad_hurwitz));
        check(bad_eig == 0, "eig(DG0): max Re < 0" + n,
              "failures=" + std::to_string(bad_eig) + ", max Re=" + num(worst));
    }
}
