// Parameters of the bristle-bot model and the paper's non-dimensionalization
// (Cicconofri & DeSimone, Sec. 3.1 with N* = M g):
//   eps    = M g L sin(a) / k            (phi = eps theta)
//   xi     = mu M g L^2 cos^2(a) Omega / k
//   lambda = mu g / Omega
//   omega  = Omega L cos(a) sqrt(M / k)
//   tau = Omega t,  v = eps L cos(a) Omega w,  f = F / (M g),  N = M g n.
// The forcing F = m_e e Omega^2 sin(Omega t) becomes f = omega^2 r0 sin(tau)
// with r0 = m_e e Omega^2 / (M g omega^2) = m_e e k / (M^2 g L^2 cos^2 a).
#pragma once

#include <array>
#include <string>

namespace bristlebot {

// Normalized parameters; alpha in (0, pi/2), eps >= 0, the rest > 0.
struct NormalizedParams {
    double xi = 1.0;
    double lambda = 1.0;
    double omega = 1.0;
    double alpha = 0.5;
    double eps = 0.0;
};

// SI parameters of the dimensional model, eqs (one)-(three).
struct PhysicalParams {
    double M = 5e-3;      // body mass [kg]
    double g = 9.81;      // gravity [m/s^2]
    double L = 1e-2;      // leg length [m]
    double alpha = 0.3;   // rest angle of the legs from the vertical [rad]
    double k = 1.5e-3;    // rotational spring stiffness [N m / rad]
    double mu = 1.0;      // viscous friction coefficient, friction = -mu N Xdot [s/m]
    double Omega = 60.0;  // drive angular frequency [rad/s]
    double m_e_e = 1e-6;  // eccentric mass times eccentricity [kg m]
};

NormalizedParams normalize(const PhysicalParams& p);
// r0 such that f(tau) = omega^2 r0 sin(tau).
double forcing_r0(const PhysicalParams& p);

// The inverse map. The normalized numbers (xi, lambda, omega, alpha, eps, r0)
// carry 5 independent ones (xi = lambda omega^2 identically); with the three
// reference scales M [kg], L [m], g [m/s^2] they determine the robot:
//   k = M g L sin(a)/eps,  Omega = omega sqrt(k/M)/(L cos a),
//   mu = lambda Omega/g,  m_e e = r0 M^2 g L^2 cos^2(a)/k.
// xi is not used; callers check xi = lambda omega^2 if xi comes from outside.
PhysicalParams denormalize(const NormalizedParams& n, double r0, double M, double L, double g);

// State maps between (phi, phidot [1/s], v [m/s]) and (theta, y = dtheta/dtau, w).
std::array<double, 3> to_normalized_state(const PhysicalParams& p, const std::array<double, 3>& phys);
std::array<double, 3> to_physical_state(const PhysicalParams& p, const std::array<double, 3>& norm);
// Body speed [m/s] corresponding to the normalized speed w.
double physical_velocity(const PhysicalParams& p, double w);

std::string describe(const NormalizedParams& p);
std::string describe(const PhysicalParams& p);

}  // namespace bristlebot
