#include "series/truncated_series.h"
#include "base/errors.h"

#include <flint/fmpz.h>

#include <stdexcept>

namespace bristlebot {

SeriesPrecision::~SeriesPrecision() {
    for (auto& list : powers_)
        for (fmpz* p : list) {
            fmpz_clear(p);
            delete p;
        }
}

std::size_t SeriesPrecision::index_of(const fmpz_t f) {
    for (std::size_t i = 0; i < powers_.size(); ++i)
        if (fmpz_equal(powers_[i][1], f)) return i;
    fmpz* one = new fmpz;
    fmpz_init_set_ui(one, 1);
    fmpz* first = new fmpz;
    fmpz_init_set(first, f);
    powers_.push_back({one, first});
    return powers_.size() - 1;
}

std::vector<unsigned> SeriesPrecision::factorize(const fmpz_t q_in) {
    std::vector<unsigned> e;
    fmpz_t q, p;
    fmpz_init_set(q, q_in);
    fmpz_init(p);
    auto add = [&](const fmpz_t f) {
        const std::size_t i = index_of(f);
        if (e.size() <= i) e.resize(i + 1, 0);
        ++e[i];
    };
    for (ulong prime = 2; prime < 200 && fmpz_cmp_ui(q, 1) > 0; ++prime) {
        while (fmpz_divisible_si(q, static_cast<slong>(prime))) {
            fmpz_set_ui(p, prime);
            add(p);
            fmpz_divexact_ui(q, q, prime);
        }
    }
    if (fmpz_cmp_ui(q, 1) > 0) add(q);
    fmpz_clear(q);
    fmpz_clear(p);
    return e;
}

const fmpz* SeriesPrecision::power(std::size_t i, unsigned e) {
    auto& list = powers_[i];
    while (list.size() <= e) {
        fmpz* next = new fmpz;
        fmpz_init(next);
        fmpz_mul(next, list.back(), list[1]);
        list.push_back(next);
    }
    return list[e];
}

TruncatedSeries::TruncatedSeries(const fmpq_t r, long n, SeriesPrecision* precision) : n_(n), precision_(precision) {
    init();
    fmpz_poly_set_fmpz(re_, fmpq_numref(r));
    den_ = precision->factorize(fmpq_denref(r));
    truncate();
}

namespace {
// num/den of an fmpq_poly as an integer polynomial over an integer.
void over_common(fmpz_poly_t num, fmpz_t den, const fmpq_poly_t x) {
    fmpq_poly_get_numerator(num, x);
    fmpz_set(den, fmpq_poly_denref(x));
}
}  // namespace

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
        fmpq_poly_div_series(re, re, norm, n);
        fmpq_poly_div_series(im, im, norm, n);
        // Over the common denominator lcm(dre, dim).
        fmpz_t dre, dim, l, s;
        fmpz_init(dre);
        fmpz_init(dim);
        fmpz_init(l);
        fmpz_init(s);
        over_common(r.re_, dre, re);
        over_common(r.im_, dim, im);
        fmpz_lcm(l, dre, dim);
        fmpz_divexact(s, l, dre);
        fmpz_poly_scalar_mul_fmpz(r.re_, r.re_, s);
        fmpz_divexact(s, l, dim);
        fmpz_poly_scalar_mul_fmpz(r.im_, r.im_, s);
        r.den_ = precision->factorize(l);
        fmpz_clear(dre);
        fmpz_clear(dim);
        fmpz_clear(l);
        fmpz_clear(s);
    }
    fmpq_poly_clear(norm);
    fmpq_poly_clear(t);
    fmpq_poly_clear(re);
    fmpq_poly_clear(im);
    if (singular) throw ModelError("a constant of the model is singular at the reversal point");
    if (r.is_zero()) return TruncatedSeries();
    return r;
}

void TruncatedSeries::coefficient(fmpq_t out, const fmpz_poly_t part, long q) const {
    fmpz_poly_get_coeff_fmpz(fmpq_numref(out), part, q);
    fmpz_one(fmpq_denref(out));
    for (std::size_t i = 0; i < den_.size(); ++i)
        if (den_[i]) fmpz_mul(fmpq_denref(out), fmpq_denref(out), precision_->power(i, den_[i]));
    fmpq_canonicalise(out);
}

TruncatedSeries TruncatedSeries::conj() const {
    TruncatedSeries r = *this;
    fmpz_poly_neg(r.im_, r.im_);
    return r;
}

TruncatedSeries TruncatedSeries::real_part_times2() const {
    TruncatedSeries r;
    if (fmpz_poly_is_zero(re_)) return r;
    r.n_ = n_;
    r.precision_ = precision_;
    r.den_ = den_;
    fmpz_poly_scalar_mul_si(r.re_, re_, 2);
    return r;
}

TruncatedSeries TruncatedSeries::times_ik_power(long k, int m) const {
    // (ik)^m = k^m i^m
    TruncatedSeries r = *this;
    fmpz_t km;
    fmpz_init_set_si(km, k);
    fmpz_pow_ui(km, km, static_cast<ulong>(m));
    fmpz_poly_scalar_mul_fmpz(r.re_, r.re_, km);
    fmpz_poly_scalar_mul_fmpz(r.im_, r.im_, km);
    fmpz_clear(km);
    switch (m % 4) {
        case 0: break;
        case 1: fmpz_poly_swap(r.re_, r.im_), fmpz_poly_neg(r.re_, r.re_); break;
        case 2: fmpz_poly_neg(r.re_, r.re_), fmpz_poly_neg(r.im_, r.im_); break;
        default: fmpz_poly_swap(r.re_, r.im_), fmpz_poly_neg(r.im_, r.im_); break;
    }
    return r;
}

void TruncatedSeries::lifted(const std::vector<unsigned>& common, fmpz_poly_t re, fmpz_poly_t im) const {
    fmpz_t s;
    fmpz_init_set_ui(s, 1);
    bool scaled = false;
    for (std::size_t i = 0; i < common.size(); ++i) {
        const unsigned have = i < den_.size() ? den_[i] : 0;
        if (common[i] > have) fmpz_mul(s, s, precision_->power(i, common[i] - have)), scaled = true;
    }
    if (scaled) {
        fmpz_poly_scalar_mul_fmpz(re, re_, s);
        fmpz_poly_scalar_mul_fmpz(im, im_, s);
    } else {
        fmpz_poly_set(re, re_);
        fmpz_poly_set(im, im_);
    }
    fmpz_clear(s);
}

TruncatedSeries TruncatedSeries::sum(const TruncatedSeries& b, bool subtract) const {
    if (b.is_zero()) return *this;
    TruncatedSeries r;
    r.n_ = std::min(n_, b.n_);
    r.precision_ = precision_ ? precision_ : b.precision_;
    r.den_.assign(std::max(den_.size(), b.den_.size()), 0);
    for (std::size_t i = 0; i < r.den_.size(); ++i)
        r.den_[i] = std::max(i < den_.size() ? den_[i] : 0u, i < b.den_.size() ? b.den_[i] : 0u);
    fmpz_poly_t bre, bim;
    fmpz_poly_init(bre);
    fmpz_poly_init(bim);
    lifted(r.den_, r.re_, r.im_);
    b.lifted(r.den_, bre, bim);
    if (subtract) {
        fmpz_poly_sub(r.re_, r.re_, bre);
        fmpz_poly_sub(r.im_, r.im_, bim);
    } else {
        fmpz_poly_add(r.re_, r.re_, bre);
        fmpz_poly_add(r.im_, r.im_, bim);
    }
    fmpz_poly_clear(bre);
    fmpz_poly_clear(bim);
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
        fmpz_poly_neg(r.re_, r.re_);
        fmpz_poly_neg(r.im_, r.im_);
        return r;
    }
    return a.sum(b, true);
}

TruncatedSeries operator*(const TruncatedSeries& a, const TruncatedSeries& b) {
    if (a.is_zero() || b.is_zero()) return TruncatedSeries();
    TruncatedSeries r;
    r.precision_ = a.precision_ ? a.precision_ : b.precision_;
    r.n_ = std::min({a.n_, b.n_, r.precision_->current});
    r.den_.assign(std::max(a.den_.size(), b.den_.size()), 0);
    for (std::size_t i = 0; i < r.den_.size(); ++i)
        r.den_[i] = (i < a.den_.size() ? a.den_[i] : 0) + (i < b.den_.size() ? b.den_[i] : 0);
    const long n = r.n_;
    const bool ar = !fmpz_poly_is_zero(a.re_), ai = !fmpz_poly_is_zero(a.im_);
    const bool br = !fmpz_poly_is_zero(b.re_), bi = !fmpz_poly_is_zero(b.im_);
    fmpz_poly_t t;
    fmpz_poly_init(t);
    if (ar && br) fmpz_poly_mullow(r.re_, a.re_, b.re_, n);
    if (ai && bi) fmpz_poly_mullow(t, a.im_, b.im_, n), fmpz_poly_sub(r.re_, r.re_, t);
    if (ar && bi) fmpz_poly_mullow(r.im_, a.re_, b.im_, n);
    if (ai && br) fmpz_poly_mullow(t, a.im_, b.re_, n), fmpz_poly_add(r.im_, r.im_, t);
    fmpz_poly_clear(t);
    if (r.is_zero()) return TruncatedSeries();
    return r;
}

}  // namespace bristlebot
