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
        thread_local std::vector<std::size_t> ia, ib;
        nonzero(a, ia);
        nonzero(b, ib);
        if (ia.empty() || ib.empty()) return;
        const std::size_t nb = ib.size();
        Elem* c = c_.data();
        const Elem* y = b.c_.data();
        for (const std::size_t p : ia) {
            const Elem& x = a.c_[p];
            std::size_t v = 0;
            if (ib[0] == 0) {  // q = 0 has no mirror image
                if (p <= limit) Ring::add_mul(c[p], x, y[0]);
                ++v;
            }
            if (p == 0) {
                for (; v < nb && ib[v] <= limit; ++v) Ring::add_mul(c[ib[v]], x, y[ib[v]]);
                continue;
            }
            for (; v < nb && ib[v] < p; ++v) {
                const std::size_t q = ib[v];
                if (p + q <= limit)
                    Ring::add_mul_mirror(c[p + q], c[p - q], x, y[q], true);
                else if (p - q <= limit)
                    Ring::add_mul(c[p - q], x, Ring::conj(y[q]));
            }
            if (v < nb && ib[v] == p) {
                if (2 * p <= limit) Ring::add_mul(c[2 * p], x, y[p]);
                Ring::accumulate(c[0], Ring::real_part_times2(Ring::conj(x) * y[p]));
                ++v;
            }
            for (; v < nb && ib[v] - p <= limit; ++v) {
                const std::size_t q = ib[v];
                if (p + q <= limit)
                    Ring::add_mul_mirror(c[p + q], c[q - p], x, y[q], false);
                else
                    Ring::add_mul(c[q - p], Ring::conj(x), y[q]);
            }
        }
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
