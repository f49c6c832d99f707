// The definition of find_periodic_orbit (periodic_orbit.h), for the files
// that instantiate it explicitly: periodic_orbit.cpp for the compiled model
// systems, and a stage above numerics for right-hand sides of its own
// (app/bristlebot/ode_systems.cpp, the paper's hand-written systems). Other
// code includes periodic_orbit.h only.
#pragma once

#include "numerics/periodic_orbit.h"

#include <cmath>
#include <limits>
#include <sstream>

// Eigen 3.4's triangular kernels trip a GCC 12 -Wmaybe-uninitialized false positive.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/LU>
#pragma GCC diagnostic pop

#include "numerics/integrate.h"
#include "numerics/orbit_linear_algebra.h"
#include "numerics/variational.h"

namespace bristlebot {

namespace periodic_orbit_detail {

template <std::size_t N>
double max_abs_diff(const std::array<double, N>& a, const std::array<double, N>& b) {
    double m = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
        const double d = std::abs(a[i] - b[i]);
        if (!(d <= m)) m = d;  // propagates NaN as "infinitely bad"
    }
    return std::isnan(m) ? std::numeric_limits<double>::infinity() : m;
}

// Period maps of one system sharing one work budget and warm step sizes.
template <class System>
class Shooter {
public:
    static constexpr std::size_t N = System::dim;
    using State = typename System::State;
    using Mat = Eigen::Matrix<double, int(N), int(N)>;
    using Vec = Eigen::Matrix<double, int(N), 1>;

    Shooter(const System& sys, const ShootingOptions& opt)
        : sys_(sys), opt_(opt), budget_(opt.integration), T_(sys.period()) {}

    // s(q, T) and Phi(T) from the variational equations.
    void variational_map(const State& q, State& s, Mat& Phi) {
        Variational<System> var(sys_);
        auto z = Variational<System>::augment(q);
        integrate_checked(var, z, 0.0, T_, dt_var_, budget_);
        s = Variational<System>::base(z);
        for (std::size_t i = 0; i < N; ++i)
            for (std::size_t j = 0; j < N; ++j) Phi(int(i), int(j)) = z[N + i * N + j];
    }

    State flow_map(State x) {
        integrate_checked(sys_, x, 0.0, T_, dt_flow_, budget_);
        return x;
    }

    // Damped Newton from q. On return q is the best iterate, res its residual
    // and Phi its monodromy matrix; true iff res <= residual_tol.
    bool newton(State& q, double& res, Mat& Phi, int& iterations) {
        State s;
        try {
            variational_map(q, s, Phi);
        } catch (const NumericFailure&) {
            res = std::numeric_limits<double>::infinity();
            return false;
        }
        res = max_abs_diff(s, q);
        // Newton converges quadratically, so iterating on to 1% of the tolerance
        // costs at most one extra step and keeps the result clear of the threshold.
        const double target = 1e-2 * opt_.residual_tol;
        for (int k = 0; k < opt_.max_newton_iterations && res > target; ++k) {
            Vec r;
            for (std::size_t i = 0; i < N; ++i) r(int(i)) = s[i] - q[i];
            const Vec delta = (Phi - Mat::Identity()).partialPivLu().solve(-r);
            if (!delta.allFinite()) break;  // multiplier at 1: Newton cannot proceed
            // Backtracking: a full step that leaves the domain (contact lost, NaN) or
            // does not reduce the residual is halved a few times, then we give up.
            bool improved = false;
            State qn{}, sn{};
            Mat Phin;
            double resn = std::numeric_limits<double>::infinity();
            double step = 1.0;
            for (int b = 0; b < 8 && !improved; ++b, step *= 0.5) {
                for (std::size_t i = 0; i < N; ++i) qn[i] = q[i] + step * delta(int(i));
                ++iterations;
                try {
                    variational_map(qn, sn, Phin);
                    resn = max_abs_diff(sn, qn);
                } catch (const NumericFailure&) {
                    resn = std::numeric_limits<double>::infinity();
                }
                improved = resn < res || resn <= target;
            }
            if (!improved) break;  // rounding floor reached, or Newton is lost
            q = qn;
            s = sn;
            Phi = Phin;
            res = resn;
        }
        return res <= opt_.residual_tol;
    }

    [[noreturn]] void give_up(const std::string& why, double res, int iters, int periods) const {
        std::ostringstream os;
        os.precision(6);
        os << "no periodic orbit found (" << why << "; residual " << res << " > tol " << opt_.residual_tol << " after "
           << iters << " Newton steps and " << periods << " transient periods) in the " << sys_.describe();
        throw NumericFailure(os.str());
    }

    const IntegrationBudget& budget() const { return budget_; }
    double period() const { return T_; }

private:
    const System& sys_;
    const ShootingOptions& opt_;
    IntegrationBudget budget_;
    double T_;
    double dt_var_ = 0.0, dt_flow_ = 0.0;
};

}  // namespace periodic_orbit_detail

template <class System>
PeriodicOrbit<System::dim> find_periodic_orbit(const System& sys, const typename System::State& guess,
                                               const ShootingOptions& opt) {
    constexpr std::size_t N = System::dim;
    using State = typename System::State;
    periodic_orbit_detail::Shooter<System> shooter(sys, opt);
    PeriodicOrbit<N> out;
    out.period = shooter.period();

    State q = guess;
    double res = 0.0;
    typename periodic_orbit_detail::Shooter<System>::Mat Phi;
    bool ok = shooter.newton(q, res, Phi, out.newton_iterations);

    if (!ok) {
        // Fallback: let the transient decay from the guess (the orbit attracts),
        // handing back to Newton once close; each failed hand-over tightens the
        // next one so Newton is retried only a bounded number of times.
        State x = guess;
        double handover = opt.transient_handover;
        double tres = std::numeric_limits<double>::infinity();
        while (!ok && out.transient_periods < opt.max_transient_periods) {
            State xn;
            try {
                xn = shooter.flow_map(x);
            } catch (const NumericFailure& e) {
                shooter.give_up(std::string("transient integration failed: ") + e.what(), tres, out.newton_iterations,
                                out.transient_periods);
            }
            ++out.transient_periods;
            const double prev = tres;
            tres = periodic_orbit_detail::max_abs_diff(xn, x);
            x = xn;
            // Decay on to 1% of the tolerance, unless rounding stalls it below tol.
            if (tres <= 1e-2 * opt.residual_tol || (tres <= opt.residual_tol && tres >= prev)) {
                // The transient alone has converged; only the monodromy is missing.
                q = x;
                State s;
                shooter.variational_map(q, s, Phi);
                res = tres;
                ok = true;
            } else if (tres <= handover) {
                q = x;
                ok = shooter.newton(q, res, Phi, out.newton_iterations);
                handover *= 1e-3;
            }
        }
        if (!ok)
            shooter.give_up("Newton and transient decay both failed", tres, out.newton_iterations,
                            out.transient_periods);
    }

    // Sampled pass over one period from the converged q; its closure is the
    // reported residual, so the samples and the residual describe the same curve.
    IntegrationBudget sample_budget(opt.integration);
    State x = q;
    double dt = 0.0;
    const std::size_t m = opt.samples;
    out.t.resize(m);
    out.samples.resize(m);
    for (std::size_t k = 0; k < m; ++k) {
        const double t0 = out.period * double(k) / double(m);
        const double t1 = out.period * double(k + 1) / double(m);
        out.t[k] = t0;
        out.samples[k] = x;
        integrate_checked(sys, x, t0, t1, dt, sample_budget);
    }
    out.q = q;
    out.residual = std::max(res, periodic_orbit_detail::max_abs_diff(x, q));
    if (!(out.residual <= opt.residual_tol))
        shooter.give_up("sampled pass does not close (integration error above residual_tol; tighten tolerances)",
                        out.residual, out.newton_iterations, out.transient_periods);

    std::vector<double> comp(m);
    for (std::size_t i = 0; i < N; ++i) {
        for (std::size_t k = 0; k < m; ++k) comp[k] = out.samples[k][i];
        out.mean[i] = periodic_mean(comp);
    }
    out.monodromy = Phi;
    out.floquet_multipliers = eigenvalues(Phi);
    out.accepted_steps = shooter.budget().accepted() + sample_budget.accepted();
    return out;
}

}  // namespace bristlebot
