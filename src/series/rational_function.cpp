#include "series/rational_function.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace bristlebot {

using namespace GiNaC;

RationalFunction RationalFunction::from_ex(const ex& e, DenominatorBasis& basis) {
    const ex nd = numer_denom(normal(e));
    std::vector<unsigned> den;
    const ex unit = basis.factorize(nd.op(1), den);
    return RationalFunction(SparsePolynomial::from_ex(expand(nd.op(0) / unit), basis.variables()), std::move(den), &basis);
}

namespace {
// Numerator of x rewritten over the denominator with exponents `common`.
SparsePolynomial lifted(const SparsePolynomial& num, const std::vector<unsigned>& d, const std::vector<unsigned>& common,
                        DenominatorBasis& basis) {
    SparsePolynomial r = num;
    for (std::size_t i = 0; i < common.size(); ++i) {
        const unsigned have = i < d.size() ? d[i] : 0;
        if (common[i] > have) r = r * basis.sparse_power(i, common[i] - have);
    }
    return r;
}

bool same_exponents(const std::vector<unsigned>& a, const std::vector<unsigned>& b) {
    const std::size_t n = std::max(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i)
        if ((i < a.size() ? a[i] : 0) != (i < b.size() ? b[i] : 0)) return false;
    return true;
}
}  // namespace

RationalFunction operator+(const RationalFunction& a, const RationalFunction& b) {
    if (a.is_zero()) return b;
    if (b.is_zero()) return a;
    DenominatorBasis& basis = *(a.basis_ ? a.basis_ : b.basis_);
    if (same_exponents(a.den_, b.den_)) return RationalFunction(a.num_ + b.num_, a.den_.size() >= b.den_.size() ? a.den_ : b.den_, &basis);
    std::vector<unsigned> common(std::max(a.den_.size(), b.den_.size()), 0);
    for (std::size_t i = 0; i < common.size(); ++i)
        common[i] = std::max(i < a.den_.size() ? a.den_[i] : 0u, i < b.den_.size() ? b.den_[i] : 0u);
    SparsePolynomial num = lifted(a.num_, a.den_, common, basis) + lifted(b.num_, b.den_, common, basis);
    return RationalFunction(std::move(num), std::move(common), &basis);
}

RationalFunction operator-(const RationalFunction& a) { return RationalFunction(-a.num_, a.den_, a.basis_); }

RationalFunction operator-(const RationalFunction& a, const RationalFunction& b) { return a + (-b); }

RationalFunction operator*(const RationalFunction& a, const RationalFunction& b) {
    if (a.is_zero() || b.is_zero()) return RationalFunction();
    std::vector<unsigned> den(std::max(a.den_.size(), b.den_.size()), 0);
    for (std::size_t i = 0; i < den.size(); ++i)
        den[i] = (i < a.den_.size() ? a.den_[i] : 0) + (i < b.den_.size() ? b.den_[i] : 0);
    return RationalFunction(a.num_ * b.num_, std::move(den), a.basis_ ? a.basis_ : b.basis_);
}

RationalFunction RationalFunction::conj() const { return RationalFunction(num_.conj(), den_, basis_); }
RationalFunction RationalFunction::real_part() const { return RationalFunction(num_.real_part(), den_, basis_); }
RationalFunction RationalFunction::imag_part() const { return RationalFunction(num_.imag_part(), den_, basis_); }
RationalFunction RationalFunction::times(const cln::cl_N& number) const {
    return RationalFunction(num_.times(number), den_, basis_);
}

ex RationalFunction::numerator() const { return basis_ ? num_.to_ex(basis_->variables()) : ex(0); }


RationalFunction RationalFunction::canonical() const {
    if (is_zero()) return RationalFunction();
    SparsePolynomial num = num_;
    std::vector<unsigned> den = den_;
    for (std::size_t i = 0; i < den.size(); ++i) {
        SparsePolynomial q;
        while (den[i] > 0 && SparsePolynomial::divide(num, basis_->sparse_power(i, 1), q)) {
            num = std::move(q);
            --den[i];
        }
    }
    while (!den.empty() && den.back() == 0) den.pop_back();
    return RationalFunction(std::move(num), std::move(den), basis_);
}

ex RationalFunction::denominator() const {
    ex d = 1;
    for (std::size_t i = 0; i < den_.size(); ++i)
        if (den_[i] > 0) d *= pow(basis_->factor(i), den_[i]);
    return d;
}

ex RationalFunction::to_ex() const { return is_zero() ? ex(0) : numerator() / denominator(); }

std::size_t RationalFunction::numerator_terms() const { return num_.size(); }

}  // namespace bristlebot
