// RationalFunction: an exact element of Q(i)(parameters) written as
//   numerator / prod_i basis.factor(i)^den[i]
// with the numerator a SparsePolynomial. The representation is closed
// under +, -, * without any polynomial gcd (see DenominatorBasis); the
// only normalization is exact division by basis factors, done once when a
// result is reported (canonical()).
#pragma once

#include "series/denominator_basis.h"

#include <ginac/ginac.h>

#include <vector>

namespace bristlebot {

class RationalFunction {
public:
    RationalFunction() = default;
    RationalFunction(SparsePolynomial numerator, std::vector<unsigned> den, DenominatorBasis* basis)
        : num_(std::move(numerator)), den_(std::move(den)), basis_(basis) {}
    // A rational number.
    RationalFunction(const cln::cl_N& number, DenominatorBasis* basis) : num_(number), basis_(basis) {}

    // A constant rational function of the parameters (any GiNaC expression
    // that normal() turns into a ratio of polynomials).
    static RationalFunction from_ex(const GiNaC::ex& e, DenominatorBasis& basis);

    bool is_zero() const { return num_.is_zero(); }
    GiNaC::ex numerator() const;
    const std::vector<unsigned>& denominator_exponents() const { return den_; }
    DenominatorBasis* basis() const { return basis_; }

    RationalFunction conj() const;
    RationalFunction real_part() const;
    RationalFunction imag_part() const;
    RationalFunction times(const cln::cl_N& number) const;

    // Numerator and denominator cancelled by exact division by each basis
    // factor, so equal functions print equally.
    RationalFunction canonical() const;
    GiNaC::ex denominator() const;
    GiNaC::ex to_ex() const;
    // Terms in numerator and (expanded) denominator: the size measure used
    // in docs/benchmarks.md.
    std::size_t numerator_terms() const;

    friend RationalFunction operator+(const RationalFunction& a, const RationalFunction& b);
    friend RationalFunction operator-(const RationalFunction& a, const RationalFunction& b);
    friend RationalFunction operator*(const RationalFunction& a, const RationalFunction& b);
    friend RationalFunction operator-(const RationalFunction& a);

private:
    SparsePolynomial num_;
    std::vector<unsigned> den_;
    DenominatorBasis* basis_ = nullptr;
};

}  // namespace bristlebot
