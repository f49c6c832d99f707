// ScaledGaussian: an exact complex rational written as a Gaussian integer
// over a product of powers of a fixed basis of integers,
//   (re + i im) / prod_i basis[i]^den[i].
// It is the numeric twin of RationalFunction: at a rational parameter
// point every denominator of the expansion is a product of the values of
// |det L(k)|^2 and of the model's constants, so registering those once
// makes +, -, * gcd-free. (CLN's rationals normalize after every
// operation; that gcd was 70% of the run time at order 24.) The value is
// reduced once, when it is converted back to a GiNaC number.
#pragma once

#include <cln/integer.h>
#include <cln/complex.h>
#include <cln/rational.h>

#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace bristlebot {

class IntegerBasis {
public:
    // Exponents such that q = prod basis[i]^e[i] (q > 0). Small primes are
    // split off so that repeated denominators (1/2, 1/j) share factors.
    std::vector<unsigned> factorize(const cln::cl_I& q);
    const cln::cl_I& power(std::size_t i, unsigned e);
    std::size_t size() const { return factors_.size(); }
    const cln::cl_I& factor(std::size_t i) const { return factors_[i]; }

private:
    std::size_t index_of(const cln::cl_I& f);
    std::vector<cln::cl_I> factors_;
    std::vector<std::vector<cln::cl_I>> powers_;
};

class ScaledGaussian {
public:
    ScaledGaussian() : re_(0), im_(0) {}
    ScaledGaussian(cln::cl_I re, cln::cl_I im, std::vector<unsigned> den, IntegerBasis* basis)
        : re_(std::move(re)), im_(std::move(im)), den_(std::move(den)), basis_(basis) {}

    static ScaledGaussian from_number(const cln::cl_N& z, IntegerBasis& basis);
    cln::cl_N to_number() const;

    bool is_zero() const { return cln::zerop(re_) && cln::zerop(im_); }
    ScaledGaussian conj() const { return ScaledGaussian(re_, -im_, den_, basis_); }
    ScaledGaussian real_part_times2() const { return ScaledGaussian(2 * re_, 0, den_, basis_); }
    // times (i k)^m
    ScaledGaussian times_ik_power(long k, int m) const;

    friend ScaledGaussian operator+(const ScaledGaussian& a, const ScaledGaussian& b);
    friend ScaledGaussian operator-(const ScaledGaussian& a, const ScaledGaussian& b);
    friend ScaledGaussian operator*(const ScaledGaussian& a, const ScaledGaussian& b);
    // x*y and its mirror, x*conj(y) (conj_second) or conj(x)*y, from the
    // same four real products: (a + ib)(c + id) = (ac - bd) + i(ad + bc),
    // (a + ib)(c - id) = (ac + bd) + i(bc - ad), (a - ib)(c + id) = (ac + bd) + i(ad - bc).
    static std::pair<ScaledGaussian, ScaledGaussian> product_and_mirror(const ScaledGaussian& x,
                                                                        const ScaledGaussian& y, bool conj_second);

private:
    cln::cl_I re_, im_;
    std::vector<unsigned> den_;
    IntegerBasis* basis_ = nullptr;
};

}  // namespace bristlebot
