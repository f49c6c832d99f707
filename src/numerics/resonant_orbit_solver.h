// The definition of find_resonant_orbit and state_monodromy
// (resonant_orbit.h), for the files that instantiate them: resonant_orbit.cpp
// for the compiled model systems, tests for hand-written ones. Other code
// includes resonant_orbit.h only.
#pragma once

#include "numerics/resonant_orbit.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "numerics/integrate.h"
#include "numerics/orbit_linear_algebra.h"
#include "numerics/variational.h"

namespace bristlebot {

namespace resonant_orbit_detail {

// One sampled pass of the variational equations from u: the conditions G(u)
// and their Jacobian J = dG/du (periodicity rows, then Fourier rows), and
// the samples of the state part.
template <class System>
struct Evaluation {
    Eigen::VectorXd G;
    Eigen::MatrixXd J;
    Eigen::MatrixXd Phi;  // d z(2pi) / d u, all N components
    std::vector<std::vector<double>> samples;
    std::vector<double> fourier;
    double residual = std::numeric_limits<double>::infinity();
};

template <class System>
class ResonantShooter {
public:
    static constexpr std::size_t N = System::dim;
    using State = typename System::State;

    ResonantShooter(const System& sys, std::size_t constants, const std::vector<FourierCondition>& conditions,
                    const ShootingOptions& opt)
        : sys_(sys), n_(N - constants), conditions_(conditions), opt_(opt), budget_(opt.integration) {}

    std::size_t unknowns() const { return N; }
    std::size_t rows() const { return n_ + conditions_.size(); }
    std::size_t state_dim() const { return n_; }

    // Throws NumericFailure if the integration fails.
    Evaluation<System> evaluate(const State& u) {
        Variational<System> var(sys_);
        auto z = Variational<System>::augment(u);
        const std::size_t m = opt_.samples;
        const std::size_t L = conditions_.size();
        Evaluation<System> e;
        e.samples.resize(m);
        Eigen::VectorXd F = Eigen::VectorXd::Zero(Eigen::Index(L));
        Eigen::MatrixXd dF = Eigen::MatrixXd::Zero(Eigen::Index(L), Eigen::Index(N));
        for (std::size_t k = 0; k < m; ++k) {
            const double t0 = kTwoPi * double(k) / double(m);
            const double t1 = kTwoPi * double(k + 1) / double(m);
            e.samples[k].assign(z.begin(), z.begin() + std::ptrdiff_t(n_));
            for (std::size_t l = 0; l < L; ++l) {
                const FourierCondition& c = conditions_[l];
                const double w = weight(c, t0, m);
                F(Eigen::Index(l)) += w * z[c.component];
                for (std::size_t j = 0; j < N; ++j) dF(Eigen::Index(l), Eigen::Index(j)) += w * z[N + c.component * N + j];
            }
            integrate_checked(var, z, t0, t1, dt_, budget_);
        }
        e.Phi.resize(Eigen::Index(N), Eigen::Index(N));
        for (std::size_t i = 0; i < N; ++i)
            for (std::size_t j = 0; j < N; ++j) e.Phi(Eigen::Index(i), Eigen::Index(j)) = z[N + i * N + j];
        const Eigen::Index R = Eigen::Index(rows());
        e.G.resize(R);
        e.J.resize(R, Eigen::Index(N));
        for (std::size_t i = 0; i < n_; ++i) {
            e.G(Eigen::Index(i)) = z[i] - u[i];
            e.J.row(Eigen::Index(i)) = e.Phi.row(Eigen::Index(i));
            e.J(Eigen::Index(i), Eigen::Index(i)) -= 1.0;
        }
        for (std::size_t l = 0; l < L; ++l) {
            e.fourier.push_back(F(Eigen::Index(l)));
            e.G(Eigen::Index(n_ + l)) = F(Eigen::Index(l)) - conditions_[l].value;
            e.J.row(Eigen::Index(n_ + l)) = dF.row(Eigen::Index(l));
        }
        e.residual = e.G.allFinite() ? e.G.cwiseAbs().maxCoeff() : std::numeric_limits<double>::infinity();
        return e;
    }

    [[noreturn]] void give_up(const std::string& why, double res, int iters) const {
        std::ostringstream os;
        os.precision(6);
        os << "no periodic orbit with its constants found (" << why << "; residual " << res << " > tol "
           << opt_.residual_tol << " after " << iters << " Newton steps) in the " << sys_.describe();
        throw NumericFailure(os.str());
    }

    const IntegrationBudget& budget() const { return budget_; }

private:
    // The periodic trapezoid weight of sample tau_k for condition c.
    static double weight(const FourierCondition& c, double tau, std::size_t m) {
        if (c.harmonic == 0) return c.sine ? 0.0 : 1.0 / double(m);
        const double kt = double(c.harmonic) * tau;
        return 2.0 / double(m) * (c.sine ? std::sin(kt) : std::cos(kt));
    }

    const System& sys_;
    std::size_t n_;
    const std::vector<FourierCondition>& conditions_;
    const ShootingOptions& opt_;
    IntegrationBudget budget_;
    double dt_ = 0.0;
};

}  // namespace resonant_orbit_detail

template <class System>
ResonantOrbit find_resonant_orbit(const System& sys, std::size_t constants,
                                  const std::vector<FourierCondition>& conditions,
                                  const typename System::State& guess, const ShootingOptions& opt) {
    constexpr std::size_t N = System::dim;
    using State = typename System::State;
    if (constants > N) throw NumericFailure("more constants than components in the " + sys.describe());
    for (const FourierCondition& c : conditions)
        if (c.component >= N - constants || c.harmonic < 0)
            throw NumericFailure("a Fourier condition names no state component of the " + sys.describe());
    resonant_orbit_detail::ResonantShooter<System> shooter(sys, constants, conditions, opt);
    ResonantOrbit out;

    State u = guess;
    resonant_orbit_detail::Evaluation<System> e;
    try {
        e = shooter.evaluate(u);
    } catch (const NumericFailure& err) {
        shooter.give_up(std::string("integration from the initial guess failed: ") + err.what(),
                        std::numeric_limits<double>::infinity(), 0);
    }
    // Iterate on to 1% of the tolerance (one extra quadratic step at most).
    const double target = 1e-2 * opt.residual_tol;
    int rank = 0;
    for (int k = 0; k < opt.max_newton_iterations && e.residual > target; ++k) {
        // The rank is relative to the largest pivot: a column that the conditions
        // do not reach (an undetermined constant) or a missing phase condition.
        const LeastSquaresStep newton_step = least_squares_step(e.J, -e.G);
        rank = newton_step.rank;
        if (std::size_t(rank) < N)
            shooter.give_up("the conditions do not determine the unknowns: Jacobian rank " + std::to_string(rank) +
                                " < " + std::to_string(N),
                            e.residual, out.newton_iterations);
        const Eigen::VectorXd& delta = newton_step.solution;
        if (!delta.allFinite()) break;
        bool improved = false;
        double step = 1.0;
        resonant_orbit_detail::Evaluation<System> en;
        State un{};
        for (int b = 0; b < 8 && !improved; ++b, step *= 0.5) {
            for (std::size_t i = 0; i < N; ++i) un[i] = u[i] + step * delta(Eigen::Index(i));
            ++out.newton_iterations;
            try {
                en = shooter.evaluate(un);
            } catch (const NumericFailure&) {
                continue;
            }
            improved = en.residual < e.residual || en.residual <= target;
        }
        if (!improved) break;  // rounding floor reached, or Newton is lost
        u = un;
        e = std::move(en);
    }
    if (!(e.residual <= opt.residual_tol))
        shooter.give_up(out.newton_iterations >= opt.max_newton_iterations ? "Newton iteration limit"
                                                                            : "Newton made no progress",
                        e.residual, out.newton_iterations);
    out.rank = numerical_rank(e.J);
    if (std::size_t(out.rank) < N)
        shooter.give_up("the solution is not isolated: Jacobian rank " + std::to_string(out.rank) + " < " +
                            std::to_string(N),
                        e.residual, out.newton_iterations);
    const std::size_t n = shooter.state_dim();
    out.u.assign(u.begin(), u.end());
    out.residual = e.residual;
    out.samples = std::move(e.samples);
    out.fourier = std::move(e.fourier);
    for (std::size_t k = 0; k < opt.samples; ++k) out.t.push_back(kTwoPi * double(k) / double(opt.samples));
    out.monodromy = e.Phi.topLeftCorner(Eigen::Index(n), Eigen::Index(n));
    const Eigen::VectorXcd mu = eigenvalues(out.monodromy);
    for (Eigen::Index i = 0; i < mu.size(); ++i) out.floquet_multipliers.push_back(mu(i));
    return out;
}

template <class System>
Eigen::MatrixXd state_monodromy(const System& sys, std::size_t constants, const typename System::State& u,
                                const IntegrationOptions& options) {
    constexpr std::size_t N = System::dim;
    if (constants > N) throw NumericFailure("more constants than components in the " + sys.describe());
    const std::size_t n = N - constants;
    Variational<System> var(sys);
    auto z = Variational<System>::augment(u);
    IntegrationBudget budget(options);
    double dt = 0.0;
    integrate_checked(var, z, 0.0, kTwoPi, dt, budget);
    Eigen::MatrixXd M(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) M(Eigen::Index(i), Eigen::Index(j)) = z[N + i * N + j];
    return M;
}

}  // namespace bristlebot
