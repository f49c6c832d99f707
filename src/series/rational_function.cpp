#include "series/rational_function.h"

#include <algorithm>
#include <stdexcept>

namespace bristlebot {

using namespace GiNaC;

RationalFunction::RationalFunction(const cln::cl_RA& number, DenominatorBasis* basis) : basis_(basis) {
    fmpq_t q;
    fmpq_init(q);
    to_fmpq(q, number);
    re_ = Polynomial(q);
    fmpq_clear(q);
}

RationalFunction RationalFunction::from_ex(const ex& e, DenominatorBasis& basis) {
    const ex nd = numer_denom(normal(e));
    std::vector<unsigned> den;
    const ex unit = basis.factorize(nd.op(1), den);
    Polynomial im;
    Polynomial re = Polynomial::from_ex(expand(nd.op(0) / unit), basis.variables(), &im);
    return RationalFunction(std::move(re), std::move(im), std::move(den), &basis);
}

namespace {
bool same_exponents(const std::vector<unsigned>& a, const std::vector<unsigned>& b) {
    const std::size_t n = std::max(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i)
        if ((i < a.size() ? a[i] : 0) != (i < b.size() ? b[i] : 0)) return false;
    return true;
}

// The product of the basis powers that lift denominator d to `common`;
// false if there are none (d == common).
bool lift_factor(const std::vector<unsigned>& d, const std::vector<unsigned>& common, DenominatorBasis& basis,
                 Polynomial& factor) {
    bool any = false;
    for (std::size_t i = 0; i < common.size(); ++i) {
        const unsigned have = i < d.size() ? d[i] : 0;
        if (common[i] <= have) continue;
        const Polynomial& p = basis.polynomial_power(i, common[i] - have);
        factor = any ? factor * p : p;
        any = true;
    }
    return any;
}

void lift(Polynomial& re, Polynomial& im, const Polynomial& factor) {
    if (!re.is_zero()) re = re * factor;
    if (!im.is_zero()) im = im * factor;
}
}  // namespace

RationalFunction operator+(const RationalFunction& a, const RationalFunction& b) {
    if (a.is_zero()) return b;
    if (b.is_zero()) return a;
    DenominatorBasis& basis = *(a.basis_ ? a.basis_ : b.basis_);
    if (same_exponents(a.den_, b.den_))
        return RationalFunction(a.re_ + b.re_, a.im_ + b.im_, a.den_.size() >= b.den_.size() ? a.den_ : b.den_, &basis);
    std::vector<unsigned> common(std::max(a.den_.size(), b.den_.size()), 0);
    for (std::size_t i = 0; i < common.size(); ++i)
        common[i] = std::max(i < a.den_.size() ? a.den_[i] : 0u, i < b.den_.size() ? b.den_[i] : 0u);
    Polynomial re = a.re_, im = a.im_, factor;
    if (lift_factor(a.den_, common, basis, factor)) lift(re, im, factor);
    if (lift_factor(b.den_, common, basis, factor)) {
        Polynomial bre = b.re_, bim = b.im_;
        lift(bre, bim, factor);
        re += bre;
        im += bim;
    } else {
        re += b.re_;
        im += b.im_;
    }
    return RationalFunction(std::move(re), std::move(im), std::move(common), &basis);
}

RationalFunction operator-(const RationalFunction& a) {
    RationalFunction r = a;
    r.re_.negate();
    r.im_.negate();
    return r;
}

RationalFunction operator-(const RationalFunction& a, const RationalFunction& b) { return a + (-b); }

RationalFunction operator*(const RationalFunction& a, const RationalFunction& b) {
    if (a.is_zero() || b.is_zero()) return RationalFunction();
    std::vector<unsigned> den(std::max(a.den_.size(), b.den_.size()), 0);
    for (std::size_t i = 0; i < den.size(); ++i)
        den[i] = (i < a.den_.size() ? a.den_[i] : 0) + (i < b.den_.size() ? b.den_[i] : 0);
    // (ar + i ai)(br + i bi), skipping the zero parts.
    Polynomial re, im;
    const bool ar = !a.re_.is_zero(), ai = !a.im_.is_zero(), br = !b.re_.is_zero(), bi = !b.im_.is_zero();
    if (ar && br) re = a.re_ * b.re_;
    if (ai && bi) re -= a.im_ * b.im_;
    if (ar && bi) im = a.re_ * b.im_;
    if (ai && br) im += a.im_ * b.re_;
    return RationalFunction(std::move(re), std::move(im), std::move(den), a.basis_ ? a.basis_ : b.basis_);
}

RationalFunction RationalFunction::conj() const {
    RationalFunction r = *this;
    r.im_.negate();
    return r;
}
RationalFunction RationalFunction::real_part() const { return RationalFunction(re_, Polynomial(), den_, basis_); }
RationalFunction RationalFunction::imag_part() const { return RationalFunction(im_, Polynomial(), den_, basis_); }

RationalFunction RationalFunction::times(long number) const {
    RationalFunction r = *this;
    fmpz_t s;
    fmpz_init_set_si(s, number);
    r.re_.scale(s);
    r.im_.scale(s);
    fmpz_clear(s);
    return r;
}

RationalFunction RationalFunction::times_ik_power(long k, int m) const {
    // (ik)^m = k^m i^m
    fmpz_t km;
    fmpz_init(km);
    fmpz_set_si(km, k);
    fmpz_pow_ui(km, km, static_cast<ulong>(m));
    Polynomial re = re_, im = im_;
    re.scale(km);
    im.scale(km);
    fmpz_clear(km);
    switch (m % 4) {
        case 0:
            return RationalFunction(std::move(re), std::move(im), den_, basis_);
        case 1:
            return RationalFunction(std::move(im.negate()), std::move(re), den_, basis_);
        case 2:
            return RationalFunction(std::move(re.negate()), std::move(im.negate()), den_, basis_);
        default:
            return RationalFunction(std::move(im), std::move(re.negate()), den_, basis_);
    }
}

ex RationalFunction::numerator() const { return basis_ ? Polynomial::to_ex(re_, im_, basis_->variables()) : ex(0); }

RationalFunction RationalFunction::canonical() const {
    if (is_zero()) return RationalFunction();
    Polynomial re = re_, im = im_, qre, qim;
    std::vector<unsigned> den = den_;
    // The basis factors are real, so re + i im is divisible by one iff both
    // parts are.
    for (std::size_t i = 0; i < den.size(); ++i) {
        const Polynomial& f = basis_->polynomial_power(i, 1);
        while (den[i] > 0 && Polynomial::divides(re, f, qre) && Polynomial::divides(im, f, qim)) {
            re = std::move(qre);
            im = std::move(qim);
            --den[i];
        }
    }
    while (!den.empty() && den.back() == 0) den.pop_back();
    return RationalFunction(std::move(re), std::move(im), std::move(den), basis_);
}

ex RationalFunction::denominator() const {
    ex d = 1;
    for (std::size_t i = 0; i < den_.size(); ++i)
        if (den_[i] > 0) d *= pow(basis_->factor(i), den_[i]);
    return d;
}

ex RationalFunction::to_ex() const { return is_zero() ? ex(0) : numerator() / denominator(); }

}  // namespace bristlebot
