// Resonant models (issue 22): unknown constants fixed by solvability
// (Lindstedt-Poincare). The expected values are independent of the engine:
//  - van der Pol, omega(eps) = 1 - eps^2/16 + 17 eps^4/3072 + 35 eps^6/884736 + ...
//    (omega_2 and the order-1 correction of x by hand below; omega_4, omega_6
//    as tabulated by Andersen & Geer, SIAM J. Appl. Math. 42 (1982) 678-693,
//    and in Nayfeh, Perturbation Methods (1973), 4.1.5 for omega_2, omega_4);
//  - Mathieu a_1(q) = 1 + q - q^2/8 - q^3/64 - q^4/1536 + 11 q^5/36864 + ...
//    (DLMF 28.6.1), and, as a second method inside the test, the same
//    coefficients to high order from the continued fraction of DLMF 28.6
//    (the three-term recurrence 28.4.7 for ce_1: (a - 1 - q) A_1 = q A_3,
//    (a - m^2) A_m = q (A_(m-2) + A_(m+2)), m = 3, 5, ...), expanded in exact
//    rational power series here;
//  - the independent residual check (check/residual_check.h) on every series.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "check/residual_check.h"
#include "engine/derivation.h"
#include "model/model.h"

#include <ginac/ginac.h>

#include <memory>
#include <string>
#include <vector>

using namespace bristlebot;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

std::shared_ptr<const Model> gallery(const std::string& name) {
    return std::make_shared<const Model>(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/" + name + ".model"));
}

Derivation derived(const std::shared_ptr<const Model>& m, int order, RingKind ring = RingKind::Automatic,
                   const std::string& at = "") {
    DerivationOptions o;
    o.order = order;
    o.ring = ring;
    o.reversal = false;
    return derive(m, ParameterPoint::parse(at, *m), o);
}

bool equal(const ex& a, const ex& b) { return GiNaC::normal(a - b).is_zero(); }

// Truncated power series with exact rational coefficients c[0..N).
using Series = std::vector<numeric>;
Series inverse(const Series& a) {  // a[0] != 0
    Series r(a.size(), 0);
    r[0] = 1 / a[0];
    for (std::size_t n = 1; n < a.size(); ++n) {
        numeric s = 0;
        for (std::size_t i = 1; i <= n; ++i) s += a[i] * r[n - i];
        r[n] = -s / a[0];
    }
    return r;
}

// a_1(q) from the continued fraction of DLMF 28.6 (from 28.4.7):
//   a = 1 + q + q^2 / (a - 9 - q^2 / (a - 25 - q^2 / (a - 49 - ...)))
// (q A_3/A_1 = a - 1 - q and A_m/A_(m-2) = q/(a - m^2 - q A_(m+2)/A_m)),
// iterated as a fixed point in exact truncated series: each pass fixes at
// least one more coefficient, and a depth of N levels is exact through q^(2N).
Series mathieu_a1_continued_fraction(std::size_t N) {
    Series a(N, 0);
    a[0] = 1;
    const std::size_t depth = N / 2 + 2;
    for (std::size_t pass = 0; pass < N + 1; ++pass) {
        Series tail(N, 0);  // the innermost level: 0
        for (std::size_t level = depth; level >= 1; --level) {
            const long m = 2 * static_cast<long>(level) + 1;
            Series d = a;
            d[0] -= m * m;
            for (std::size_t i = 0; i < N; ++i) d[i] -= tail[i];
            // q^2 / d
            const Series inv = inverse(d);
            Series next(N, 0);
            for (std::size_t i = 0; i + 2 < N; ++i) next[i + 2] = inv[i];
            tail = next;
        }
        Series updated(N, 0);
        updated[0] = 1;
        if (N > 1) updated[1] = 1;
        for (std::size_t i = 0; i < N; ++i) updated[i] += tail[i];
        a = updated;
    }
    return a;
}

}  // namespace

TEST_CASE("van_der_pol_frequency") {
    const auto m = gallery("van_der_pol");
    const Derivation d = derived(m, 6);
    REQUIRE(d.constants.count("omega"));
    const auto& w = d.constants.at("omega");
    REQUIRE(w.size() == 7);
    CHECK(equal(w[0], 1));
    CHECK(equal(w[1], 0));
    CHECK(equal(w[2], numeric(-1, 16)));  // by hand: the cos(tau) condition of order 2
    CHECK(equal(w[3], 0));
    CHECK(equal(w[4], numeric(17, 3072)));
    CHECK(equal(w[5], 0));
    CHECK(equal(w[6], numeric(35, 884736)));
    // Order 1 by hand: x_1'' + x_1 = (1 - x_0^2) x_0' = 2 sin(3 tau), so the
    // non-kernel part of x_1 is -sin(3 tau)/4; the sin(tau) part is 0 (the
    // normalization); the cos(tau) part, fixed at order 2, is 0 too (the sin(tau)
    // condition of order 2 reads 2 a_1 = 0, x_0 = 2 cos tau being even in -eps).
    CHECK(equal(d.sin_coefficient("x", 1, 3), numeric(-1, 4)));
    CHECK(equal(d.cos_coefficient("x", 1, 3), 0));
    CHECK(equal(d.sin_coefficient("x", 1, 1), 0));
    CHECK(equal(d.cos_coefficient("x", 1, 1), 0));
    CHECK(equal(d.cos_coefficient("x", 0, 1), 2));
    for (int j = 0; j <= 6; ++j) CHECK(equal(d.sin_coefficient("x", j, 1), 0));  // the normalization, every order
    const ResidualReport r = check_residual(d);
    CHECK_MESSAGE(r.ok, r.failure);
}

TEST_CASE("mathieu_a1_dlmf") {
    const auto m = gallery("mathieu");
    const Derivation d = derived(m, 5);
    const auto& a = d.constants.at("a");
    // DLMF 28.6.1
    const std::vector<numeric> dlmf{1, 1, numeric(-1, 8), numeric(-1, 64), numeric(-1, 1536), numeric(11, 36864)};
    for (std::size_t j = 0; j < dlmf.size(); ++j) CHECK_MESSAGE(equal(a[j], dlmf[j]), "a_" << j << " = " << a[j]);
    // ce_1 is even: no sin(tau) at any order (fixed by solvability, not normalized).
    for (int j = 0; j <= 5; ++j) CHECK(equal(d.sin_coefficient("w", j, 1), 0));
    const ResidualReport r = check_residual(d);
    CHECK_MESSAGE(r.ok, r.failure);
}

TEST_CASE("mathieu_a1_continued_fraction") {
    const int K = 24;
    const Derivation d = derived(gallery("mathieu"), K);
    const Series cf = mathieu_a1_continued_fraction(K + 1);
    const auto& a = d.constants.at("a");
    for (int j = 0; j <= K; ++j) CHECK_MESSAGE(equal(a[j], cf[j]), "a_" << j << ": " << a[j] << " vs " << cf[j]);
}

TEST_CASE("rings_agree") {
    // The floating rings against the exact one (the same solve, rounded).
    const auto m = gallery("van_der_pol");
    const Derivation exact = derived(m, 8);
    const Derivation dbl = derived(m, 8, RingKind::Double);
    for (int j = 0; j <= 8; ++j) {
        const double e = exact.value(exact.constants.at("omega")[j]);
        const double f = dbl.value(dbl.constants.at("omega")[j]);
        CHECK(std::abs(e - f) <= 1e-12 * (1 + std::abs(e)));
    }
    const Derivation symbolic = derived(m, 6, RingKind::Symbolic);
    for (int j = 0; j <= 6; ++j) CHECK(equal(symbolic.constants.at("omega")[j], exact.constants.at("omega")[j]));
}
