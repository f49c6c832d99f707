// Estimators of the radius of convergence of a power series sum b_n x^n
// from its first coefficients, converted to the small parameter eta
// (x = eta^stride, see coefficient_sequence.h). Each is evaluated on the
// first n + 1 coefficients for several n up to N; the spread of the last
// estimates as n grows is the error estimate ("settling").
//
//  root test      log|b_m| = c0 - m log R + g log m fitted (least squares)
//                 to the upper envelope of |b_m| on m in [n/2, n]: the
//                 Cauchy-Hadamard limit with the algebraic prefactor m^g of a
//                 Darboux singularity fitted out, so that the error is not
//                 O(log n / n) as for |b_n|^(-1/n) itself.
//  Domb-Sykes     b_m/b_{m-1} = (1/R_x)(1 + g/m): a straight line in 1/m for a
//                 real singularity nearest (ratios of one sign); extrapolated
//                 to 1/m -> 0. If the ratios change sign the nearest
//                 singularities are a complex pair x*, conj(x*), and the
//                 Mercer-Roberts variant is used instead:
//                 B_m^2 = (b_{m+1} b_{m-1} - b_m^2)/(b_m b_{m-2} - b_{m-1}^2)
//                 -> 1/|x*|^2, B_m linear in 1/m, extrapolated likewise.
//  Pade           the nearest pole of the near-diagonal Pade approximants
//                 that is stable: present, within 1%, in at least two other
//                 approximants of neighbouring orders, and not a Froissart
//                 doublet (a zero of the same approximant within 1e-4 relative).
#pragma once

#include "resum/coefficient_sequence.h"

#include <string>
#include <vector>

namespace bristlebot::resum {

struct RadiusEstimate {
    std::string method;
    bool ok = false;
    double radius = 0;                            // in eta
    double error = 0;                             // settling of the estimate as the order grows
    std::vector<std::pair<int, double>> history;  // (order in eta, radius estimate)
    std::string note;                             // why not ok, or which variant ran
};

// Minimum number of coefficients b_0..b_N every estimator needs.
constexpr int kMinCoefficients = 12;

RadiusEstimate root_test(const CoefficientSequence& s);
RadiusEstimate domb_sykes(const CoefficientSequence& s);
// Nearest stable Pade pole; with several sequences (one function sampled
// at several tau), the smallest over them.
RadiusEstimate pade_pole(const std::vector<CoefficientSequence>& samples);

}  // namespace bristlebot::resum
