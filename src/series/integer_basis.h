// IntegerBasis: a growing set of positive integers b_0, b_1, ... in which
// the denominators of one derivation at a rational point are written, as
// prod_i b_i^e_i. At such a point every denominator of the expansion is a
// product of the values of |det L(k)|^2 and of the model's constants, so
// after a few registrations the exponent vectors make +, -, * gcd-free
// (see ScaledGaussian, TruncatedSeries). Registered factors are divided out
// first, then primes below 200 (so that 1/2, 1/j share factors); what
// remains is registered as one new factor. The factors need not be prime
// or coprime: exponent vectors are a representation, not a factorization,
// and each value is reduced once when it is converted back.
#pragma once

#include <flint/fmpz.h>

#include <vector>

namespace bristlebot {

class IntegerBasis {
public:
    IntegerBasis() = default;
    ~IntegerBasis();
    IntegerBasis(const IntegerBasis&) = delete;
    IntegerBasis& operator=(const IntegerBasis&) = delete;

    // Exponents e with q = prod_i b_i^e[i] (q > 0; e without trailing zeros).
    std::vector<unsigned> factorize(const fmpz_t q);
    // b_i^e (cached).
    const fmpz* power(std::size_t i, unsigned e);
    // prod_i b_i^e[i]
    void value(fmpz_t out, const std::vector<unsigned>& e);
    // A value n / prod_i b_i^e[i] whose numerator's parts are all multiples of
    // `common` is cancelled: each e[i] > 0 is lowered while b_i divides
    // `common` (which is divided by it); `removed` = the product taken out,
    // by which the caller divides the numerator.
    void cancel(fmpz_t common, std::vector<unsigned>& e, fmpz_t removed);

private:
    std::size_t index_of(const fmpz_t f);
    std::vector<std::vector<fmpz*>> powers_;  // powers_[i][e], each heap-allocated and fmpz_init'ed
};

}  // namespace bristlebot
