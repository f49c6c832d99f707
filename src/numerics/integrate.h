// Checked adaptive integration: Boost.Odeint's controlled Runge-Kutta-Fehlberg
// 7(8) stepper driven by our own step loop, so that every accepted step can be
// checked (finite state, normal force > 0) and the work is bounded (step count,
// wall time, step-size underflow). Any violation throws NumericFailure naming
// the cause, the time and the system's parameters -- an integration can never
// hang or return garbage silently.
//
// RKF78 at abs/rel tol ~1e-13: the RHS are smooth and non-stiff for the
// parameter ranges of interest, the period is short, and a high-order method
// takes few, large steps at near-machine tolerance (cheaper than dopri5 there).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <sstream>
#include <string>

#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>

#include "numerics/integration_budget.h"
#include "numerics/numeric_failure.h"

namespace bristlebot {

namespace detail {
template <class System>
[[noreturn]] void integration_failure(const System& sys, const std::string& cause, double t, double dt) {
    std::ostringstream os;
    os.precision(10);
    os << cause << " at t=" << t << " (dt=" << dt << ") in the " << sys.describe();
    throw NumericFailure(os.str());
}

template <class State>
bool all_finite(const State& x) {
    for (double v : x)
        if (!std::isfinite(v)) return false;
    return true;
}
}  // namespace detail

// Integrates x from t0 to t1 (> t0) in place, landing exactly on t1. dt carries
// the step-size suggestion between calls (pass <= 0 to start from the default).
template <class System>
void integrate_checked(const System& sys, typename System::State& x, double t0, double t1, double& dt,
                       IntegrationBudget& budget) {
    namespace odeint = boost::numeric::odeint;
    using State = typename System::State;
    const IntegrationOptions& o = budget.options();
    const double min_dt = o.min_step_fraction * sys.period();
    using Controlled = odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<State>>;
    // GCC 12 flags the copy of the stepper's (not yet resized, unused) scratch
    // std::arrays inside odeint's constructor; harmless, so silence it locally.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
    Controlled stepper{typename Controlled::error_checker_type(o.abs_tol, o.rel_tol)};
#pragma GCC diagnostic pop

    if (!(dt > 0.0)) dt = o.initial_step_fraction * sys.period();
    double t = t0;
    State trial;
    bool last_rejection_nonfinite = false;
    while (t < t1) {
        // Clip to land on t1 exactly; remember the unclipped suggestion.
        const bool clipped = t + dt >= t1;
        double h = clipped ? t1 - t : dt;
        double tt = t;
        const odeint::controlled_step_result r = stepper.try_step(std::cref(sys), x, tt, trial, h);
        bool ok = r == odeint::success;
        if (ok && !detail::all_finite(trial)) {
            // NaN error estimates compare false and slip through the controller:
            // treat as a rejection and retry with a much smaller step.
            ok = false;
            last_rejection_nonfinite = true;
            h = 0.25 * (tt - t);
        }
        const std::string over = budget.charge(ok);
        if (!over.empty()) detail::integration_failure(sys, over, t, h);
        if (ok) {
            last_rejection_nonfinite = false;
            x = trial;
            t = clipped ? t1 : tt;
            const double nf = sys.normal_force(x, t);
            if (!(nf > 0.0)) {
                std::ostringstream os;
                os.precision(10);
                os << "normal force n=" << nf << " <= 0 (feet leave the ground)";
                detail::integration_failure(sys, os.str(), t, h);
            }
            // A clipped final step says nothing about the natural step size.
            if (!clipped || h > dt) dt = h;
        } else {
            dt = h;
            if (dt < min_dt)
                detail::integration_failure(
                    sys, last_rejection_nonfinite ? "non-finite state (NaN/Inf)" : "step-size underflow", t, dt);
        }
    }
}

// s(x, t1) for the flow starting at t0 (convenience for tests and transients).
template <class System>
typename System::State flow(const System& sys, typename System::State x, double t0, double t1,
                            const IntegrationOptions& o = {}) {
    IntegrationBudget budget(o);
    double dt = 0.0;
    integrate_checked(sys, x, t0, t1, dt, budget);
    return x;
}

}  // namespace bristlebot
