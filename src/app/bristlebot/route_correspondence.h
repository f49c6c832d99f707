// RouteCorrespondence: the tuned route (small eta, eps = c eta^2, n an
// ansatz tuned so that f = omega^2 r0 sin(tau - Phi)) and the forced route
// (small r0, eps = c' r0^2, f = omega^2 r0 sin tau given) describe the same
// robot when the forced amplitude and phase are those the tuned route
// produces and eps is held fixed, c' r0^2 = c eta^2. With A(eta), B(eta)
// the cos and sin first harmonics of the tuned f divided by the forcing
// scale (omega^2), all forced-route variables are power series in eta:
//   r0 = R = sqrt(A^2 + B^2) = eta sqrt(Q),    Q = (A^2 + B^2)/eta^2,
//   c' = c eta^2 / R^2 = c / Q,
//   e^{-i Phi} = (B + i A) / R                 (f = omega^2 R sin(tau - Phi)).
// A forced-route harmonic x_F(tau) = Re(sum_j r0^j Z_j(c') e^{ik tau}) seen
// in the tuned route's time, x_F(tau - Phi), is then the eta-series
//   sum_j eta^j Q^((j-k)/2) P^k Z_j(c/Q),      P = (B + i A)/eta,
// which needs no square root because Z_j vanishes unless j = k (mod 2)
// (the symmetry r0 -> -r0, tau -> tau + pi). Exact through eta^K.
#pragma once

#include "engine/derivation.h"
#include "series/power_series.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace bristlebot {

class RouteCorrespondence {
public:
    // tuned: a derivation of a model with a forcing output and tuning;
    // forced: a derivation of the model with that force given. Parameters
    // are matched by name; `c` (the eps ordering constant) is the one that
    // differs between the routes.
    RouteCorrespondence(const Derivation& tuned, const Derivation& forced, const std::string& ordering_parameter = "c");

    int order() const { return K_; }
    // Q = (r0/eta)^2 and c' as series in eta (order K-1).
    const PowerSeries& amplitude_squared() const { return Q_; }
    const PowerSeries& ordering_parameter_forced() const { return c_forced_; }

    // The forced route's harmonic k of `name` (cos - i sin form, k >= 0),
    // delayed by Phi and written in eta: compare with tuned_harmonic().
    PowerSeries forced_harmonic(const std::string& name, int k) const;
    // The forced route's mean velocity series composed with r0(eta), c'(eta).
    PowerSeries forced_mean_velocity() const;
    // The tuned route's harmonic k of `name` (cos - i sin form) in eta.
    PowerSeries tuned_harmonic(const std::string& name, int k) const;
    PowerSeries tuned_mean_velocity() const;

private:
    const Derivation& tuned_;
    const Derivation& forced_;
    int K_;
    GiNaC::ex c_tuned_;
    GiNaC::symbol c_forced_symbol_;
    GiNaC::exmap forced_to_tuned_;  // parameter symbols by name, c -> c_forced_symbol_
    PowerSeries Q_, P_, c_forced_;
    PowerSeries in_eta(const std::vector<GiNaC::ex>& forced_coefficients, int k) const;
};

}  // namespace bristlebot
