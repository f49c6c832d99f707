// ScaledGaussian::reduced (src/series/scaled_gaussian.h): the basis factors
// common to re and im leave the stored denominator, and the value stays the
// same. The values are written down by hand: (7/10)(10/3) = 7/3 over the
// stored denominator 10*3, (2/15 + 4i/15)(5/2) = 1/3 + 2i/3 over 15*2.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "series/scaled_gaussian.h"
#include "support/checks.h"

#include <cln/complex.h>
#include <cln/rational.h>
#include <flint/fmpz.h>

#include <string>

using bristlebot::IntegerBasis;
using bristlebot::ScaledGaussian;
using bristlebot::testing::check;

namespace {
long stored_denominator(const ScaledGaussian& x) {
    fmpz_t d;
    fmpz_init(d);
    x.stored_denominator(d);
    const long v = fmpz_get_si(d);
    fmpz_clear(d);
    return v;
}
cln::cl_N gaussian(long re_p, long re_q, long im_p, long im_q) {
    return cln::complex(cln::cl_RA(re_p) / cln::cl_RA(re_q), cln::cl_RA(im_p) / cln::cl_RA(im_q));
}
}  // namespace

TEST_CASE("reduced") {
    IntegerBasis basis;
    const ScaledGaussian a = ScaledGaussian::from_number(gaussian(7, 10, 0, 1), basis);
    const ScaledGaussian b = ScaledGaussian::from_number(gaussian(10, 3, 0, 1), basis);
    const ScaledGaussian product = a * b;
    check(stored_denominator(product) == 30, "(7/10)(10/3) before reduction",
          std::to_string(stored_denominator(product)));
    const ScaledGaussian r = product.reduced();
    check(stored_denominator(r) == 3, "(7/10)(10/3) reduced: 7/3 over 3", std::to_string(stored_denominator(r)));
    check(r.to_number() == gaussian(7, 3, 0, 1), "(7/10)(10/3) = 7/3", "");

    const ScaledGaussian c = ScaledGaussian::from_number(gaussian(2, 15, 4, 15), basis);
    const ScaledGaussian d = ScaledGaussian::from_number(gaussian(5, 2, 0, 1), basis);
    const ScaledGaussian z = (c * d).reduced();
    check(stored_denominator(z) == 3, "(2/15 + 4i/15)(5/2) reduced over 3", std::to_string(stored_denominator(z)));
    check(z.to_number() == gaussian(1, 3, 2, 3), "(2/15 + 4i/15)(5/2) = 1/3 + 2i/3", "");

    // Nothing to cancel: 1/3 + i/5 over 15 stays over 15, and a sum with a
    // reduced value equals the sum of the values.
    const ScaledGaussian e = ScaledGaussian::from_number(gaussian(1, 3, 1, 5), basis);
    check(stored_denominator(e.reduced()) == 15, "1/3 + i/5 keeps its denominator 15", "");
    check((e.reduced() + z).to_number() == gaussian(2, 3, 13, 15), "(1/3 + i/5) + (1/3 + 2i/3) = 2/3 + 13i/15", "");
    check(ScaledGaussian().reduced().is_zero(), "zero reduces to zero", "");
}
