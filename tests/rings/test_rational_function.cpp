// RationalFunction's sums of fractions over different denominators (issue 25,
// session 9): zero decisions of sums that cancel only across denominators,
// sums taken over by move, real parts, derivatives and products (with their
// mirrors) of such sums. Each value is compared with GiNaC's own rational
// arithmetic on the same closed form (normal() of the difference is 0), never
// with this code's output.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "series/rational_function.h"
#include "support/checks.h"

#include <ginac/ginac.h>

using namespace GiNaC;
using bristlebot::DenominatorBasis;
using bristlebot::Polynomial;
using bristlebot::RationalFunction;
using bristlebot::testing::check;

namespace {
const realsymbol s("s"), t("t");

struct Fixture {
    DenominatorBasis basis;
    std::size_t d1, d2;  // 1 + s^2, 2 + s t
    Fixture() {
        basis.variables().index_of(s);
        basis.variables().index_of(t);
        bool negated = false;
        d1 = basis.index_of(expand(1 + s * s), negated);
        d2 = basis.index_of(expand(2 + s * t), negated);
    }
    // (re + i im) / (d1^e1 d2^e2), kept as one fraction as written.
    RationalFunction fraction(const ex& re, const ex& im, unsigned e1, unsigned e2) {
        std::vector<unsigned> den(2, 0);
        den[d1] = e1;
        den[d2] = e2;
        return RationalFunction(Polynomial::from_ex(expand(re), basis.variables()),
                                Polynomial::from_ex(expand(im), basis.variables()), den, &basis);
    }
    static ex value(const ex& re, const ex& im, unsigned e1, unsigned e2) {
        return (re + I * im) / (pow(1 + s * s, e1) * pow(2 + s * t, e2));
    }
};

bool equal(const RationalFunction& x, const ex& want) { return normal(x.to_ex() - want).is_zero(); }
}  // namespace

TEST_CASE("sums_across_denominators") {
    Fixture f;
    // (1 + s^2)/(1 + s^2)^2 - 1/(1 + s^2) = 0: two nonzero fractions over
    // different denominators whose sum is 0.
    RationalFunction zero = f.fraction(1 + s * s, 0, 2, 0);
    zero += f.fraction(-1, 0, 1, 0);
    check(zero.is_zero(), "(1+s^2)/(1+s^2)^2 - 1/(1+s^2) is 0");
    // The same with the imaginary parts cancelling and the real parts not.
    RationalFunction imaginary = f.fraction(s, t * (1 + s * s) * (2 + s * t), 1, 1);
    imaginary += f.fraction(1, -t, 0, 0);
    check(!imaginary.is_zero(), "s/((1+s^2)(2+st)) + 1 (imaginary parts cancel) is not 0");
    check(equal(imaginary, s / ((1 + s * s) * (2 + s * t)) + 1), "its value is s/((1+s^2)(2+st)) + 1");
    RationalFunction real_zero = f.fraction(s * (1 + s * s), t, 2, 0);
    real_zero += f.fraction(-s, 0, 1, 0);
    check(!real_zero.is_zero(), "s(1+s^2)/(1+s^2)^2 - s/(1+s^2) + i t/(1+s^2)^2 (real parts cancel) is not 0");
    check(equal(real_zero, I * t / pow(1 + s * s, 2)), "its value is i t/(1+s^2)^2");
    // Nonzero, over three denominators.
    RationalFunction sum = f.fraction(1, 0, 1, 0);
    sum += f.fraction(s, 1, 0, 2);
    sum += f.fraction(t * t, s, 2, 1);
    const ex want = Fixture::value(1, 0, 1, 0) + Fixture::value(s, 1, 0, 2) + Fixture::value(t * t, s, 2, 1);
    check(!sum.is_zero(), "1/(1+s^2) + (s+i)/(2+st)^2 + (t^2+is)/((1+s^2)^2(2+st)) is not 0");
    check(equal(sum, want), "its value");
    // Four fractions over two denominators, two of them cancelling.
    RationalFunction three = f.fraction(2 + s * t, 0, 1, 1);  // 1/(1+s^2)
    three += f.fraction(-(1 + s * s), 0, 1, 1);               // -1/(2+st)
    three += f.fraction((1 + s * s) * (2 + s * t), 0, 2, 2);  // 1/((1+s^2)(2+st))
    three += f.fraction(-1, 0, 1, 1);                         // -1/((1+s^2)(2+st))
    check(equal(three, 1 / (1 + s * s) - 1 / (2 + s * t)), "a sum of four fractions, two cancelling");
    RationalFunction back = three;
    back += f.fraction(-1, 0, 1, 0);
    back += f.fraction(1, 0, 0, 1);
    check(back.is_zero(), "1/(1+s^2) - 1/(2+st) - 1/(1+s^2) + 1/(2+st) written over mixed denominators is 0");
}

TEST_CASE("fraction_by_fraction") {
    Fixture f;
    RationalFunction x = f.fraction(s, t, 1, 0);
    x += f.fraction(1, s * t, 0, 1);
    const ex xv = Fixture::value(s, t, 1, 0) + Fixture::value(1, s * t, 0, 1);
    RationalFunction y = f.fraction(t, 2, 1, 1);
    const ex yv = Fixture::value(t, 2, 1, 1);
    check(equal(x.real_part(), s / (1 + s * s) + 1 / (2 + s * t)), "real part of a sum of two fractions");
    check(equal(x.imag_part(), t / (1 + s * s) + s * t / (2 + s * t)), "imaginary part of a sum of two fractions");
    // (i k)^m x for k = 3, m = 1..4: x times 3i, -9, -27i, 81.
    const ex ik[] = {3 * I, -9, -27 * I, 81};
    for (int m = 1; m <= 4; ++m)
        check(equal(x.times_ik_power(3, m), expand(ik[m - 1] * xv)), "x (3i)^" + std::to_string(m));
    check(x.times_ik_power(0, 2).is_zero(), "x (0 i)^2 = 0");
    // A sum times one fraction and its mirror, both ways round, and two sums.
    auto [p, q] = RationalFunction::product_and_mirror(x, y, true);
    check(equal(p, xv * yv), "x y, x a sum");
    check(equal(q, xv * yv.conjugate()), "x conj(y), x a sum");
    auto [p2, q2] = RationalFunction::product_and_mirror(y, x, false);
    check(equal(p2, xv * yv), "y x, x a sum");
    check(equal(q2, yv.conjugate() * xv), "conj(y) x, x a sum");
    RationalFunction z = y;
    z += f.fraction(s * s, 0, 2, 0);
    const ex zv = yv + Fixture::value(s * s, 0, 2, 0);
    auto [p3, q3] = RationalFunction::product_and_mirror(x, z, true);
    check(equal(p3, xv * zv), "x z, both sums");
    check(equal(q3, xv * zv.conjugate()), "x conj(z), both sums");
    // Moving a sum into another keeps its value.
    RationalFunction moved = x;
    RationalFunction w = z;
    moved += std::move(w);
    check(equal(moved, xv + zv), "x + z by move");
}
