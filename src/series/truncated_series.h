// TruncatedSeries: an element of Q(i)[[t]] known modulo t^n,
//   sum_{q < n} (re_q + i im_q) t^q,
// with re and im FLINT fmpq_poly (one common denominator each). It is the
// coefficient ring of the reversal series at a rational point: there the
// model's parameters are rational except the reversal parameter p = at + t,
// and omega_inv needs only the Taylor coefficients of each mean(w_j) about
// t = 0, to an order that decreases with j (see SeriesPrecision), instead
// of the rational functions of p a symbolic derivation would build.
// A product is known to the smaller precision of its factors and of the
// precision in force (SeriesPrecision::current), a sum to the smaller of
// its terms; so the precision set for the order being solved bounds every
// product of that order (FLINT's truncated products, fmpq_poly_mullow).
#pragma once

#include <flint/fmpq.h>
#include <flint/fmpq_poly.h>

#include <algorithm>
#include <limits>

namespace bristlebot {

// The precision in force for new products, shared by every element of one
// derivation; set by the caller between orders.
struct SeriesPrecision {
    long current = 1;
};

class TruncatedSeries {
public:
    static constexpr long unlimited = std::numeric_limits<long>::max();
    TruncatedSeries() : n_(unlimited) { init(); }  // the exact zero (known to every order)
    // The rational number r (real) known to precision n.
    TruncatedSeries(const fmpq_t r, long n, SeriesPrecision* precision);
    ~TruncatedSeries() { clear(); }
    TruncatedSeries(const TruncatedSeries& o) : n_(o.n_), precision_(o.precision_) {
        init();
        fmpq_poly_set(re_, o.re_);
        fmpq_poly_set(im_, o.im_);
    }
    TruncatedSeries(TruncatedSeries&& o) noexcept : n_(o.n_), precision_(o.precision_) {
        init();
        fmpq_poly_swap(re_, o.re_);
        fmpq_poly_swap(im_, o.im_);
    }
    TruncatedSeries& operator=(const TruncatedSeries& o) {
        if (this != &o) {
            fmpq_poly_set(re_, o.re_);
            fmpq_poly_set(im_, o.im_);
            n_ = o.n_;
            precision_ = o.precision_;
        }
        return *this;
    }
    TruncatedSeries& operator=(TruncatedSeries&& o) noexcept {
        fmpq_poly_swap(re_, o.re_);
        fmpq_poly_swap(im_, o.im_);
        n_ = o.n_;
        precision_ = o.precision_;
        return *this;
    }

    // From polynomials num, den in t with Gaussian rational coefficients
    // (real and imaginary parts), num/den to precision n; den(0) != 0.
    static TruncatedSeries quotient(const fmpq_poly_t num_re, const fmpq_poly_t num_im, const fmpq_poly_t den_re,
                                    const fmpq_poly_t den_im, long n, SeriesPrecision* precision);

    // Zero to its precision (the zero element is zero to every precision).
    bool is_zero() const { return fmpq_poly_is_zero(re_) && fmpq_poly_is_zero(im_); }
    long precision() const { return n_; }
    // Coefficient q of the real part (q < precision()).
    void real_coefficient(fmpq_t out, long q) const { fmpq_poly_get_coeff_fmpq(out, re_, q); }
    void imaginary_coefficient(fmpq_t out, long q) const { fmpq_poly_get_coeff_fmpq(out, im_, q); }

    TruncatedSeries conj() const;
    TruncatedSeries real_part_times2() const;
    TruncatedSeries times_ik_power(long k, int m) const;

    friend TruncatedSeries operator+(const TruncatedSeries& a, const TruncatedSeries& b);
    friend TruncatedSeries operator-(const TruncatedSeries& a, const TruncatedSeries& b);
    friend TruncatedSeries operator*(const TruncatedSeries& a, const TruncatedSeries& b);

private:
    void init() {
        fmpq_poly_init(re_);
        fmpq_poly_init(im_);
    }
    void clear() {
        fmpq_poly_clear(re_);
        fmpq_poly_clear(im_);
    }
    void truncate() {
        fmpq_poly_truncate(re_, n_);
        fmpq_poly_truncate(im_, n_);
    }
    TruncatedSeries sum(const TruncatedSeries& b, bool subtract) const;

    fmpq_poly_t re_, im_;
    long n_;  // known modulo t^n_; unlimited only for the exact zero
    SeriesPrecision* precision_ = nullptr;
};

}  // namespace bristlebot
