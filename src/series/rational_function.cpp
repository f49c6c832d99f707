#include "series/rational_function.h"

#include <algorithm>
#include <stdexcept>

namespace bristlebot {

using namespace GiNaC;

RationalFunction RationalFunction::from_ex(const ex& e, DenominatorBasis& basis) {
    const ex nd = numer_denom(normal(e));
    std::vector<unsigned> den;
    const ex unit = basis.factorize(nd.op(1), den);
    return RationalFunction(expand(nd.op(0) / unit), std::move(den), &basis);
}

namespace {
// Numerator of x rewritten over the denominator with exponents `common`.
ex lifted(const RationalFunction& x, const std::vector<unsigned>& common, DenominatorBasis& basis) {
    ex scale = 1;
    const auto& d = x.denominator_exponents();
    for (std::size_t i = 0; i < common.size(); ++i) {
        const unsigned have = i < d.size() ? d[i] : 0;
        if (common[i] > have) scale *= basis.power(i, common[i] - have);
    }
    return scale.is_equal(1) ? x.numerator() : expand(x.numerator() * scale);
}

std::vector<unsigned> max_exponents(const std::vector<unsigned>& a, const std::vector<unsigned>& b) {
    std::vector<unsigned> m(std::max(a.size(), b.size()), 0);
    for (std::size_t i = 0; i < m.size(); ++i)
        m[i] = std::max(i < a.size() ? a[i] : 0u, i < b.size() ? b[i] : 0u);
    return m;
}
}  // namespace

RationalFunction operator+(const RationalFunction& a, const RationalFunction& b) {
    if (a.is_zero()) return b;
    if (b.is_zero()) return a;
    if (a.den_ == b.den_) return RationalFunction(expand(a.num_ + b.num_), a.den_, a.basis_);
    DenominatorBasis& basis = *(a.basis_ ? a.basis_ : b.basis_);
    std::vector<unsigned> common = max_exponents(a.den_, b.den_);
    ex num = expand(lifted(a, common, basis) + lifted(b, common, basis));
    return RationalFunction(num, std::move(common), &basis);
}

RationalFunction operator-(const RationalFunction& a) {
    return RationalFunction(-a.num_, a.den_, a.basis_);
}

RationalFunction operator-(const RationalFunction& a, const RationalFunction& b) { return a + (-b); }

RationalFunction operator*(const RationalFunction& a, const RationalFunction& b) {
    if (a.is_zero() || b.is_zero()) return RationalFunction();
    std::vector<unsigned> den(std::max(a.den_.size(), b.den_.size()), 0);
    for (std::size_t i = 0; i < den.size(); ++i)
        den[i] = (i < a.den_.size() ? a.den_[i] : 0) + (i < b.den_.size() ? b.den_[i] : 0);
    return RationalFunction(expand(a.num_ * b.num_), std::move(den), a.basis_ ? a.basis_ : b.basis_);
}

RationalFunction RationalFunction::conj() const {
    return RationalFunction(num_.conjugate(), den_, basis_);
}
RationalFunction RationalFunction::real_part() const {
    return RationalFunction(expand(num_.real_part()), den_, basis_);
}
RationalFunction RationalFunction::imag_part() const {
    return RationalFunction(expand(num_.imag_part()), den_, basis_);
}
RationalFunction RationalFunction::times(const ex& number) const {
    return RationalFunction(expand(num_ * number), den_, basis_);
}

RationalFunction RationalFunction::canonical() const {
    if (is_zero()) return RationalFunction();
    ex num = num_;
    std::vector<unsigned> den = den_;
    // divide() needs rational coefficients: cancel on real and imaginary parts together.
    for (std::size_t i = 0; i < den.size(); ++i) {
        while (den[i] > 0) {
            ex qr, qi;
            const ex& f = basis_->factor(i);
            if (!divide(num.real_part(), f, qr) || !divide(num.imag_part(), f, qi)) break;
            num = expand(qr + I * qi);
            --den[i];
        }
    }
    while (!den.empty() && den.back() == 0) den.pop_back();
    return RationalFunction(num, std::move(den), basis_);
}

ex RationalFunction::denominator() const {
    ex d = 1;
    for (std::size_t i = 0; i < den_.size(); ++i)
        if (den_[i] > 0) d *= pow(basis_->factor(i), den_[i]);
    return d;
}

ex RationalFunction::to_ex() const { return is_zero() ? ex(0) : num_ / denominator(); }

std::size_t RationalFunction::numerator_terms() const {
    if (is_zero()) return 0;
    return is_a<add>(num_) ? num_.nops() : 1;
}

}  // namespace bristlebot
