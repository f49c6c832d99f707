// TrigPoly<Ring>: a real trigonometric polynomial in tau,
//   x(tau) = sum_{k in Z} X_k e^{i k tau},   X_{-k} = conj(X_k),
// stored by its non-negative harmonics X_0..X_d (X_0 real). In the paper's
// notation x = sum_k (x^c_k cos k tau + x^s_k sin k tau) with
// X_k = (x^c_k - i x^s_k)/2 for k >= 1 and X_0 = x^c_0.
// The coefficient ring is a template parameter (exact rational functions,
// exact complex rationals, complex doubles, CLN floats): see rings.h.
#pragma once

#include "base/errors.h"

#include <algorithm>
#include <string>
#include <cstddef>
#include <vector>

namespace bristlebot {

template <class Ring>
class TrigPoly {
public:
    using Elem = typename Ring::Elem;

    TrigPoly() = default;
    explicit TrigPoly(std::size_t harmonics) : c_(harmonics, Ring::zero()) {}

    // Highest stored harmonic + 1 (trailing zeros may be stored).
    std::size_t size() const { return c_.size(); }
    bool empty() const { return c_.empty(); }

    // X_k for k >= 0; zero past the stored range (a reference to one shared
    // zero, so reads never copy).
    const Elem& operator[](std::size_t k) const { return k < c_.size() ? c_[k] : zero_element(); }
    // X_k within the stored range; InternalError past it (like std::vector::at).
    const Elem& at(std::size_t k) const { return c_.at(checked(k)); }
    Elem& at(std::size_t k) { return c_.at(checked(k)); }
    // X_k for writing: stores zero harmonics up to k first if needed.
    Elem& grow_to(std::size_t k) {
        if (k >= c_.size()) c_.resize(k + 1, Ring::zero());
        return c_[k];
    }

    bool is_zero() const {
        return std::all_of(c_.begin(), c_.end(), [](const Elem& e) { return Ring::is_zero(e); });
    }

    // Drops trailing zero harmonics so that products skip them.
    void trim() {
        while (!c_.empty() && Ring::is_zero(c_.back())) c_.pop_back();
    }

    TrigPoly& operator+=(const TrigPoly& o) {
        if (o.c_.size() > c_.size()) c_.resize(o.c_.size(), Ring::zero());
        for (std::size_t k = 0; k < o.c_.size(); ++k)
            if (!Ring::is_zero(o.c_[k])) Ring::accumulate(c_[k], o.c_[k]);
        return *this;
    }

    TrigPoly scaled(const Elem& s) const {
        TrigPoly r;
        if (Ring::is_zero(s)) return r;
        r.c_.reserve(c_.size());
        for (const Elem& e : c_) r.c_.push_back(Ring::is_zero(e) ? e : s * e);
        return r;
    }

    // m-th tau-derivative: X_k -> (i k)^m X_k.
    TrigPoly derivative(int m) const {
        if (m == 0) return *this;
        TrigPoly r(c_.size());
        for (std::size_t k = 1; k < c_.size(); ++k)
            if (!Ring::is_zero(c_[k])) r.c_[k] = Ring::times_ik_power(c_[k], static_cast<long>(k), m);
        r.trim();
        return r;
    }

    // Adds a*b to *this (Cauchy product over all integer harmonics, using
    // X_{-k} = conj(X_k)); this is the inner loop of the whole engine.
    // X_p Y_q lands on p + q and its mirror image on |p - q|: conj(X_p) Y_q
    // (q > p) or X_p conj(Y_q) (q < p); Ring::add_mul_mirror forms both from
    // the same four real products. Only nonzero harmonics are visited (a
    // parity-symmetric model fills every other one), in increasing (p, q),
    // so every coefficient sums its terms in the order of a dense double loop.
    void add_product(const TrigPoly& a, const TrigPoly& b) { add_product(a, b, static_cast<std::size_t>(-1)); }

    // The same, only the harmonics up to `limit` (the others are not formed).
    void add_product(const TrigPoly& a, const TrigPoly& b, std::size_t limit) {
        if (a.c_.empty() || b.c_.empty()) return;
        const std::size_t full = a.c_.size() + b.c_.size() - 1;
        const std::size_t d = limit < full ? limit + 1 : full;
        if (c_.size() < d) c_.resize(d, Ring::zero());
        const Lattice la = lattice_of(a), lb = lattice_of(b);
        if (la.count == 0 || lb.count == 0) return;
        const std::size_t top = d - 1;  // the highest harmonic formed
        const std::size_t s = la.count > 1 ? la.step : lb.step;
        if (la.filled && lb.filled && (la.count == 1 || lb.count == 1 || la.step == lb.step)) {
            add_lattice_product(a.c_.data(), la.first, la.count, b.c_.data(), lb.first, lb.count, s, top);
            return;
        }
        thread_local std::vector<std::size_t> ia, ib;
        nonzero(a, ia);
        nonzero(b, ib);
        add_sparse_product(a.c_.data(), ia, b.c_.data(), ib, top);
    }

    // Only the harmonics up to `limit`.
    void truncate_harmonics(std::size_t limit) {
        if (limit < c_.size()) c_.resize(limit + 1);
    }

    const std::vector<Elem>& coefficients() const { return c_; }

private:
    static const Elem& zero_element() {
        static const Elem zero = Ring::zero();
        return zero;
    }
    std::size_t checked(std::size_t k) const {
        if (k >= c_.size())
            throw InternalError("harmonic " + std::to_string(k) + " read past the " + std::to_string(c_.size()) +
                                " stored harmonics");
        return k;
    }
    // The nonzero harmonics of a: `count` of them from `first` on; `filled`
    // if they are exactly first + step i, i < count (every other harmonic
    // for a parity-symmetric model). A product of two such factors with one
    // step visits the same pairs (p, q) as the index lists, in the same
    // order, without the lists (add_lattice_product): the results are identical.
    struct Lattice {
        std::size_t first = 0, step = 1, count = 0;
        bool filled = true;
    };
    static Lattice lattice_of(const TrigPoly& a) {
        Lattice l;
        std::size_t last = 0;
        for (std::size_t k = 0; k < a.c_.size(); ++k) {
            if (Ring::is_zero(a.c_[k])) continue;
            if (l.count == 0)
                l.first = k;
            else if (l.count == 1)
                l.step = k - last;
            else if (k - last != l.step)
                l.filled = false;
            last = k;
            ++l.count;
        }
        return l;
    }

    // The Cauchy product over the nonzero harmonics x[ia[u]], y[ib[v]] up to
    // harmonic `top`: see add_product.
    void add_sparse_product(const Elem* x, const std::vector<std::size_t>& ia, const Elem* y,
                            const std::vector<std::size_t>& ib, std::size_t top) {
        const std::size_t nb = ib.size();
        Elem* c = c_.data();
        for (const std::size_t p : ia) {
            const Elem& xp = x[p];
            std::size_t v = 0;
            if (ib[0] == 0) {  // q = 0 has no mirror image
                if (p <= top) Ring::add_mul(c[p], xp, y[0]);
                ++v;
            }
            if (p == 0) {
                for (; v < nb && ib[v] <= top; ++v) Ring::add_mul(c[ib[v]], xp, y[ib[v]]);
                continue;
            }
            for (; v < nb && ib[v] < p; ++v) {
                const std::size_t q = ib[v];
                if (p + q <= top)
                    Ring::add_mul_mirror(c[p + q], c[p - q], xp, y[q], true);
                else if (p - q <= top)
                    Ring::add_mul(c[p - q], xp, Ring::conj(y[q]));
            }
            if (v < nb && ib[v] == p) {
                if (2 * p <= top) Ring::add_mul(c[2 * p], xp, y[p]);
                Ring::accumulate(c[0], Ring::real_part_times2(Ring::conj(xp) * y[p]));
                ++v;
            }
            for (; v < nb && ib[v] - p <= top; ++v) {
                const std::size_t q = ib[v];
                if (p + q <= top)
                    Ring::add_mul_mirror(c[p + q], c[q - p], xp, y[q], false);
                else
                    Ring::add_mul(c[q - p], Ring::conj(xp), y[q]);
            }
        }
    }

    // The same product when the harmonics are p = p0 + s u (u < na) and
    // q = q0 + s v (v < nb), all nonzero: the loop bounds of each run of q
    // (q < p, q = p, q > p; with and without the harmonic p + q) are
    // computed once per p instead of tested per term.
    void add_lattice_product(const Elem* x, std::size_t p0, std::size_t na, const Elem* y, std::size_t q0,
                             std::size_t nb, std::size_t s, std::size_t top) {
        Elem* c = c_.data();
        const std::size_t q_last = q0 + s * (nb - 1);
        // The first q of the lattice >= lo (q_last + s if none).
        auto first_at_least = [&](std::size_t lo) {
            if (lo <= q0) return q0;
            if (lo > q_last) return q_last + s;
            return q0 + (lo - q0 + s - 1) / s * s;
        };
        for (std::size_t u = 0; u < na; ++u) {
            const std::size_t p = p0 + s * u;
            const Elem& xp = x[p];
            std::size_t q = q0;
            if (q == 0) {  // q = 0 has no mirror image
                if (p <= top) Ring::add_mul(c[p], xp, y[0]);
                q += s;
            }
            if (p == 0) {
                for (; q <= q_last && q <= top; q += s) Ring::add_mul(c[q], xp, y[q]);
                continue;
            }
            // q < p: the pair on p + q and p - q while p + q <= top, then p - q alone.
            const std::size_t below = std::min(first_at_least(p), q_last + s);  // first q >= p
            const std::size_t both_end = std::min(below, top >= p ? first_at_least(top - p + 1) : q0);
            for (; q < both_end; q += s) Ring::add_mul_mirror(c[p + q], c[p - q], xp, y[q], true);
            for (q = std::max(q, p > top ? first_at_least(p - top) : q0); q < below; q += s)
                Ring::add_mul(c[p - q], xp, Ring::conj(y[q]));
            q = below;
            if (q == p && q <= q_last) {
                if (2 * p <= top) Ring::add_mul(c[2 * p], xp, y[p]);
                Ring::accumulate(c[0], Ring::real_part_times2(Ring::conj(xp) * y[p]));
                q += s;
            }
            // q > p: the pair while p + q <= top, then q - p alone while q - p <= top.
            const std::size_t pair_end = top >= p ? std::max(q, first_at_least(top - p + 1)) : q;
            for (; q < pair_end && q <= q_last; q += s) Ring::add_mul_mirror(c[p + q], c[q - p], xp, y[q], false);
            for (; q <= q_last && q - p <= top; q += s) Ring::add_mul(c[q - p], Ring::conj(xp), y[q]);
        }
    }

    static void nonzero(const TrigPoly& a, std::vector<std::size_t>& index) {
        index.clear();
        for (std::size_t k = 0; k < a.c_.size(); ++k)
            if (!Ring::is_zero(a.c_[k])) index.push_back(k);
    }
    std::vector<Elem> c_;
};

template <class Ring>
TrigPoly<Ring> operator*(const TrigPoly<Ring>& a, const TrigPoly<Ring>& b) {
    TrigPoly<Ring> r;
    r.add_product(a, b);
    r.trim();
    return r;
}

}  // namespace bristlebot
