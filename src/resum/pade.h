// Pade approximants P_L(x)/Q_M(x) of a power series sum b_n x^n:
// deg P <= L, deg Q <= M, Q(0) = 1, and Q(x) sum b_n x^n - P(x) = O(x^(L+M+1)).
// The denominator solves the M x M Toeplitz system
//   sum_{m=1..M} q_m b_{L+k-m} = -b_{L+k},  k = 1..M,
// here by column-pivoted QR in long double (Eigen). Its roots, the poles,
// come from the eigenvalues of the companion matrix of Q. Poles that are
// not artefacts of one approximant (Froissart doublets) reappear at the
// same place in neighbouring approximants: that is the stability test.
#pragma once

#include <complex>
#include <optional>
#include <vector>

namespace bristlebot::resum {

using Complex = std::complex<long double>;

class PadeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Pade {
    std::vector<long double> p, q;  // P and Q coefficients, q[0] = 1
    long double operator()(long double x) const;
    std::vector<Complex> poles() const;  // roots of Q
    std::vector<Complex> zeros() const;  // roots of P
};

// [L/M] from b_0..b_{L+M}; throws PadeError if the series is too short or
// the Toeplitz system is singular (relative reciprocal condition < 1e-17).
Pade pade(const std::vector<long double>& b, int L, int M);

// Roots of c_0 + c_1 x + ... + c_n x^n (trailing zeros dropped).
std::vector<Complex> polynomial_roots(const std::vector<long double>& c);

}  // namespace bristlebot::resum
