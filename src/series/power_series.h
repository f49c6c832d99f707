// PowerSeries: a truncated power series a_0 + a_1 s + ... + a_N s^N in one
// small parameter s, with exact GiNaC coefficients. Every operation keeps
// the truncation order N of its operands (the smaller one), so products,
// inverses and powers are exact through s^N and never carry terms
// beyond it. Used to compare the two routes through the engine, whose
// small parameters (eta and r0) are themselves series in each other.
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace bristlebot {

class PowerSeries {
public:
    // Zero through order N.
    explicit PowerSeries(int N = 0);
    PowerSeries(std::vector<GiNaC::ex> coefficients, int N);
    // The constant c through order N.
    static PowerSeries constant(const GiNaC::ex& c, int N);
    // The small parameter itself, s, through order N.
    static PowerSeries variable(int N);

    int order() const { return static_cast<int>(a_.size()) - 1; }
    const std::vector<GiNaC::ex>& coefficients() const { return a_; }
    const GiNaC::ex& operator[](int j) const { return a_.at(static_cast<std::size_t>(j)); }
    GiNaC::ex& operator[](int j) { return a_.at(static_cast<std::size_t>(j)); }

    PowerSeries operator+(const PowerSeries& b) const;
    PowerSeries operator-(const PowerSeries& b) const;
    PowerSeries operator*(const PowerSeries& b) const;
    PowerSeries operator*(const GiNaC::ex& c) const;
    // 1/a; needs a_0 != 0.
    PowerSeries inverse() const;
    // a^n for any integer n (n < 0 needs a_0 != 0).
    PowerSeries pow(int n) const;
    // s^m a(s), truncated at the same order (m >= 0).
    PowerSeries shifted(int m) const;
    // a(s)/s^m; needs a_0 = ... = a_{m-1} = 0, loses m orders.
    PowerSeries divided_by_power(int m) const;
    // Each coefficient brought to canonical rational form (GiNaC normal).
    PowerSeries normalized() const;

private:
    std::vector<GiNaC::ex> a_;
};

// A polynomial p(x) with series argument: sum_i p_i value^i.
PowerSeries evaluate_polynomial(const GiNaC::ex& p, const GiNaC::symbol& x, const PowerSeries& value);

}  // namespace bristlebot
