// TruncatedSeries: an element of Q(i)[[t]] known modulo t^n,
//   sum_q (re_q + i im_q) t^q / (B S^q),  B = prod_i basis[i]^den[i],
//                                         S = prod_i basis[i]^scale[i],
// with re and im FLINT integer polynomials (fmpz_poly) and B, S products of
// powers of registered integers, as ScaledGaussian: no gcd during the
// derivation (an fmpq_poly normalizes its content after every operation,
// which was a third of the run time). It is the coefficient ring of the
// reversal series at a rational point: there the model's parameters are
// rational except the reversal parameter p = at + t, and omega_inv needs
// only the Taylor coefficients of each mean(w_j) about t = 0, to an order
// that decreases with j (see SeriesPrecision), instead of the rational
// functions of p a symbolic derivation would build.
// Why the scale S: coefficient q of 1/D(at + t), D an integer polynomial,
// has the denominator D(at)^(q+1); with S = D(at) every numerator is an
// integer of the size of the value. S is per element: a product's scale is
// the least common multiple (largest exponents) of its factors' scales, so
// the low orders, which need the most coefficients, carry only the few
// D_k(at) that occur in them. (One scale shared by every element, the lcm
// of all D_k(at) up to order K, made coefficient q of order 2 carry W^q
// for nothing: 4900-bit integers for a 450-bit value at K = 16.)
// A product is known to the smaller precision of its factors and of the
// precision in force (SeriesPrecision::current), a sum to the smaller of
// its terms; so the precision set for the order being solved bounds every
// product of that order (FLINT's classical truncated products, fmpz_poly_mullow_classical:
// at these lengths and sizes faster than its Karatsuba, see truncated_series.cpp).
#pragma once

#include "series/integer_basis.h"

#include <flint/fmpq.h>
#include <flint/fmpq_poly.h>
#include <flint/fmpz_poly.h>

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace bristlebot {

// What the elements of one derivation share: the precision in force for
// new products (set by the caller between orders) and the integer basis of
// the denominators.
class SeriesPrecision {
public:
    long current = 1;
    std::vector<unsigned> factorize(const fmpz_t q) { return basis_.factorize(q); }
    const fmpz* power(std::size_t i, unsigned e) { return basis_.power(i, e); }
    void cancel(fmpz_t common, std::vector<unsigned>& e, fmpz_t removed) { basis_.cancel(common, e, removed); }

private:
    IntegerBasis basis_;
};

class TruncatedSeries {
public:
    static constexpr long unlimited = std::numeric_limits<long>::max();
    TruncatedSeries() : n_(unlimited) { init(); }  // the exact zero (known to every order)
    // The rational number r (real) known to precision n.
    TruncatedSeries(const fmpq_t r, long n, SeriesPrecision* precision);
    ~TruncatedSeries() { clear(); }
    TruncatedSeries(const TruncatedSeries& o) : den_(o.den_), scale_(o.scale_), n_(o.n_), precision_(o.precision_) {
        init();
        fmpz_poly_set(re_, o.re_);
        fmpz_poly_set(im_, o.im_);
    }
    TruncatedSeries(TruncatedSeries&& o) noexcept
        : den_(std::move(o.den_)), scale_(std::move(o.scale_)), n_(o.n_), precision_(o.precision_) {
        init();
        fmpz_poly_swap(re_, o.re_);
        fmpz_poly_swap(im_, o.im_);
    }
    TruncatedSeries& operator=(const TruncatedSeries& o) {
        if (this != &o) {
            fmpz_poly_set(re_, o.re_);
            fmpz_poly_set(im_, o.im_);
            den_ = o.den_;
            scale_ = o.scale_;
            n_ = o.n_;
            precision_ = o.precision_;
        }
        return *this;
    }
    TruncatedSeries& operator=(TruncatedSeries&& o) noexcept {
        fmpz_poly_swap(re_, o.re_);
        fmpz_poly_swap(im_, o.im_);
        den_.swap(o.den_);
        scale_.swap(o.scale_);
        n_ = o.n_;
        precision_ = o.precision_;
        return *this;
    }

    // From polynomials num, den in t with Gaussian rational coefficients
    // (real and imaginary parts), num/den to precision n; den(0) != 0.
    static TruncatedSeries quotient(const fmpq_poly_t num_re, const fmpq_poly_t num_im, const fmpq_poly_t den_re,
                                    const fmpq_poly_t den_im, long n, SeriesPrecision* precision);

    // Zero to its precision (the zero element is zero to every precision).
    bool is_zero() const { return fmpz_poly_is_zero(re_) && fmpz_poly_is_zero(im_); }
    long precision() const { return n_; }
    // Coefficient q of the real / imaginary part (q < precision()).
    void real_coefficient(fmpq_t out, long q) const { coefficient(out, re_, q); }
    void imaginary_coefficient(fmpq_t out, long q) const { coefficient(out, im_, q); }

    // The same value with the basis factors that divide every numerator
    // coefficient cancelled from B: kept small, the integers of later
    // products stay near the size of the values.
    TruncatedSeries reduced() const;
    // The same value known only modulo t^n (n >= 1).
    void truncate_to(long n) {
        if (n < n_) {
            n_ = n;
            truncate();
        }
    }
    TruncatedSeries conj() const;
    TruncatedSeries real_part_times2() const;
    TruncatedSeries times_ik_power(long k, int m) const;

    // In place: the running sums of the Cauchy products, without copying the total.
    TruncatedSeries& operator+=(const TruncatedSeries& b);
    friend TruncatedSeries operator+(const TruncatedSeries& a, const TruncatedSeries& b);
    friend TruncatedSeries operator-(const TruncatedSeries& a, const TruncatedSeries& b);
    friend TruncatedSeries operator*(const TruncatedSeries& a, const TruncatedSeries& b);
    // x*y and its mirror, x*conj(y) (conj_second) or conj(x)*y, from the
    // same four real products; see ScaledGaussian.
    static std::pair<TruncatedSeries, TruncatedSeries> product_and_mirror(const TruncatedSeries& x,
                                                                          const TruncatedSeries& y, bool conj_second);

private:
    void init() {
        fmpz_poly_init(re_);
        fmpz_poly_init(im_);
    }
    void clear() {
        fmpz_poly_clear(re_);
        fmpz_poly_clear(im_);
    }
    void truncate() {
        fmpz_poly_truncate(re_, n_);
        fmpz_poly_truncate(im_, n_);
    }
    void coefficient(fmpq_t out, const fmpz_poly_t part, long q) const;
    // Numerator parts over the denominators B' S'^q given by `den` (>= den_)
    // and `scale` (>= scale_), modulo t^n.
    void lifted(const std::vector<unsigned>& den, const std::vector<unsigned>& scale, long n, fmpz_poly_t re,
                fmpz_poly_t im) const;
    TruncatedSeries sum(const TruncatedSeries& b, bool subtract) const;
    // The shape of a*b (precision, denominator, common scale) in *this, and
    // a, b over that scale: themselves, or rescaled copies kept in the copies.
    void shape_product(const TruncatedSeries& a, const TruncatedSeries& b, TruncatedSeries& a_copy,
                       TruncatedSeries& b_copy, const TruncatedSeries*& a_scaled, const TruncatedSeries*& b_scaled);

    fmpz_poly_t re_, im_;
    std::vector<unsigned> den_, scale_;
    long n_;  // known modulo t^n_; unlimited only for the exact zero
    SeriesPrecision* precision_ = nullptr;
};

}  // namespace bristlebot
