// Right-hand sides of the three bristle-bot models as Boost.Odeint systems
// (state = std::array, called as sys(x, dxdt, t)). Each operator() is a
// template in the scalar type so that the same code is evaluated on doubles
// for the flow and on Dual numbers for the variational equations
// (see variational.h). No series expansion enters any right-hand side.
//
// Every system also exposes
//   dim, State, period(), describe()        -- used by the driver and messages
//   normal_force(x, t)                       -- normalized N/(M g); <= 0 means
//                                               the feet leave the ground and
//                                               the model stops being valid.
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <string>

#include "app/bristlebot/physical_map.h"
#include "numerics/periodic_orbit.h"

namespace bristlebot {

// Leg-geometry factors relative to the rest angle:
//   S = sin(alpha + eps theta)/sin(alpha),  C = cos(alpha + eps theta)/cos(alpha),
// expanded through tan(alpha) so that eps = 0 gives exactly S = C = 1.
template <class Scalar>
struct LegFactors {
    Scalar S, C;
};

template <class Scalar>
LegFactors<Scalar> leg_factors(const Scalar& theta, double eps, double tan_alpha) {
    using std::cos;
    using std::sin;
    const Scalar a = eps * theta;
    const Scalar c = cos(a), s = sin(a);
    return {c + s / tan_alpha, c - tan_alpha * s};
}

// System 1: eq. (twothreenorm) with the normal force n(tau) prescribed,
// solved for thetadot. State (theta, w).
//   thetadot = (n S - theta - xi n w C) / (xi n C^2),  wdot = -lambda n (w + thetadot C).
class NGivenSystem {
public:
    static constexpr std::size_t dim = 2;
    using State = std::array<double, dim>;
    using NormalForce = std::function<double(double)>;

    // Samples n on a dense grid of one period first and throws NumericFailure if
    // n <= 0 (or non-finite) anywhere: there the contact model is meaningless
    // and the RHS divides by n.
    NGivenSystem(const NormalizedParams& p, NormalForce n, double period = kTwoPi, std::size_t check_samples = 8192);

    template <class Scalar>
    void operator()(const std::array<Scalar, dim>& x, std::array<Scalar, dim>& dxdt, double tau) const {
        const double n = n_(tau);
        const auto [S, C] = leg_factors(x[0], p_.eps, tan_alpha_);
        const Scalar thetadot = (n * S - x[0] - (p_.xi * n) * x[1] * C) / ((p_.xi * n) * C * C);
        dxdt[0] = thetadot;
        dxdt[1] = (-p_.lambda * n) * (x[1] + thetadot * C);
    }

    double normal_force(const State&, double tau) const { return n_(tau); }
    double period() const { return period_; }
    const NormalizedParams& params() const { return p_; }
    std::string describe() const;

private:
    NormalizedParams p_;
    NormalForce n_;
    double period_;
    double tan_alpha_;
};

// System 2 (paper's Appendix): force f(tau) = omega^2 r0 sin(tau) given, the
// normal force is eliminated through (twothreenorm). State (theta, y, w):
//   n = theta / (S - xi C (w + y C)),
//   ydot = (1 - f - n - eps t omega^2 y^2 C) / (t^2 omega^2 S),
//   wdot = -lambda n (w + y C).
class ForcedSystem {
public:
    static constexpr std::size_t dim = 3;
    using State = std::array<double, dim>;

    ForcedSystem(const NormalizedParams& p, double r0);

    template <class Scalar>
    Scalar normal_force(const std::array<Scalar, dim>& x, double /*tau*/) const {
        const auto [S, C] = leg_factors(x[0], p_.eps, tan_alpha_);
        return x[0] / (S - p_.xi * C * (x[2] + x[1] * C));
    }

    template <class Scalar>
    void operator()(const std::array<Scalar, dim>& x, std::array<Scalar, dim>& dxdt, double tau) const {
        const auto [S, C] = leg_factors(x[0], p_.eps, tan_alpha_);
        const Scalar n = x[0] / (S - p_.xi * C * (x[2] + x[1] * C));
        dxdt[0] = x[1];
        dxdt[1] = (1.0 - forcing(tau) - n - eps_t_w2_ * x[1] * x[1] * C) / (t2_w2_ * S);
        dxdt[2] = -p_.lambda * n * (x[2] + x[1] * C);
    }

    double forcing(double tau) const { return f_amp_ * std::sin(tau); }
    double period() const { return kTwoPi; }
    const NormalizedParams& params() const { return p_; }
    double r0() const { return r0_; }
    std::string describe() const;

private:
    NormalizedParams p_;
    double r0_, tan_alpha_, t2_w2_, eps_t_w2_, f_amp_;
};

// System 3: the dimensional model, eqs (one)-(three), SI units, time t [s].
// State (phi, phidot, v = udot). (two) gives N, then (one) gives phiddot:
//   Xdot = v + L cos(a+phi) phidot,  N = k phi / (L (sin(a+phi) - mu Xdot cos(a+phi))),
//   phiddot = -((N - M g + F)/M + L cos(a+phi) phidot^2) / (L sin(a+phi)),
//   vdot = -mu N Xdot / M,   F = m_e e Omega^2 sin(Omega t).
class DimensionalSystem {
public:
    static constexpr std::size_t dim = 3;
    using State = std::array<double, dim>;

    explicit DimensionalSystem(const PhysicalParams& p) : p_(p) {}

    template <class Scalar>
    Scalar contact_force(const std::array<Scalar, dim>& x) const {
        using std::cos;
        using std::sin;
        const Scalar s = sin(p_.alpha + x[0]), c = cos(p_.alpha + x[0]);
        const Scalar Xdot = x[2] + p_.L * c * x[1];
        return p_.k * x[0] / (p_.L * (s - p_.mu * Xdot * c));
    }

    template <class Scalar>
    void operator()(const std::array<Scalar, dim>& x, std::array<Scalar, dim>& dxdt, double t) const {
        using std::cos;
        using std::sin;
        const Scalar s = sin(p_.alpha + x[0]), c = cos(p_.alpha + x[0]);
        const Scalar Xdot = x[2] + p_.L * c * x[1];
        const Scalar N = p_.k * x[0] / (p_.L * (s - p_.mu * Xdot * c));
        const double F = p_.m_e_e * p_.Omega * p_.Omega * std::sin(p_.Omega * t);
        dxdt[0] = x[1];
        dxdt[1] = -((N - p_.M * p_.g + F) / p_.M + p_.L * c * x[1] * x[1]) / (p_.L * s);
        dxdt[2] = -p_.mu * N * Xdot / p_.M;
    }

    double normal_force(const State& x, double) const { return contact_force(x) / (p_.M * p_.g); }
    double period() const { return kTwoPi / p_.Omega; }
    const PhysicalParams& params() const { return p_; }
    std::string describe() const;

    // Rest state of the unforced robot: k phi = M g L sin(alpha + phi), at rest.
    State rest_state() const;

private:
    PhysicalParams p_;
};

// Rest state of the unforced normalized model: theta = S(theta), y = w = 0
// (theta = 1 exactly when eps = 0).
std::array<double, 3> forced_rest_state(const NormalizedParams& p);

// The shooting solver (numerics/periodic_orbit.h) for these systems, instantiated in ode_systems.cpp.
extern template PeriodicOrbit<2> find_periodic_orbit(const NGivenSystem&, const NGivenSystem::State&,
                                                     const ShootingOptions&);
extern template PeriodicOrbit<3> find_periodic_orbit(const ForcedSystem&, const ForcedSystem::State&,
                                                     const ShootingOptions&);
extern template PeriodicOrbit<3> find_periodic_orbit(const DimensionalSystem&, const DimensionalSystem::State&,
                                                     const ShootingOptions&);

}  // namespace bristlebot
