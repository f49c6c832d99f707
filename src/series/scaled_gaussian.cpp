#include "series/scaled_gaussian.h"
#include "series/polynomial.h"

#include <cln/rational.h>
#include <cln/real.h>

#include <algorithm>

namespace bristlebot {

ScaledGaussian ScaledGaussian::from_number(const cln::cl_N& z, IntegerBasis& basis) {
    const cln::cl_RA re = cln::the<cln::cl_RA>(cln::realpart(z)), im = cln::the<cln::cl_RA>(cln::imagpart(z));
    const cln::cl_I q = cln::lcm(cln::denominator(re), cln::denominator(im));
    ScaledGaussian r;
    to_fmpz(r.re_, cln::the<cln::cl_I>(re * q));
    to_fmpz(r.im_, cln::the<cln::cl_I>(im * q));
    fmpz_t d;
    fmpz_init(d);
    to_fmpz(d, q);
    r.den_ = basis.factorize(d);
    fmpz_clear(d);
    r.basis_ = &basis;
    return r;
}

cln::cl_N ScaledGaussian::to_number() const {
    fmpz_t q;
    fmpz_init(q);
    stored_denominator(q);
    const cln::cl_I d = to_cl_I(q);
    fmpz_clear(q);
    return cln::complex(to_cl_I(re_) / d, to_cl_I(im_) / d);
}

void ScaledGaussian::stored_denominator(fmpz_t out) const {
    if (basis_)
        basis_->value(out, den_);
    else
        fmpz_one(out);
}

ScaledGaussian ScaledGaussian::reduced() const {
    if (den_.empty() || is_zero()) return *this;
    ScaledGaussian r = *this;
    fmpz_t g, h;
    fmpz_init(g);
    fmpz_init(h);
    fmpz_gcd(g, re_, im_);
    basis_->cancel(g, r.den_, h);  // h: the product of the cancelled factors
    if (!fmpz_is_one(h)) {
        fmpz_divexact(r.re_, r.re_, h);
        fmpz_divexact(r.im_, r.im_, h);
    }
    fmpz_clear(g);
    fmpz_clear(h);
    while (!r.den_.empty() && r.den_.back() == 0) r.den_.pop_back();
    return r;
}

ScaledGaussian ScaledGaussian::conj() const {
    ScaledGaussian r = *this;
    fmpz_neg(r.im_, r.im_);
    return r;
}

ScaledGaussian ScaledGaussian::real_part_times2() const {
    ScaledGaussian r;
    if (fmpz_is_zero(re_)) return r;
    fmpz_mul_ui(r.re_, re_, 2);
    r.den_ = den_;
    r.basis_ = basis_;
    return r;
}

ScaledGaussian ScaledGaussian::times_ik_power(long k, int m) const {
    // (ik)^m = k^m i^m
    ScaledGaussian r = *this;
    fmpz_t km;
    fmpz_init_set_si(km, k);
    fmpz_pow_ui(km, km, static_cast<ulong>(m));
    fmpz_mul(r.re_, r.re_, km);
    fmpz_mul(r.im_, r.im_, km);
    fmpz_clear(km);
    switch (m % 4) {
        case 0:
            break;
        case 1:  // i (re + i im) = -im + i re
            fmpz_swap(r.re_, r.im_), fmpz_neg(r.re_, r.re_);
            break;
        case 2:
            fmpz_neg(r.re_, r.re_), fmpz_neg(r.im_, r.im_);
            break;
        default:  // -i (re + i im) = im - i re
            fmpz_swap(r.re_, r.im_), fmpz_neg(r.im_, r.im_);
            break;
    }
    return r;
}

ScaledGaussian& ScaledGaussian::operator+=(const ScaledGaussian& b) {
    if (b.is_zero()) return *this;
    if (is_zero()) return *this = b;
    if (!basis_) basis_ = b.basis_;
    if (den_ == b.den_) {
        fmpz_add(re_, re_, b.re_);
        fmpz_add(im_, im_, b.im_);
        return *this;
    }
    // Both over the largest exponents: this one scaled by sa, b by sb.
    const std::size_t n = std::max(den_.size(), b.den_.size());
    fmpz_t sa, sb;
    fmpz_init_set_ui(sa, 1);
    fmpz_init_set_ui(sb, 1);
    std::vector<unsigned> den(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const unsigned ea = i < den_.size() ? den_[i] : 0, eb = i < b.den_.size() ? b.den_[i] : 0;
        den[i] = std::max(ea, eb);
        if (den[i] > ea) fmpz_mul(sa, sa, basis_->power(i, den[i] - ea));
        if (den[i] > eb) fmpz_mul(sb, sb, basis_->power(i, den[i] - eb));
    }
    fmpz_mul(re_, re_, sa);
    fmpz_mul(im_, im_, sa);
    fmpz_addmul(re_, b.re_, sb);
    fmpz_addmul(im_, b.im_, sb);
    fmpz_clear(sa);
    fmpz_clear(sb);
    den_ = std::move(den);
    return *this;
}

ScaledGaussian operator+(const ScaledGaussian& a, const ScaledGaussian& b) {
    ScaledGaussian r = a;
    r += b;
    return r;
}

ScaledGaussian operator-(const ScaledGaussian& a, const ScaledGaussian& b) {
    ScaledGaussian r = b;
    fmpz_neg(r.re_, r.re_);
    fmpz_neg(r.im_, r.im_);
    return a + r;
}

void ScaledGaussian::shape_product(const ScaledGaussian& a, const ScaledGaussian& b) {
    den_.assign(std::max(a.den_.size(), b.den_.size()), 0);
    for (std::size_t i = 0; i < den_.size(); ++i)
        den_[i] = (i < a.den_.size() ? a.den_[i] : 0) + (i < b.den_.size() ? b.den_[i] : 0);
    basis_ = a.basis_ ? a.basis_ : b.basis_;
}

ScaledGaussian operator*(const ScaledGaussian& a, const ScaledGaussian& b) {
    ScaledGaussian r;
    if (a.is_zero() || b.is_zero()) return r;
    r.shape_product(a, b);
    fmpz_mul(r.re_, a.re_, b.re_);
    fmpz_submul(r.re_, a.im_, b.im_);
    fmpz_mul(r.im_, a.re_, b.im_);
    fmpz_addmul(r.im_, a.im_, b.re_);
    return r;
}

std::pair<ScaledGaussian, ScaledGaussian> ScaledGaussian::product_and_mirror(const ScaledGaussian& x,
                                                                             const ScaledGaussian& y,
                                                                             bool conj_second) {
    ScaledGaussian p, m;
    if (x.is_zero() || y.is_zero()) return {std::move(p), std::move(m)};
    p.shape_product(x, y);
    m.den_ = p.den_;
    m.basis_ = p.basis_;
    fmpz_t bd, ad;
    fmpz_init(bd);
    fmpz_init(ad);
    fmpz_mul(p.re_, x.re_, y.re_);  // ac
    fmpz_mul(bd, x.im_, y.im_);     // bd
    fmpz_mul(ad, x.re_, y.im_);     // ad
    fmpz_mul(p.im_, x.im_, y.re_);  // bc
    fmpz_add(m.re_, p.re_, bd);     // ac + bd
    fmpz_sub(p.re_, p.re_, bd);     // ac - bd
    if (conj_second)
        fmpz_sub(m.im_, p.im_, ad);  // bc - ad
    else
        fmpz_sub(m.im_, ad, p.im_);  // ad - bc
    fmpz_add(p.im_, p.im_, ad);      // ad + bc
    fmpz_clear(bd);
    fmpz_clear(ad);
    return {std::move(p), std::move(m)};
}

}  // namespace bristlebot
