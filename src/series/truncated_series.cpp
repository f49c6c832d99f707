#include "series/truncated_series.h"

#include <flint/fmpz.h>

#include <stdexcept>

namespace bristlebot {

TruncatedSeries::TruncatedSeries(const fmpq_t r, long n, SeriesPrecision* precision) : n_(n), precision_(precision) {
    init();
    fmpq_poly_set_fmpq(re_, r);
    truncate();
}

TruncatedSeries TruncatedSeries::quotient(const fmpq_poly_t num_re, const fmpq_poly_t num_im, const fmpq_poly_t den_re,
                                          const fmpq_poly_t den_im, long n, SeriesPrecision* precision) {
    // (a + ib)/(c + id) = (a + ib)(c - id) / (c^2 + d^2), the last a real
    // series with a nonzero constant term.
    TruncatedSeries r;
    r.n_ = n;
    r.precision_ = precision;
    fmpq_poly_t norm, t, re, im;
    fmpq_poly_init(norm);
    fmpq_poly_init(t);
    fmpq_poly_init(re);
    fmpq_poly_init(im);
    fmpq_poly_mullow(norm, den_re, den_re, n);
    fmpq_poly_mullow(t, den_im, den_im, n);
    fmpq_poly_add(norm, norm, t);
    const bool singular = fmpq_poly_is_zero(norm) || fmpz_is_zero(norm->coeffs);
    if (!singular) {
        fmpq_poly_mullow(re, num_re, den_re, n);
        fmpq_poly_mullow(t, num_im, den_im, n);
        fmpq_poly_add(re, re, t);
        fmpq_poly_mullow(im, num_im, den_re, n);
        fmpq_poly_mullow(t, num_re, den_im, n);
        fmpq_poly_sub(im, im, t);
        fmpq_poly_div_series(r.re_, re, norm, n);
        fmpq_poly_div_series(r.im_, im, norm, n);
    }
    fmpq_poly_clear(norm);
    fmpq_poly_clear(t);
    fmpq_poly_clear(re);
    fmpq_poly_clear(im);
    if (singular) throw std::runtime_error("a constant of the model is singular at the reversal point");
    return r;
}

TruncatedSeries TruncatedSeries::conj() const {
    TruncatedSeries r = *this;
    fmpq_poly_neg(r.im_, r.im_);
    return r;
}

TruncatedSeries TruncatedSeries::real_part_times2() const {
    TruncatedSeries r;
    if (fmpq_poly_is_zero(re_)) return r;
    r.n_ = n_;
    r.precision_ = precision_;
    fmpq_poly_scalar_mul_si(r.re_, re_, 2);
    return r;
}

TruncatedSeries TruncatedSeries::times_ik_power(long k, int m) const {
    // (ik)^m = k^m i^m
    TruncatedSeries r = *this;
    fmpz_t km;
    fmpz_init_set_si(km, k);
    fmpz_pow_ui(km, km, static_cast<ulong>(m));
    fmpq_poly_scalar_mul_fmpz(r.re_, r.re_, km);
    fmpq_poly_scalar_mul_fmpz(r.im_, r.im_, km);
    fmpz_clear(km);
    switch (m % 4) {
        case 0: break;
        case 1: fmpq_poly_swap(r.re_, r.im_), fmpq_poly_neg(r.re_, r.re_); break;
        case 2: fmpq_poly_neg(r.re_, r.re_), fmpq_poly_neg(r.im_, r.im_); break;
        default: fmpq_poly_swap(r.re_, r.im_), fmpq_poly_neg(r.im_, r.im_); break;
    }
    return r;
}

TruncatedSeries TruncatedSeries::sum(const TruncatedSeries& b, bool subtract) const {
    if (b.is_zero()) return *this;
    TruncatedSeries r;
    r.n_ = std::min(n_, b.n_);
    r.precision_ = precision_ ? precision_ : b.precision_;
    if (subtract) {
        fmpq_poly_sub(r.re_, re_, b.re_);
        fmpq_poly_sub(r.im_, im_, b.im_);
    } else {
        fmpq_poly_add(r.re_, re_, b.re_);
        fmpq_poly_add(r.im_, im_, b.im_);
    }
    r.truncate();
    if (r.is_zero()) return TruncatedSeries();
    return r;
}

TruncatedSeries operator+(const TruncatedSeries& a, const TruncatedSeries& b) {
    if (a.is_zero()) return b;
    return a.sum(b, false);
}

TruncatedSeries operator-(const TruncatedSeries& a, const TruncatedSeries& b) {
    if (a.is_zero()) {
        TruncatedSeries r = b;
        fmpq_poly_neg(r.re_, r.re_);
        fmpq_poly_neg(r.im_, r.im_);
        return r;
    }
    return a.sum(b, true);
}

TruncatedSeries operator*(const TruncatedSeries& a, const TruncatedSeries& b) {
    if (a.is_zero() || b.is_zero()) return TruncatedSeries();
    TruncatedSeries r;
    r.precision_ = a.precision_ ? a.precision_ : b.precision_;
    r.n_ = std::min({a.n_, b.n_, r.precision_->current});
    const long n = r.n_;
    const bool ar = !fmpq_poly_is_zero(a.re_), ai = !fmpq_poly_is_zero(a.im_);
    const bool br = !fmpq_poly_is_zero(b.re_), bi = !fmpq_poly_is_zero(b.im_);
    fmpq_poly_t t;
    fmpq_poly_init(t);
    if (ar && br) fmpq_poly_mullow(r.re_, a.re_, b.re_, n);
    if (ai && bi) fmpq_poly_mullow(t, a.im_, b.im_, n), fmpq_poly_sub(r.re_, r.re_, t);
    if (ar && bi) fmpq_poly_mullow(r.im_, a.re_, b.im_, n);
    if (ai && br) fmpq_poly_mullow(t, a.im_, b.re_, n), fmpq_poly_add(r.im_, r.im_, t);
    fmpq_poly_clear(t);
    if (r.is_zero()) return TruncatedSeries();
    return r;
}

}  // namespace bristlebot
