// TrigPoly<Ring>: a real trigonometric polynomial in tau,
//   x(tau) = sum_{k in Z} X_k e^{i k tau},   X_{-k} = conj(X_k),
// stored by its non-negative harmonics X_0..X_d (X_0 real). In the paper's
// notation x = sum_k (x^c_k cos k tau + x^s_k sin k tau) with
// X_k = (x^c_k - i x^s_k)/2 for k >= 1 and X_0 = x^c_0.
// The coefficient ring is a template parameter (exact rational functions,
// exact complex rationals, complex doubles, CLN floats): see rings.h.
#pragma once

#include <algorithm>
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

    // X_k for k >= 0; zero past the stored range.
    Elem operator[](std::size_t k) const { return k < c_.size() ? c_[k] : Ring::zero(); }
    Elem& at(std::size_t k) {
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
            if (!Ring::is_zero(o.c_[k])) c_[k] = c_[k] + o.c_[k];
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
    void add_product(const TrigPoly& a, const TrigPoly& b) {
        if (a.c_.empty() || b.c_.empty()) return;
        const std::size_t da = a.c_.size(), db = b.c_.size();
        const std::size_t d = da + db - 1;
        if (c_.size() < d) c_.resize(d, Ring::zero());
        std::vector<Elem> ca, cb;  // conjugates, computed once
        conjugates(a, ca);
        conjugates(b, cb);
        for (std::size_t p = 0; p < da; ++p) {
            if (Ring::is_zero(a.c_[p])) continue;
            for (std::size_t q = 0; q < db; ++q) {
                if (Ring::is_zero(b.c_[q])) continue;
                // X_p Y_q lands on k = p + q; conj(X_p) Y_q on q - p; X_p conj(Y_q) on p - q.
                c_[p + q] = c_[p + q] + a.c_[p] * b.c_[q];
                if (p >= 1 && q > p) c_[q - p] = c_[q - p] + ca[p] * b.c_[q];
                if (q >= 1 && p > q) c_[p - q] = c_[p - q] + a.c_[p] * cb[q];
                if (p >= 1 && p == q) c_[0] = c_[0] + Ring::real_part_times2(ca[p] * b.c_[q]) ;
            }
        }
    }

    const std::vector<Elem>& coefficients() const { return c_; }

private:
    static void conjugates(const TrigPoly& a, std::vector<Elem>& out) {
        out.resize(a.c_.size());
        for (std::size_t k = 0; k < a.c_.size(); ++k)
            out[k] = Ring::is_zero(a.c_[k]) ? a.c_[k] : Ring::conj(a.c_[k]);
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
