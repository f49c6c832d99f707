// Quantities derived from the solved series, generic over the ring:
// the amplitude of a forcing's first harmonic as a series in the small
// parameter, and the reversion of that series. The reversal frequency,
// which needs Taylor expansion in a parameter, works on exact expressions.
#pragma once

#include "series/trig_poly.h"

#include <ginac/ginac.h>

#include <vector>

namespace bristlebot {

// Coefficients of a power series in the small parameter.
template <class Ring>
using Coefficients = std::vector<typename Ring::Elem>;

// sqrt(1 + u), u_0 = 0, to the length of u: s^2 = 1 + u term by term.
template <class Ring>
Coefficients<Ring> sqrt_one_plus(const Ring& ring, const Coefficients<Ring>& u) {
    Coefficients<Ring> s(u.size(), Ring::zero());
    if (s.empty()) return s;
    s[0] = ring.rational(1, 1);
    const auto half = ring.rational(1, 2);
    for (std::size_t m = 1; m < u.size(); ++m) {
        auto acc = u[m];
        for (std::size_t i = 1; i < m; ++i) acc = acc - s[i] * s[m - i];
        s[m] = half * acc;
    }
    return s;
}

// Inverse of z = x + g_2 x^2 + g_3 x^3 + ... : x = z + e_2 z^2 + ...,
// coefficients 0..size-1 (g[0] = 0, g[1] = 1).
template <class Ring>
Coefficients<Ring> revert_series(const Ring& ring, const Coefficients<Ring>& g) {
    const std::size_t n = g.size();
    Coefficients<Ring> e(n, Ring::zero());
    if (n < 2) return e;
    e[1] = ring.rational(1, 1);
    // pw[i][m]: coefficient m of e(z)^i. Coefficient m of e^i (i >= 2) needs
    // only e_1..e_{m-1}, so e_m follows from the vanishing of coefficient m
    // of sum_i g_i e^i, in which e_m appears only through i = 1.
    std::vector<Coefficients<Ring>> pw(n, Coefficients<Ring>(n, Ring::zero()));
    pw[1][1] = e[1];
    for (std::size_t m = 2; m < n; ++m) {
        auto acc = Ring::zero();
        for (std::size_t i = 2; i <= m; ++i) {
            auto c = Ring::zero();
            for (std::size_t a = i - 1; a + 1 <= m; ++a)
                if (!Ring::is_zero(pw[i - 1][a]) && !Ring::is_zero(e[m - a])) c = c + pw[i - 1][a] * e[m - a];
            pw[i][m] = c;
            if (!Ring::is_zero(g[i]) && !Ring::is_zero(c)) acc = acc + g[i] * c;
        }
        e[m] = Ring::zero() - acc;
        pw[1][m] = e[m];
    }
    return e;
}

// The root near `at` of sum_j small^j v_j(p) = 0 as a series in the small
// parameter, v_j = numerator_j / denominator_j exact in p (and possibly
// other symbols). Returns the coefficients 0..(K - L), L the leading order
// of the velocity; throws if v_L(at) != 0.
std::vector<GiNaC::ex> reversal_series(const std::vector<std::pair<GiNaC::ex, GiNaC::ex>>& velocity,
                                       const GiNaC::symbol& p, const GiNaC::ex& at);
// The same from the Taylor coefficients about p = at of each v_j:
// velocity_taylor[j][q], needed for q <= K - j (shorter lists are padded
// with zeros; the slope of the leading v_L is always needed).
std::vector<GiNaC::ex> reversal_series(const std::vector<std::vector<GiNaC::ex>>& velocity_taylor, const GiNaC::ex& at);

}  // namespace bristlebot
