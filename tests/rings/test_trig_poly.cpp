// TrigPoly::add_product (src/series/trig_poly.h) against its specification,
// written out as the naive double loop over the nonzero harmonics p of a and
// q of b in increasing (p, q), each term added with Ring::add_mul alone (the
// mirror image as X_p conj(Y_q) or conj(X_p) Y_q). The product kernels
// (index lists, or the lattice p0 + s i of a parity-symmetric model) must
// reproduce it bit for bit in complex doubles, since every coefficient then
// sums the same rounded terms in the same order; with small integer values,
// where complex doubles are exact, both must also equal the convolution
// sum_{p + q = k} X_p Y_q over all integer harmonics (X_{-k} = conj(X_k)).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "series/rings.h"
#include "series/trig_poly.h"
#include "support/checks.h"

#include <complex>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using bristlebot::ComplexDoubleRing;
using bristlebot::testing::check;
using Poly = bristlebot::TrigPoly<ComplexDoubleRing>;
using C = std::complex<double>;

namespace {

// The harmonics `present` of a polynomial, X_0 real (the real trigonometric
// polynomials the engine forms), others complex.
Poly make(const std::vector<std::size_t>& present, std::mt19937_64& rng, bool integers) {
    std::uniform_real_distribution<double> real(-2.0, 2.0);
    std::uniform_int_distribution<int> small(-9, 9);
    auto value = [&] {
        double v = integers ? small(rng) : real(rng);
        return v == 0.0 ? 1.0 : v;
    };
    Poly p;
    for (const std::size_t k : present) p.grow_to(k) = k == 0 ? C(value(), 0.0) : C(value(), value());
    return p;
}

std::vector<C> specification(const Poly& a, const Poly& b, std::size_t limit) {
    const std::size_t full = a.size() + b.size() - 1;
    const std::size_t top = limit < full ? limit : full - 1;
    std::vector<C> c(top + 1, 0.0);
    for (std::size_t p = 0; p < a.size(); ++p)
        for (std::size_t q = 0; q < b.size(); ++q) {
            const C x = a[p], y = b[q];
            if (ComplexDoubleRing::is_zero(x) || ComplexDoubleRing::is_zero(y)) continue;
            if (p + q <= top) ComplexDoubleRing::add_mul(c[p + q], x, y);
            if (p == 0 || q == 0) continue;  // no mirror image
            if (q < p && p - q <= top) ComplexDoubleRing::add_mul(c[p - q], x, std::conj(y));
            if (q == p) ComplexDoubleRing::accumulate(c[0], 2.0 * (std::conj(x) * y).real());
            if (q > p && q - p <= top) ComplexDoubleRing::add_mul(c[q - p], std::conj(x), y);
        }
    return c;
}

// sum over all integer harmonics, exact for small integers.
std::vector<C> convolution(const Poly& a, const Poly& b, std::size_t top) {
    auto at = [](const Poly& x, long k) { return k >= 0 ? x[static_cast<std::size_t>(k)] : std::conj(x[static_cast<std::size_t>(-k)]); };
    std::vector<C> c(top + 1, 0.0);
    const long na = static_cast<long>(a.size()), nb = static_cast<long>(b.size());
    for (std::size_t k = 0; k <= top; ++k)
        for (long p = -na + 1; p < na; ++p) {
            const long q = static_cast<long>(k) - p;
            if (q > -nb && q < nb) c[k] += at(a, p) * at(b, q);
        }
    return c;
}

bool same_bits(const C& x, const C& y) { return std::memcmp(&x, &y, sizeof(C)) == 0; }

std::vector<std::size_t> lattice(std::size_t first, std::size_t step, std::size_t count) {
    std::vector<std::size_t> k;
    for (std::size_t i = 0; i < count; ++i) k.push_back(first + step * i);
    return k;
}

struct Case {
    std::string name;
    std::vector<std::size_t> a, b;
};

std::vector<Case> cases() {
    return {
        {"odd x odd (step 2)", lattice(1, 2, 12), lattice(1, 2, 9)},
        {"even x odd (step 2)", lattice(0, 2, 10), lattice(1, 2, 13)},
        {"even x even from 2", lattice(2, 2, 7), lattice(0, 2, 11)},
        {"dense (step 1)", lattice(0, 1, 15), lattice(3, 1, 8)},
        {"step 3, offsets 1 and 2", lattice(1, 3, 9), lattice(2, 3, 6)},
        {"one harmonic times a lattice", {5}, lattice(1, 2, 10)},
        {"a lattice times the mean", lattice(0, 2, 9), {0}},
        {"steps differ", lattice(1, 2, 8), lattice(0, 3, 6)},
        {"holes (index lists)", {0, 1, 3, 4, 9, 10, 15}, {1, 2, 6, 7, 8, 13}},
    };
}

}  // namespace

TEST_CASE("bit_identical_to_the_specification") {
    std::mt19937_64 rng(2025);
    for (const Case& c : cases())
        for (const std::size_t limit : {static_cast<std::size_t>(-1), std::size_t{0}, std::size_t{3}, std::size_t{8},
                                        std::size_t{17}, std::size_t{40}}) {
            const Poly a = make(c.a, rng, false), b = make(c.b, rng, false);
            Poly got;
            got.add_product(a, b, limit);
            const std::vector<C> want = specification(a, b, limit);
            std::string bad;
            for (std::size_t k = 0; k < want.size() && bad.empty(); ++k)
                if (!same_bits(got[k], want[k])) bad = "harmonic " + std::to_string(k);
            check(bad.empty() && got.size() == want.size(), c.name + ", limit " + std::to_string(limit),
                  bad.empty() ? "size " + std::to_string(got.size()) : bad + " differs");
        }
}

TEST_CASE("exact_convolution") {
    std::mt19937_64 rng(7);
    for (const Case& c : cases()) {
        const Poly a = make(c.a, rng, true), b = make(c.b, rng, true);
        Poly got;
        got.add_product(a, b);
        const std::vector<C> want = convolution(a, b, a.size() + b.size() - 2);
        std::string bad;
        for (std::size_t k = 0; k < want.size() && bad.empty(); ++k)
            if (got[k] != want[k]) bad = "harmonic " + std::to_string(k);
        check(bad.empty(), c.name, bad + " differs from the convolution");
    }
}
