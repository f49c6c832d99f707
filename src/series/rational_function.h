// RationalFunction: an exact element of Q(i)(parameters) written as
//   (re + i im) / prod_i basis.factor(i)^den[i]
// with re, im real Polynomials (FLINT fmpq_mpoly). The representation is
// closed under +, -, * without any polynomial gcd (see DenominatorBasis);
// the only normalization is exact division by basis factors, done for
// each solved coefficient and when a result is reported (canonical()).
// A sum is kept as its fractions until the value is needed (see parts_).
// The Gaussian numerator is a pair of real polynomials: most coefficients
// of the bristle-bot's series are purely real or purely imaginary, so a
// product is then one real product, and at worst four.
#pragma once

#include "series/denominator_basis.h"

#include <ginac/ginac.h>

#include <utility>
#include <vector>

namespace bristlebot {

// The argument of exp written as sum_i q_i m_i: q_i a nonzero rational, m_i
// a monomial of the parameters or 1 (the exact rings' exp(c) = prod_i
// exp(m_i)^(q_i), and the zero test's image of it).
std::vector<std::pair<GiNaC::numeric, GiNaC::ex>> exponent_terms(const GiNaC::ex& argument);

class RationalFunction {
public:
    RationalFunction() = default;
    RationalFunction(Polynomial re, Polynomial im, std::vector<unsigned> den, DenominatorBasis* basis);
    // A rational number.
    RationalFunction(const cln::cl_RA& number, DenominatorBasis* basis);

    // A constant rational function of the parameters (any GiNaC expression
    // that normal() turns into a ratio of polynomials).
    static RationalFunction from_ex(const GiNaC::ex& e, DenominatorBasis& basis);

    bool is_zero() const { return combined().is_zero(); }
    GiNaC::ex numerator() const;
    const std::vector<unsigned>& denominator_exponents() const { return combined().den; }
    DenominatorBasis* basis() const { return basis_; }
    const Polynomial& real_numerator() const { return combined().re; }
    const Polynomial& imaginary_numerator() const { return combined().im; }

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

    // Adds o's fractions to this sum: a fraction over a denominator already
    // present adds to that one's numerator; no lifting happens here.
    RationalFunction& operator+=(const RationalFunction& o);
    // The same, taking o's fractions over instead of copying them (a sum of
    // products adds temporaries; measured: -0.8 % instructions at K = 6).
    RationalFunction& operator+=(RationalFunction&& o);
    friend RationalFunction operator+(const RationalFunction& a, const RationalFunction& b);
    friend RationalFunction operator-(const RationalFunction& a, const RationalFunction& b);
    friend RationalFunction operator*(const RationalFunction& a, const RationalFunction& b);
    // x*y and its mirror, x*conj(y) (conj_second) or conj(x)*y, from the
    // same (at most four) real products; see ScaledGaussian.
    static std::pair<RationalFunction, RationalFunction> product_and_mirror(const RationalFunction& x,
                                                                            const RationalFunction& y,
                                                                            bool conj_second);
    friend RationalFunction operator-(const RationalFunction& a);

private:
    // (re + i im) / prod_i basis.factor(i)^den[i], den without trailing zeros.
    struct Fraction {
        Polynomial re, im;
        std::vector<unsigned> den;
        bool is_zero() const { return re.is_zero() && im.is_zero(); }
    };
    // The value is the sum of these fractions, at most one per denominator.
    // They are brought to their common denominator (each numerator lifted
    // once) only when the value is used otherwise than in a sum: a sum of
    // many products over different denominators, the engine's commonest
    // operation, then lifts each distinct denominator once instead of the
    // running total once per term. Not thread-safe (neither is GiNaC, which
    // the symbolic ring uses throughout).
    mutable std::vector<Fraction> parts_;
    DenominatorBasis* basis_ = nullptr;

    // parts_ combined into at most one fraction; returns it (a zero fraction
    // for the zero function).
    const Fraction& combined() const;
    static Fraction fraction_product(const Fraction& x, const Fraction& y);
    // f (const& or a temporary) added to the fraction over its denominator,
    // or appended.
    template <class F>
    void add_fraction(F&& f);
};

// True if the symbol s stands for exp(m) in the ring (to_ex substitutes
// exp(m) back for it).
bool is_exp_stand_in(const GiNaC::ex& s);

}  // namespace bristlebot
