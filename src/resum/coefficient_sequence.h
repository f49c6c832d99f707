// CoefficientSequence: the Taylor coefficients b_0..b_N of one scalar
// function of the small parameter eta, written as a series in x = eta^s
// (s = 2 for an even function such as the mean velocity of the
// bristle-bot, whose odd coefficients vanish by the parity symmetry
// tau -> tau + pi, eta -> -eta; s = 1 otherwise). A radius of convergence
// R_x in x is R_x^(1/s) in eta. Values are long double (the 50-digit ring
// is rounded to 64-bit mantissas, which the estimators and Pade need).
#pragma once

#include "engine/derivation.h"

#include <string>
#include <vector>

namespace bristlebot::resum {

struct CoefficientSequence {
    std::string name;            // "mean(w)", "theta(tau=0.785)", "max_k |theta_j^k|"
    int stride = 1;              // x = eta^stride
    std::vector<long double> b;  // coefficient of x^n, n = 0..N
    // sum_n b_n x^n at x = eta^stride, first terms..n_max
    long double partial_sum(long double eta, std::size_t n_max) const;
};

// Decimal value of an exact or floating GiNaC number, to long double.
long double to_long_double(const GiNaC::ex& e);

// mean(velocity_j), j = 0..K; stride 2 if every odd coefficient is
// negligible against the even ones (relative 1e-30), else 1.
CoefficientSequence mean_sequence(const Derivation& d);
// The coefficients c_j of a resonant model's unknown constant `name` (a
// frequency, a characteristic value), in eta^2 when the odd ones vanish.
CoefficientSequence constant_sequence(const Derivation& d, const std::string& name);
// x_j(tau) = sum_k (cos_k cos k tau + sin_k sin k tau) at a fixed tau.
CoefficientSequence point_sequence(const Derivation& d, const std::string& series, long double tau);
// max over harmonics k of |x_j^k| = sqrt(cos_k^2 + sin_k^2): a majorant
// sequence with the radius of the whole function (up to subexponential factors).
CoefficientSequence harmonic_max_sequence(const Derivation& d, const std::string& series);

}  // namespace bristlebot::resum
