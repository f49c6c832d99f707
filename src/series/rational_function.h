// RationalFunction: an exact element of Q(i)(parameters) written as
//   (re + i im) / prod_i basis.factor(i)^den[i]
// with re, im real Polynomials (FLINT fmpq_mpoly). The representation is
// closed under +, -, * without any polynomial gcd (see DenominatorBasis);
// the only normalization is exact division by basis factors, done for
// each solved coefficient and when a result is reported (canonical()).
// The Gaussian numerator is a pair of real polynomials: most coefficients
// of the bristle-bot's series are purely real or purely imaginary, so a
// product is then one real product, and at worst four.
#pragma once

#include "series/denominator_basis.h"

#include <ginac/ginac.h>

#include <vector>

namespace bristlebot {

class RationalFunction {
public:
    RationalFunction() = default;
    RationalFunction(Polynomial re, Polynomial im, std::vector<unsigned> den, DenominatorBasis* basis)
        : re_(std::move(re)), im_(std::move(im)), den_(std::move(den)), basis_(basis) {}
    // A rational number.
    RationalFunction(const cln::cl_RA& number, DenominatorBasis* basis);

    // A constant rational function of the parameters (any GiNaC expression
    // that normal() turns into a ratio of polynomials).
    static RationalFunction from_ex(const GiNaC::ex& e, DenominatorBasis& basis);

    bool is_zero() const { return re_.is_zero() && im_.is_zero(); }
    GiNaC::ex numerator() const;
    const std::vector<unsigned>& denominator_exponents() const { return den_; }
    DenominatorBasis* basis() const { return basis_; }
    const Polynomial& real_numerator() const { return re_; }
    const Polynomial& imaginary_numerator() const { return im_; }

    RationalFunction conj() const;
    RationalFunction real_part() const;
    RationalFunction imag_part() const;
    RationalFunction times(long number) const;
    // times (i k)^m, the Fourier image of d^m/dtau^m.
    RationalFunction times_ik_power(long k, int m) const;

    // Numerator and denominator cancelled by exact division by each basis
    // factor, so equal functions print equally.
    RationalFunction canonical() const;
    GiNaC::ex denominator() const;
    GiNaC::ex to_ex() const;

    friend RationalFunction operator+(const RationalFunction& a, const RationalFunction& b);
    friend RationalFunction operator-(const RationalFunction& a, const RationalFunction& b);
    friend RationalFunction operator*(const RationalFunction& a, const RationalFunction& b);
    friend RationalFunction operator-(const RationalFunction& a);

private:
    Polynomial re_, im_;
    std::vector<unsigned> den_;
    DenominatorBasis* basis_ = nullptr;
};

}  // namespace bristlebot
