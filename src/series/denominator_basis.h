// DenominatorBasis: the finite set of irreducible polynomials that may
// appear in a denominator during a derivation. Harmonic balance only ever
// divides by the (conjugate-multiplied) determinants of the per-harmonic
// linear operators and by the model's constant denominators, so they are
// registered once and a rational function is a numerator polynomial over a
// product of basis powers: adding and multiplying never needs a gcd.
#pragma once

#include "series/polynomial.h"

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace bristlebot {

class DenominatorBasis {
public:
    // Index of the irreducible polynomial p (registered on first use).
    // p must be expanded; p and -p name the same factor, the stored sign
    // is the first one seen.
    std::size_t index_of(const GiNaC::ex& p, bool& negated);

    std::size_t size() const { return factors_.size(); }
    const GiNaC::ex& factor(std::size_t i) const { return factors_[i]; }

    // factor(i)^e, expanded, cached.
    const GiNaC::ex& power(std::size_t i, unsigned e);
    // The same as a Polynomial over variables() (the factors are real).
    const Polynomial& polynomial_power(std::size_t i, unsigned e);
    VariableSet& variables() { return variables_; }

    // Splits a polynomial into a numeric unit and basis powers:
    // p = unit * prod factor(i)^exponent[i]. Used for constants only.
    GiNaC::ex factorize(const GiNaC::ex& p, std::vector<unsigned>& exponents);

private:
    std::vector<GiNaC::ex> factors_;
    std::map<GiNaC::ex, std::size_t, GiNaC::ex_is_less> lookup_;
    std::map<std::pair<std::size_t, unsigned>, GiNaC::ex> powers_;
    std::map<std::pair<std::size_t, unsigned>, Polynomial> polynomial_powers_;
    VariableSet variables_;
};

}  // namespace bristlebot
