#include "series/truncated_series.h"
#include "base/errors.h"

#include <flint/fmpz.h>

#include <stdexcept>

namespace bristlebot {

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
        // The scale S = |P(0)|, P the primitive integer multiple of the
        // norm: coefficient q of N/P times S^q has a denominator that does
        // not grow with q.
        fmpz_poly_t P;
        fmpz_poly_init(P);
        fmpq_poly_get_numerator(P, norm);
        fmpz_poly_primitive_part(P, P);
        fmpq_t S;
        fmpq_init(S);
        fmpz_poly_get_coeff_fmpz(fmpq_numref(S), P, 0);
        fmpz_abs(fmpq_numref(S), fmpq_numref(S));
        fmpz_poly_clear(P);
        if (!fmpz_is_one(fmpq_numref(S))) {
            fmpq_poly_rescale(re, re, S);
            fmpq_poly_rescale(im, im, S);
            r.scale_ = precision->factorize(fmpq_numref(S));
        }
        fmpq_clear(S);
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
    for (std::size_t i = 0; i < scale_.size(); ++i)
        if (scale_[i] && q > 0)
            fmpz_mul(fmpq_denref(out), fmpq_denref(out), precision_->power(i, scale_[i] * static_cast<unsigned>(q)));
    fmpq_canonicalise(out);
}

TruncatedSeries TruncatedSeries::reduced() const {
    if (is_zero()) return *this;
    bool any = false;
    for (unsigned e : den_) any = any || e > 0;
    if (!any) return *this;
    TruncatedSeries r = *this;
    fmpz_t g, h;
    fmpz_init(g);
    fmpz_init(h);
    fmpz_poly_content(g, r.re_);
    fmpz_poly_content(h, r.im_);
    fmpz_gcd(g, g, h);
    precision_->cancel(g, r.den_, h);  // h: the product of the cancelled factors
    if (!fmpz_is_one(h)) {
        fmpz_poly_scalar_divexact_fmpz(r.re_, r.re_, h);
        fmpz_poly_scalar_divexact_fmpz(r.im_, r.im_, h);
    }
    fmpz_clear(g);
    fmpz_clear(h);
    return r;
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
    r.scale_ = scale_;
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
        case 0:
            break;
        case 1:
            fmpz_poly_swap(r.re_, r.im_), fmpz_poly_neg(r.re_, r.re_);
            break;
        case 2:
            fmpz_poly_neg(r.re_, r.re_), fmpz_poly_neg(r.im_, r.im_);
            break;
        default:
            fmpz_poly_swap(r.re_, r.im_), fmpz_poly_neg(r.im_, r.im_);
            break;
    }
    return r;
}

namespace {
std::vector<unsigned> largest(const std::vector<unsigned>& a, const std::vector<unsigned>& b) {
    std::vector<unsigned> r(std::max(a.size(), b.size()), 0);
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = std::max(i < a.size() ? a[i] : 0u, i < b.size() ? b[i] : 0u);
    return r;
}

// s = prod basis[i]^(to[i] - from[i]); false if that is 1.
bool ratio(fmpz_t s, const std::vector<unsigned>& to, const std::vector<unsigned>& from, SeriesPrecision& basis) {
    fmpz_one(s);
    bool any = false;
    for (std::size_t i = 0; i < to.size(); ++i) {
        const unsigned have = i < from.size() ? from[i] : 0;
        if (to[i] > have) fmpz_mul(s, s, basis.power(i, to[i] - have)), any = true;
    }
    return any;
}

// a*b mod t^n by the schoolbook product. Measured (issue 25, session 9):
// FLINT's default chooses Karatsuba for these short series of large
// coefficients (lengths <= K/2 + 1 past the low orders, 2000-4000 bits at
// K = 40), and builds terms the truncation then drops; the classical
// truncated product forms only the n(n+1)/2 needed coefficient products:
// point K = 40 with the reversal 11.0 -> 7.6 s user. (Kronecker
// substitution and Schoenhage-Strassen measured 2-3x slower than the default.)
void truncated_product(fmpz_poly_t r, const fmpz_poly_t a, const fmpz_poly_t b, long n) {
    fmpz_poly_mullow_classical(r, a, b, n);
}

// Coefficient q of p times r^q.
void rescale(fmpz_poly_t p, const fmpz_t r) {
    fmpz_t power;
    fmpz_init_set(power, r);
    for (slong q = 1; q < fmpz_poly_length(p); ++q) {
        fmpz_mul(p->coeffs + q, p->coeffs + q, power);
        if (q + 1 < fmpz_poly_length(p)) fmpz_mul(power, power, r);
    }
    fmpz_clear(power);
}
}  // namespace

void TruncatedSeries::lifted(const std::vector<unsigned>& den, const std::vector<unsigned>& scale, long n,
                             fmpz_poly_t re, fmpz_poly_t im) const {
    fmpz_poly_set_trunc(re, re_, n);
    fmpz_poly_set_trunc(im, im_, n);
    fmpz_t s;
    fmpz_init(s);
    if (ratio(s, scale, scale_, *precision_)) {
        rescale(re, s);
        rescale(im, s);
    }
    if (ratio(s, den, den_, *precision_)) {
        fmpz_poly_scalar_mul_fmpz(re, re, s);
        fmpz_poly_scalar_mul_fmpz(im, im, s);
    }
    fmpz_clear(s);
}

TruncatedSeries TruncatedSeries::sum(const TruncatedSeries& b, bool subtract) const {
    if (b.is_zero()) return *this;
    TruncatedSeries r;
    r.n_ = std::min(n_, b.n_);
    r.precision_ = precision_ ? precision_ : b.precision_;
    r.den_ = largest(den_, b.den_);
    r.scale_ = largest(scale_, b.scale_);
    fmpz_poly_t bre, bim;
    fmpz_poly_init(bre);
    fmpz_poly_init(bim);
    lifted(r.den_, r.scale_, r.n_, r.re_, r.im_);
    b.lifted(r.den_, r.scale_, r.n_, bre, bim);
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

TruncatedSeries& TruncatedSeries::operator+=(const TruncatedSeries& b) {
    if (b.is_zero()) return *this;
    if (is_zero()) return *this = b;
    n_ = std::min(n_, b.n_);
    if (!precision_) precision_ = b.precision_;
    truncate();
    const std::vector<unsigned> den = largest(den_, b.den_), scale = largest(scale_, b.scale_);
    fmpz_t s;
    fmpz_init(s);
    if (ratio(s, scale, scale_, *precision_)) rescale(re_, s), rescale(im_, s);
    if (ratio(s, den, den_, *precision_))
        fmpz_poly_scalar_mul_fmpz(re_, re_, s), fmpz_poly_scalar_mul_fmpz(im_, im_, s);
    fmpz_clear(s);
    den_ = den;
    scale_ = scale;
    if (b.den_ == den_ && b.scale_ == scale_) {
        fmpz_poly_add(re_, re_, b.re_);
        fmpz_poly_add(im_, im_, b.im_);
    } else {
        fmpz_poly_t bre, bim;
        fmpz_poly_init(bre);
        fmpz_poly_init(bim);
        b.lifted(den_, scale_, n_, bre, bim);
        fmpz_poly_add(re_, re_, bre);
        fmpz_poly_add(im_, im_, bim);
        fmpz_poly_clear(bre);
        fmpz_poly_clear(bim);
    }
    truncate();
    if (is_zero()) *this = TruncatedSeries();
    return *this;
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

void TruncatedSeries::shape_product(const TruncatedSeries& a_in, const TruncatedSeries& b_in, TruncatedSeries& a_copy,
                                    TruncatedSeries& b_copy, const TruncatedSeries*& a, const TruncatedSeries*& b) {
    precision_ = a_in.precision_ ? a_in.precision_ : b_in.precision_;
    n_ = std::min({a_in.n_, b_in.n_, precision_->current});
    den_.assign(std::max(a_in.den_.size(), b_in.den_.size()), 0);
    for (std::size_t i = 0; i < den_.size(); ++i)
        den_[i] = (i < a_in.den_.size() ? a_in.den_[i] : 0) + (i < b_in.den_.size() ? b_in.den_[i] : 0);
    // Both factors over the common scale (copies only when a scale differs).
    scale_ = largest(a_in.scale_, b_in.scale_);
    auto to_common_scale = [&](const TruncatedSeries& x, TruncatedSeries& copy) -> const TruncatedSeries* {
        fmpz_t s;
        fmpz_init(s);
        const bool differs = ratio(s, scale_, x.scale_, *precision_);
        if (differs) {
            fmpz_poly_set_trunc(copy.re_, x.re_, n_);
            fmpz_poly_set_trunc(copy.im_, x.im_, n_);
            rescale(copy.re_, s);
            rescale(copy.im_, s);
        }
        fmpz_clear(s);
        return differs ? &copy : &x;
    };
    a = to_common_scale(a_in, a_copy);
    b = to_common_scale(b_in, b_copy);
}

TruncatedSeries operator*(const TruncatedSeries& a_in, const TruncatedSeries& b_in) {
    if (a_in.is_zero() || b_in.is_zero()) return TruncatedSeries();
    TruncatedSeries r, a_copy, b_copy;
    const TruncatedSeries *a, *b;
    r.shape_product(a_in, b_in, a_copy, b_copy, a, b);
    const long n = r.n_;
    const bool ar = !fmpz_poly_is_zero(a->re_), ai = !fmpz_poly_is_zero(a->im_);
    const bool br = !fmpz_poly_is_zero(b->re_), bi = !fmpz_poly_is_zero(b->im_);
    fmpz_poly_t t;
    fmpz_poly_init(t);
    if (ar && br) truncated_product(r.re_, a->re_, b->re_, n);
    if (ai && bi) truncated_product(t, a->im_, b->im_, n), fmpz_poly_sub(r.re_, r.re_, t);
    if (ar && bi) truncated_product(r.im_, a->re_, b->im_, n);
    if (ai && br) truncated_product(t, a->im_, b->re_, n), fmpz_poly_add(r.im_, r.im_, t);
    fmpz_poly_clear(t);
    if (r.is_zero()) return TruncatedSeries();
    return r;
}

std::pair<TruncatedSeries, TruncatedSeries> TruncatedSeries::product_and_mirror(const TruncatedSeries& x_in,
                                                                                const TruncatedSeries& y_in,
                                                                                bool conj_second) {
    if (x_in.is_zero() || y_in.is_zero()) return {TruncatedSeries(), TruncatedSeries()};
    TruncatedSeries r, x_copy, y_copy;
    const TruncatedSeries *x, *y;
    r.shape_product(x_in, y_in, x_copy, y_copy, x, y);
    TruncatedSeries m = r;  // the same shape, zero numerators
    const long n = r.n_;
    fmpz_poly_t ac, bd, ad, bc;
    fmpz_poly_init(ac), fmpz_poly_init(bd), fmpz_poly_init(ad), fmpz_poly_init(bc);
    const bool xr = !fmpz_poly_is_zero(x->re_), xi = !fmpz_poly_is_zero(x->im_);
    const bool yr = !fmpz_poly_is_zero(y->re_), yi = !fmpz_poly_is_zero(y->im_);
    if (xr && yr) truncated_product(ac, x->re_, y->re_, n);
    if (xi && yi) truncated_product(bd, x->im_, y->im_, n);
    if (xr && yi) truncated_product(ad, x->re_, y->im_, n);
    if (xi && yr) truncated_product(bc, x->im_, y->re_, n);
    // product (ac - bd) + i(ad + bc); mirror (ac + bd) + i(bc - ad) or (ac + bd) + i(ad - bc)
    fmpz_poly_sub(r.re_, ac, bd);
    fmpz_poly_add(r.im_, ad, bc);
    fmpz_poly_add(m.re_, ac, bd);
    if (conj_second)
        fmpz_poly_sub(m.im_, bc, ad);
    else
        fmpz_poly_sub(m.im_, ad, bc);
    fmpz_poly_clear(ac), fmpz_poly_clear(bd), fmpz_poly_clear(ad), fmpz_poly_clear(bc);
    if (r.is_zero()) r = TruncatedSeries();
    if (m.is_zero()) m = TruncatedSeries();
    return {std::move(r), std::move(m)};
}

}  // namespace bristlebot
