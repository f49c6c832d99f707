// SparsePolynomial: a polynomial with exact complex rational coefficients
// in up to 8 variables, stored as sorted (monomial, coefficient) pairs with
// each monomial's exponents packed into one 128-bit key (16 bits per
// variable, the top bit of each field a guard that detects overflow).
// Multiplying monomials is one integer addition, which is why the
// numerators of RationalFunction use this instead of GiNaC's generic
// expand(): products of 10^3-term numerators dominate a symbolic run.
// Variables are numbered by a VariableSet shared by one derivation.
#pragma once

#include <cln/complex.h>
#include <ginac/ginac.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace bristlebot {

class VariableSet {
public:
    static constexpr std::size_t max_variables = 8;
    // Index of symbol s (registered on first use).
    std::size_t index_of(const GiNaC::ex& s);
    const GiNaC::ex& variable(std::size_t i) const { return vars_[i]; }
    std::size_t size() const { return vars_.size(); }

private:
    std::vector<GiNaC::ex> vars_;
};

class SparsePolynomial {
public:
    using Key = unsigned __int128;
    using Term = std::pair<Key, cln::cl_N>;

    SparsePolynomial() = default;
    explicit SparsePolynomial(const cln::cl_N& constant);
    // From an expanded polynomial in registered symbols (and numbers, I).
    static SparsePolynomial from_ex(const GiNaC::ex& expanded, VariableSet& vars);
    GiNaC::ex to_ex(const VariableSet& vars) const;

    bool is_zero() const { return terms_.empty(); }
    std::size_t size() const { return terms_.size(); }
    bool operator==(const SparsePolynomial& o) const;

    SparsePolynomial conj() const;
    SparsePolynomial real_part() const;
    SparsePolynomial imag_part() const;
    SparsePolynomial times(const cln::cl_N& c) const;

    // Exact division: true and q = a/b if b divides a (over Q(i)).
    // Long division in the lexicographic order of the packed keys; the
    // remainder is kept in an ordered map so each step costs O(|b| log |a|).
    static bool divide(const SparsePolynomial& a, const SparsePolynomial& b, SparsePolynomial& q);

    friend SparsePolynomial operator+(const SparsePolynomial& a, const SparsePolynomial& b);
    friend SparsePolynomial operator-(const SparsePolynomial& a);
    friend SparsePolynomial operator*(const SparsePolynomial& a, const SparsePolynomial& b);

private:
    std::vector<Term> terms_;  // sorted by key, no zero coefficients
};

}  // namespace bristlebot
