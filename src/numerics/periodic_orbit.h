// The T-periodic solution of a T-periodic ODE x' = f(x, t), found by shooting:
// Newton on F(q) = s(q, T) - q with Jacobian DF = Phi(T) - I, where Phi(T) is the
// monodromy matrix from the variational equations. Its eigenvalues are the
// Floquet multipliers (all inside the unit circle <=> the orbit is
// asymptotically stable). If Newton fails (integration failure at an iterate,
// no decrease, or iteration limit), the transient is integrated forward period
// by period -- valid because the orbits of interest attract -- and Newton is
// restarted from the decayed state.
#pragma once

#include <array>
#include <complex>
#include <cstddef>
#include <vector>

// Eigen 3.4's triangular kernels trip a GCC 12 -Wmaybe-uninitialized false positive.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Core>
#pragma GCC diagnostic pop

#include "numerics/integration_budget.h"
#include "numerics/numeric_failure.h"

namespace bristlebot {

inline constexpr double kTwoPi = 6.283185307179586476925286766559;

struct ShootingOptions {
    IntegrationOptions integration;
    double residual_tol = 1e-12;  // target on max_i |s(q,T)_i - q_i|
    int max_newton_iterations = 20;
    int max_transient_periods = 2000;  // fallback budget
    double transient_handover = 1e-6;  // residual at which the fallback returns to Newton
    std::size_t samples = 256;         // uniform grid tau_k = k T / samples, k < samples
};

template <std::size_t N>
struct PeriodicOrbit {
    double period = 0.0;
    std::array<double, N> q{};  // state at t = 0 of the periodic orbit
    double residual = 0.0;      // max-norm |s(q,T) - q| of the sampled pass
    int newton_iterations = 0;  // total Newton steps taken
    int transient_periods = 0;  // periods integrated by the fallback (0: Newton alone)
    Eigen::Matrix<double, int(N), int(N)> monodromy;
    Eigen::Matrix<std::complex<double>, int(N), 1> floquet_multipliers;
    std::vector<double> t;  // sample times
    std::vector<std::array<double, N>> samples;
    std::array<double, N> mean{};    // period mean of each component
    std::size_t accepted_steps = 0;  // all integrations of the solve

    double spectral_radius() const { return floquet_multipliers.cwiseAbs().maxCoeff(); }
};

// Throws NumericFailure if no orbit with residual <= residual_tol is found
// within the iteration/period/step/wall-time budgets.
// Defined in periodic_orbit_solver.h; instantiated for the compiled model
// systems (compiled_system.h) here, and by app/bristlebot/ode_systems.cpp for
// the paper's hand-written systems.
template <class System>
PeriodicOrbit<System::dim> find_periodic_orbit(const System& sys, const typename System::State& guess,
                                               const ShootingOptions& opt = {});

// Period mean of samples on a uniform periodic grid (the trapezoid rule, which
// is spectrally accurate for smooth periodic integrands).
double periodic_mean(const std::vector<double>& uniform_samples);

}  // namespace bristlebot
