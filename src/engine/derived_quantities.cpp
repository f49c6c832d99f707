#include "engine/derived_quantities.h"
#include "base/errors.h"

#include <stdexcept>

namespace bristlebot {

using namespace GiNaC;

namespace {
// Taylor coefficients 0..P of the polynomial q in p about p = at.
std::vector<ex> taylor(const ex& q, const symbol& p, const ex& at, std::size_t P) {
    std::vector<ex> c;
    ex d = q;
    numeric factorial = 1;
    for (std::size_t i = 0; i <= P; ++i) {
        if (i > 0) {
            d = d.diff(p);
            factorial *= numeric(static_cast<long>(i));
        }
        c.push_back(expand(d.subs(p == at)) / factorial);
    }
    return c;
}
}  // namespace

std::vector<ex> reversal_series(const std::vector<std::pair<ex, ex>>& velocity, const symbol& p, const ex& at) {
    std::size_t L = 0;
    while (L < velocity.size() && velocity[L].first.is_zero()) ++L;
    if (L == velocity.size()) return {};
    const std::size_t P = velocity.size() - 1 - L;
    const std::size_t Q = std::max<std::size_t>(P, 1);  // the root's slope is always needed
    std::vector<std::vector<ex>> T(velocity.size());
    for (std::size_t i = 0; i <= P; ++i) {
        const auto num = taylor(velocity[L + i].first, p, at, Q);
        const auto den = taylor(velocity[L + i].second, p, at, Q);
        if (den[0].is_zero()) throw ModelError("velocity is singular at the reversal point");
        std::vector<ex>& quotient = T[L + i];
        for (std::size_t q = 0; q <= Q; ++q) {
            ex acc = num[q];
            for (std::size_t l = 1; l <= q; ++l) acc -= den[l] * quotient[q - l];
            quotient.push_back(normal(acc / den[0]));
        }
    }
    return reversal_series(T, at);
}

std::vector<ex> reversal_series(const std::vector<std::vector<ex>>& velocity_taylor, const ex& at) {
    auto zero_series = [](const std::vector<ex>& c) {
        for (const ex& x : c)
            if (!x.is_zero()) return false;
        return true;
    };
    std::size_t L = 0;
    while (L < velocity_taylor.size() && zero_series(velocity_taylor[L])) ++L;
    if (L == velocity_taylor.size()) return {};
    const std::size_t P = velocity_taylor.size() - 1 - L;
    // T[i][q]: Taylor coefficient q of v_{L+i} about p = at (zero where not
    // given: only q <= P - i contributes below).
    auto T = [&](std::size_t i, std::size_t q) -> ex {
        const std::vector<ex>& c = velocity_taylor[L + i];
        return q < c.size() ? c[q] : ex(0);
    };
    if (!T(0, 0).is_zero()) throw ModelError("the leading velocity term does not vanish at the reversal point");
    if (T(0, 1).is_zero()) throw ModelError("the leading velocity term has a double root at the reversal point");
    // The root p = at + d(h), d = sum_{n>=1} delta_n h^n, of
    //   F(h, d) = sum_i h^i sum_q T(i, q) d^q.
    // pw[q][m] = [h^m] d^q. Coefficient n of F(h, d(h)) contains delta_n
    // only through T(0, 1) delta_n, and [h^n] d^q for q >= 2 needs only
    // delta_1..delta_(n-q+1): so each order costs O(n^2) products of the
    // coefficients (the earlier recomputation of F per order cost O(n^4)).
    auto simplify = [](const ex& e) { return is_a<numeric>(e) ? e : normal(e); };
    std::vector<ex> delta{at};
    std::vector<std::vector<ex>> pw(P + 1, std::vector<ex>(P + 1, ex(0)));
    pw[0][0] = 1;
    for (std::size_t n = 1; n <= P; ++n) {
        for (std::size_t q = 2; q <= n; ++q) {
            ex c = 0;
            for (std::size_t a = q - 1; a + 1 <= n; ++a)
                if (!pw[q - 1][a].is_zero() && !delta[n - a].is_zero()) c += pw[q - 1][a] * delta[n - a];
            pw[q][n] = simplify(c);
        }
        ex known = 0;
        for (std::size_t i = 0; i <= n; ++i)
            for (std::size_t q = 0; q + i <= n; ++q) {
                if (i == 0 && q == 1) continue;  // the unknown delta_n
                const ex& power = pw[q][n - i];
                if (power.is_zero()) continue;
                const ex t = T(i, q);
                if (!t.is_zero()) known += t * power;
            }
        delta.push_back(simplify(-known / T(0, 1)));
        pw[1][n] = delta[n];
    }
    return delta;
}

}  // namespace bristlebot
