// The perturbation series evaluated at a physical robot and drive frequency.
//
// Route: the forced model (derivations/bristlebot_forced.model, the paper's
// Appendix), whose small parameter is r0 with f = omega^2 r0 sin(tau) -- exactly
// how an eccentric-mass motor drives the robot, with r0 = m_e e k/(M^2 g L^2
// cos^2 a) independent of Omega. The engine orders eps = c r0^2; at a robot
// eps and r0 are both known, so c = eps/r0^2 is a number and the engine runs
// in double arithmetic at (lambda, omega, tan a, c) with xi = lambda omega^2.
// A term c^a r0^j of the series is eps^a r0^(j-2a): evaluating the r0-series
// at this c is the substitution c = eps/r0^2, exactly, no iteration.
//
//   vbar_K = eps L cos(a) Omega sum_{j<=K} r0^j mean(w_j)          [m/s]
//
// The reversal: the engine's omega_inv = 1 + r0^2 delta_2 + r0^4 delta_4 + ...
// (root of mean(w) in omega with xi = lambda omega^2 and lambda fixed).
// Physically lambda = Lambda/omega also moves with Omega; since r0^2 delta_2 =
// eps (2 tan^2 a - 1)/(2 tan a) does not depend on lambda, evaluating delta_4
// at lambda = Lambda (its value at omega = 1) changes the root only at O(r0^6).
//   Omega_inv = sqrt(k/M)/(L cos a) * omega_inv.
#pragma once

#include "engine/derivation.h"
#include "app/bristlebot/robot.h"

#include <memory>
#include <string>
#include <vector>

namespace bristlebot::physical {

struct SeriesAtPoint {
    double Omega = 0;             // [rad/s]
    NormalizedParams normalized;  // xi, lambda, omega, alpha, eps
    double r0 = 0, c = 0;         // c = eps / r0^2
    std::vector<double> mean_w;   // mean(w_j), j = 0..K (coefficient of r0^j at this c)
    double eta_leading = 0;       // r0/rho_omega: the tuned route's amplitude at leading order
    double min_n = 0;             // min over tau of n_K(tau) = sum_{j<=K} r0^j n_j(tau)
    double velocity_scale = 0;    // eps L cos(a) Omega [m/s]
    // |r0^K n_K| / |r0 n_1| (each the sum of its harmonics' amplitudes, K the
    // highest order with n_K != 0): >= 1 means the corrections grow, the
    // series is evaluated beyond its radius of convergence.
    double n_tail_ratio = 0;

    // vbar through r0^K [m/s].
    double vbar(int K) const;
};

// The value as bytes and back (exactly: the doubles' bits), to carry it
// from a worker process (see map_in_processes).
std::string series_bytes(const SeriesAtPoint& s);
SeriesAtPoint series_from_bytes(const std::string& bytes);

// GiNaC is not thread-safe: call from one thread only.
SeriesAtPoint series_at(const std::shared_ptr<const Model>& forced_model, const Robot& robot, double Omega, int order);

struct ReversalPrediction {
    double Omega_leading = 0;       // sqrt(k/M)/(L cos a)  [rad/s]
    double delta2 = 0, delta4 = 0;  // coefficients of r0^2, r0^4 in omega_inv (at c = eps/r0^2)
    double Omega_2 = 0;             // Omega_leading (1 + r0^2 delta_2)
    double Omega_4 = 0;             // Omega_leading (1 + r0^2 delta_2 + r0^4 delta_4)
    double r0 = 0, eps = 0;
};

// UsageError unless m is a forced-route model of the bristle-bot (what
// series_at and predict_reversal read).
void check_forced_model(const Model& m);

// NumericFailure if the predicted reversal frequency is not positive and finite.
ReversalPrediction predict_reversal(const std::shared_ptr<const Model>& forced_model, const Robot& robot);

}  // namespace bristlebot::physical
