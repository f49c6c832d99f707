#include "series/power_series.h"

#include <algorithm>
#include <stdexcept>

namespace bristlebot {

using namespace GiNaC;

PowerSeries::PowerSeries(int N) : a_(static_cast<std::size_t>(std::max(N, 0)) + 1, ex(0)) {}

PowerSeries::PowerSeries(std::vector<ex> coefficients, int N) : a_(std::move(coefficients)) {
    a_.resize(static_cast<std::size_t>(std::max(N, 0)) + 1, ex(0));
}

PowerSeries PowerSeries::constant(const ex& c, int N) {
    PowerSeries s(N);
    s[0] = c;
    return s;
}

PowerSeries PowerSeries::variable(int N) {
    PowerSeries s(N);
    if (N >= 1) s[1] = 1;
    return s;
}

PowerSeries PowerSeries::operator+(const PowerSeries& b) const {
    PowerSeries r(std::min(order(), b.order()));
    for (int j = 0; j <= r.order(); ++j) r[j] = (*this)[j] + b[j];
    return r;
}

PowerSeries PowerSeries::operator-(const PowerSeries& b) const { return *this + b * ex(-1); }

PowerSeries PowerSeries::operator*(const PowerSeries& b) const {
    PowerSeries r(std::min(order(), b.order()));
    for (int i = 0; i <= r.order(); ++i) {
        if ((*this)[i].is_zero()) continue;
        for (int j = 0; i + j <= r.order(); ++j)
            if (!b[j].is_zero()) r[i + j] += (*this)[i] * b[j];
    }
    return r.normalized();
}

PowerSeries PowerSeries::operator*(const ex& c) const {
    PowerSeries r(*this);
    for (auto& x : r.a_) x = normal(x * c);
    return r;
}

// b = 1/a from a*b = 1 term by term.
PowerSeries PowerSeries::inverse() const {
    if (normal(a_[0]).is_zero()) throw std::domain_error("PowerSeries::inverse: zero constant term");
    PowerSeries b(order());
    b[0] = normal(1 / a_[0]);
    for (int m = 1; m <= order(); ++m) {
        ex acc = 0;
        for (int i = 1; i <= m; ++i) acc += a_[static_cast<std::size_t>(i)] * b[m - i];
        b[m] = normal(-acc * b[0]);
    }
    return b;
}

PowerSeries PowerSeries::pow(int n) const {
    if (n < 0) return inverse().pow(-n);
    PowerSeries result = constant(1, order()), base = *this;
    // Binary powering: log2(n) truncated products.
    for (; n > 0; n >>= 1) {
        if (n & 1) result = result * base;
        if (n > 1) base = base * base;
    }
    return result;
}

PowerSeries PowerSeries::shifted(int m) const {
    PowerSeries r(order());
    for (int j = 0; j + m <= order(); ++j) r[j + m] = (*this)[j];
    return r;
}

PowerSeries PowerSeries::divided_by_power(int m) const {
    for (int j = 0; j < m && j <= order(); ++j)
        if (!normal(a_[static_cast<std::size_t>(j)]).is_zero())
            throw std::domain_error("PowerSeries::divided_by_power: nonzero low-order coefficient");
    PowerSeries r(order() - m);
    for (int j = 0; j <= r.order(); ++j) r[j] = (*this)[j + m];
    return r;
}

PowerSeries evaluate_polynomial(const ex& p, const symbol& x, const PowerSeries& value) {
    // Only the numerator carries x; expanding it alone keeps large
    // rational-function coefficients cheap.
    const ex nd = numer_denom(normal(p));
    if (nd.op(1).has(x)) throw std::domain_error("evaluate_polynomial: " + x.get_name() + " in a denominator");
    const ex numerator = expand(nd.op(0));
    PowerSeries result(value.order()), power = PowerSeries::constant(1, value.order());
    for (int i = 0; i <= numerator.degree(x); ++i) {
        if (i > 0) power = power * value;
        const ex ci = numerator.coeff(x, i);
        if (!ci.is_zero()) result = result + power * (ci / nd.op(1));
    }
    return result;
}

PowerSeries PowerSeries::normalized() const {
    PowerSeries r(*this);
    for (auto& x : r.a_) x = normal(x);
    return r;
}

}  // namespace bristlebot
