#include "series/scaled_gaussian.h"

#include <cln/real.h>

#include <algorithm>

namespace bristlebot {

std::size_t IntegerBasis::index_of(const cln::cl_I& f) {
    for (std::size_t i = 0; i < factors_.size(); ++i)
        if (factors_[i] == f) return i;
    factors_.push_back(f);
    powers_.push_back({1, f});
    return factors_.size() - 1;
}

std::vector<unsigned> IntegerBasis::factorize(const cln::cl_I& q_in) {
    std::vector<unsigned> e;
    cln::cl_I q = q_in;
    auto add = [&](const cln::cl_I& f) {
        const std::size_t i = index_of(f);
        if (e.size() <= i) e.resize(i + 1, 0);
        ++e[i];
    };
    for (long p = 2; p < 200 && q > 1; ++p) {
        while (cln::zerop(cln::mod(q, p))) {
            add(p);
            q = cln::exquo(q, p);
        }
    }
    if (q > 1) add(q);
    return e;
}

const cln::cl_I& IntegerBasis::power(std::size_t i, unsigned e) {
    auto& pw = powers_[i];
    while (pw.size() <= e) pw.push_back(pw.back() * factors_[i]);
    return pw[e];
}

ScaledGaussian ScaledGaussian::from_number(const cln::cl_N& z, IntegerBasis& basis) {
    const cln::cl_RA re = cln::the<cln::cl_RA>(cln::realpart(z)), im = cln::the<cln::cl_RA>(cln::imagpart(z));
    const cln::cl_I q = cln::lcm(cln::denominator(re), cln::denominator(im));
    return ScaledGaussian(cln::the<cln::cl_I>(re * q), cln::the<cln::cl_I>(im * q), basis.factorize(q), &basis);
}

cln::cl_N ScaledGaussian::to_number() const {
    cln::cl_I q = 1;
    for (std::size_t i = 0; i < den_.size(); ++i)
        if (den_[i]) q = q * basis_->power(i, den_[i]);
    return cln::complex(re_ / q, im_ / q);
}

ScaledGaussian ScaledGaussian::times_ik_power(long k, int m) const {
    // (ik)^m = k^m i^m
    const cln::cl_I km = cln::expt_pos(cln::cl_I(k), static_cast<unsigned long>(m));
    cln::cl_I r = re_ * km, i = im_ * km;
    switch (m % 4) {
        case 0:
            return ScaledGaussian(r, i, den_, basis_);
        case 1:
            return ScaledGaussian(-i, r, den_, basis_);
        case 2:
            return ScaledGaussian(-r, -i, den_, basis_);
        default:
            return ScaledGaussian(i, -r, den_, basis_);
    }
}

ScaledGaussian operator+(const ScaledGaussian& a, const ScaledGaussian& b) {
    if (a.is_zero()) return b;
    if (b.is_zero()) return a;
    IntegerBasis& basis = *(a.basis_ ? a.basis_ : b.basis_);
    const std::size_t n = std::max(a.den_.size(), b.den_.size());
    std::vector<unsigned> den(n, 0);
    cln::cl_I sa = 1, sb = 1;
    for (std::size_t i = 0; i < n; ++i) {
        const unsigned ea = i < a.den_.size() ? a.den_[i] : 0, eb = i < b.den_.size() ? b.den_[i] : 0;
        den[i] = std::max(ea, eb);
        if (den[i] > ea) sa = sa * basis.power(i, den[i] - ea);
        if (den[i] > eb) sb = sb * basis.power(i, den[i] - eb);
    }
    return ScaledGaussian(a.re_ * sa + b.re_ * sb, a.im_ * sa + b.im_ * sb, std::move(den), &basis);
}

ScaledGaussian operator-(const ScaledGaussian& a, const ScaledGaussian& b) {
    return a + ScaledGaussian(-b.re_, -b.im_, b.den_, b.basis_);
}

namespace {
std::vector<unsigned> product_denominator(const std::vector<unsigned>& a, const std::vector<unsigned>& b) {
    std::vector<unsigned> den(std::max(a.size(), b.size()), 0);
    for (std::size_t i = 0; i < den.size(); ++i) den[i] = (i < a.size() ? a[i] : 0) + (i < b.size() ? b[i] : 0);
    return den;
}
}  // namespace

ScaledGaussian operator*(const ScaledGaussian& a, const ScaledGaussian& b) {
    if (a.is_zero() || b.is_zero()) return ScaledGaussian();
    return ScaledGaussian(a.re_ * b.re_ - a.im_ * b.im_, a.re_ * b.im_ + a.im_ * b.re_,
                          product_denominator(a.den_, b.den_), a.basis_ ? a.basis_ : b.basis_);
}

std::pair<ScaledGaussian, ScaledGaussian> ScaledGaussian::product_and_mirror(const ScaledGaussian& x,
                                                                             const ScaledGaussian& y,
                                                                             bool conj_second) {
    if (x.is_zero() || y.is_zero()) return {ScaledGaussian(), ScaledGaussian()};
    const cln::cl_I ac = x.re_ * y.re_, bd = x.im_ * y.im_, ad = x.re_ * y.im_, bc = x.im_ * y.re_;
    std::vector<unsigned> den = product_denominator(x.den_, y.den_);
    IntegerBasis* basis = x.basis_ ? x.basis_ : y.basis_;
    ScaledGaussian mirror(ac + bd, conj_second ? bc - ad : ad - bc, den, basis);
    return {ScaledGaussian(ac - bd, ad + bc, std::move(den), basis), std::move(mirror)};
}

}  // namespace bristlebot
