// ScaledGaussian: an exact complex rational written as a Gaussian integer
// over a product of powers of the integers of an IntegerBasis,
//   (re + i im) / prod_i basis[i]^den[i],
// re and im FLINT integers. It is the numeric twin of RationalFunction: at
// a rational parameter point every denominator of the expansion is a
// product of the values of |det L(k)|^2 and of the model's constants, so
// with those registered once +, -, * are gcd-free. (CLN's rationals
// normalize after every operation; that gcd was 70% of the run time at
// order 24.) The value is reduced once, when it is converted back to a
// GiNaC number. FLINT's integers replaced CLN's here (docs/benchmarks.md):
// small values stay in a machine word, and sums are formed in place.
#pragma once

#include "series/integer_basis.h"

#include <cln/complex.h>
#include <flint/fmpz.h>

#include <utility>
#include <vector>

namespace bristlebot {

class ScaledGaussian {
public:
    ScaledGaussian() { init(); }
    ~ScaledGaussian() { clear(); }
    ScaledGaussian(const ScaledGaussian& o) : den_(o.den_), basis_(o.basis_) {
        fmpz_init_set(re_, o.re_);
        fmpz_init_set(im_, o.im_);
    }
    ScaledGaussian(ScaledGaussian&& o) noexcept : den_(std::move(o.den_)), basis_(o.basis_) {
        init();
        fmpz_swap(re_, o.re_);
        fmpz_swap(im_, o.im_);
    }
    ScaledGaussian& operator=(const ScaledGaussian& o) {
        if (this != &o) {
            fmpz_set(re_, o.re_);
            fmpz_set(im_, o.im_);
            den_ = o.den_;
            basis_ = o.basis_;
        }
        return *this;
    }
    ScaledGaussian& operator=(ScaledGaussian&& o) noexcept {
        fmpz_swap(re_, o.re_);
        fmpz_swap(im_, o.im_);
        den_.swap(o.den_);
        basis_ = o.basis_;
        return *this;
    }

    static ScaledGaussian from_number(const cln::cl_N& z, IntegerBasis& basis);
    cln::cl_N to_number() const;

    bool is_zero() const { return fmpz_is_zero(re_) && fmpz_is_zero(im_); }
    // The same value with the basis factors that divide both re and im
    // cancelled from the denominator: a solved coefficient enters many later
    // products, and at order 32 about a third of the bits of its numerator
    // and denominator are such a common factor.
    ScaledGaussian reduced() const;
    // The stored denominator prod_i basis[i]^den[i] (not reduced).
    void stored_denominator(fmpz_t out) const;
    ScaledGaussian conj() const;
    ScaledGaussian real_part_times2() const;
    // times (i k)^m
    ScaledGaussian times_ik_power(long k, int m) const;

    // In place: the running sums of the Cauchy products.
    ScaledGaussian& operator+=(const ScaledGaussian& b);
    friend ScaledGaussian operator+(const ScaledGaussian& a, const ScaledGaussian& b);
    friend ScaledGaussian operator-(const ScaledGaussian& a, const ScaledGaussian& b);
    friend ScaledGaussian operator*(const ScaledGaussian& a, const ScaledGaussian& b);
    // x*y and its mirror, x*conj(y) (conj_second) or conj(x)*y, from the
    // same four real products: (a + ib)(c + id) = (ac - bd) + i(ad + bc),
    // (a + ib)(c - id) = (ac + bd) + i(bc - ad), (a - ib)(c + id) = (ac + bd) + i(ad - bc).
    static std::pair<ScaledGaussian, ScaledGaussian> product_and_mirror(const ScaledGaussian& x,
                                                                        const ScaledGaussian& y, bool conj_second);

private:
    void init() {
        fmpz_init(re_);
        fmpz_init(im_);
    }
    void clear() {
        fmpz_clear(re_);
        fmpz_clear(im_);
    }
    // The shape of a product of a and b: denominator and basis.
    void shape_product(const ScaledGaussian& a, const ScaledGaussian& b);

    fmpz_t re_, im_;
    std::vector<unsigned> den_;  // without trailing zeros
    IntegerBasis* basis_ = nullptr;
};

}  // namespace bristlebot
