// Coefficient rings for the perturbation engine. Each ring is a policy with
//   Elem                          the element type (+, -, * as operators),
//   zero(), is_zero, conj,        static element operations,
//   accumulate(acc, x)            acc = acc + x (in place where that is cheaper),
//   add_mul(acc, x, y)            acc = acc + x*y (the product kernels),
//   add_mul_mirror(s, m, x, y, c) s += x*y, m += c ? x*conj(y) : conj(x)*y,
//   times_ik_power(x, k, m)       x * (i k)^m, the Fourier image of d^m/dtau^m,
//   constant(ex)                  a constant expression of the parameters,
//   to_ex(x)                      back to an exact GiNaC expression,
//   reduce(x)                     x in its cheapest equal form (after each solve).
// The engine, TrigPoly and the harmonic solver are generic over this
// concept, so the same derivation runs symbolically, exactly at a rational
// point, in double precision or with CLN floats of any precision.
#pragma once

#include "base/errors.h"

#include "series/rational_function.h"
#include "series/scaled_gaussian.h"
#include "series/truncated_series.h"

#include <cln/complex.h>
#include <cln/float.h>
#include <cln/real.h>
#include <ginac/ginac.h>

#include <complex>
#include <memory>
#include <utility>

namespace bristlebot {

// Raised by the exact rings when a constant of the model is not a (Gaussian)
// rational at the parameter point (e.g. omega = sqrt(xi/lambda) irrational):
// derive() then runs the symbolic ring instead. Any other failure propagates.
class NotRationalAtPoint : public ModelError {
public:
    using ModelError::ModelError;
};

namespace detail {
template <class E>
void add_to(E& acc, const E& v) {
    acc = acc + v;
}
// In place: a sum of RationalFunctions keeps its fractions apart until used.
inline void add_to(RationalFunction& acc, const RationalFunction& v) { acc += v; }
inline void add_to(RationalFunction& acc, RationalFunction&& v) { acc += std::move(v); }
// In place: no copy of the running total.
inline void add_to(TruncatedSeries& acc, const TruncatedSeries& v) { acc += v; }
inline void add_to(ScaledGaussian& acc, const ScaledGaussian& v) { acc += v; }
}  // namespace detail

// The ring operations of an exact element type that provides them as its
// own members (zero by default construction, is_zero, conj, +, *): shared by
// SymbolicRing, ExactRing and TaylorRing.
template <class E>
struct ExactElementOps {
    using Elem = E;
    static Elem zero() { return Elem(); }
    static bool is_zero(const Elem& x) { return x.is_zero(); }
    static Elem conj(const Elem& x) { return x.conj(); }
    static void accumulate(Elem& acc, const Elem& x) { detail::add_to(acc, x); }
    static void add_mul(Elem& acc, const Elem& x, const Elem& y) { detail::add_to(acc, x * y); }
    static void add_mul_mirror(Elem& sum, Elem& mirror, const Elem& x, const Elem& y, bool conj_second) {
        auto [product, mirrored] = Elem::product_and_mirror(x, y, conj_second);
        detail::add_to(sum, std::move(product));
        detail::add_to(mirror, std::move(mirrored));
    }
};

// Exact rational functions of the symbolic parameters (those left free);
// parameters given a value are substituted.
class SymbolicRing : public ExactElementOps<RationalFunction> {
public:
    explicit SymbolicRing(GiNaC::exmap values = {})
        : values_(std::move(values)), basis_(std::make_shared<DenominatorBasis>()) {}

    static Elem real_part_times2(const Elem& x) { return x.real_part().times(2); }
    static Elem times_ik_power(const Elem& x, long k, int m) { return x.times_ik_power(k, m); }
    // A transcendental constant such as sin(1) is held as a variable; its
    // denominators are proved nonzero first (series/zero_test.h).
    Elem constant(const GiNaC::ex& e) const;
    Elem rational(long p, long q) const { return RationalFunction(cln::cl_RA(p) / cln::cl_RA(q), basis_.get()); }
    static GiNaC::ex to_ex(const Elem& x) { return x.canonical().to_ex(); }
    // Each solved coefficient is cancelled against the basis factors once:
    // later orders multiply it many times, and an uncancelled common factor
    // would grow every product that uses it.
    static Elem reduce(const Elem& x) { return x.canonical(); }
    static constexpr bool exact = true;
    DenominatorBasis& basis() const { return *basis_; }
    const GiNaC::exmap& values() const { return values_; }

private:
    GiNaC::exmap values_;
    std::shared_ptr<DenominatorBasis> basis_;
};

// Exact complex rationals: every parameter has a rational value. Elements
// are ScaledGaussian (gcd-free); see scaled_gaussian.h.
class ExactRing : public ExactElementOps<ScaledGaussian> {
public:
    explicit ExactRing(GiNaC::exmap values) : values_(std::move(values)), basis_(std::make_shared<IntegerBasis>()) {}

    static Elem real_part_times2(const Elem& x) { return x.real_part_times2(); }
    static Elem times_ik_power(const Elem& x, long k, int m) { return x.times_ik_power(k, m); }
    Elem constant(const GiNaC::ex& e) const;
    Elem rational(long p, long q) const { return Elem::from_number(cln::cl_RA(p) / cln::cl_RA(q), *basis_); }
    static GiNaC::ex to_ex(const Elem& x) { return GiNaC::numeric(x.to_number()); }
    // As SymbolicRing::reduce: each solved coefficient is cancelled against
    // the basis factors once, before later orders multiply it many times.
    static Elem reduce(const Elem& x) { return x.reduced(); }
    static constexpr bool exact = true;
    const GiNaC::exmap& values() const { return values_; }

private:
    GiNaC::exmap values_;
    std::shared_ptr<IntegerBasis> basis_;
};

// Exact Taylor series in t of rational functions of one parameter p about
// p = at, every other parameter rational: `values` maps p to at + t (and
// the parameters eliminated through p accordingly). Elements are
// TruncatedSeries; constants are expanded to max_precision terms, products
// to the precision set for the order being solved (set_precision): the
// ring of the reversal series at a rational point (derivation.cpp).
class TaylorRing : public ExactElementOps<TruncatedSeries> {
public:
    TaylorRing(GiNaC::exmap values, GiNaC::symbol t, long max_precision)
        : values_(std::move(values)),
          t_(std::move(t)),
          max_precision_(max_precision),
          precision_(std::make_shared<SeriesPrecision>()) {
        precision_->current = max_precision;
    }

    static Elem real_part_times2(const Elem& x) { return x.real_part_times2(); }
    static Elem times_ik_power(const Elem& x, long k, int m) { return x.times_ik_power(k, m); }
    Elem constant(const GiNaC::ex& e) const;
    Elem rational(long p, long q) const;
    // The value at t = 0 (the expansion point).
    static GiNaC::ex to_ex(const Elem& x);
    static Elem reduce(const Elem& x) { return x.reduced(); }
    static constexpr bool exact = true;
    const GiNaC::exmap& values() const { return values_; }
    // Products from now on are truncated to n terms.
    void set_precision(long n) const { precision_->current = n; }

private:
    GiNaC::exmap values_;
    GiNaC::symbol t_;
    long max_precision_;
    std::shared_ptr<SeriesPrecision> precision_;
};

// CLN floating point of a chosen number of decimal digits.
class FloatRing {
public:
    using Elem = cln::cl_N;
    FloatRing(GiNaC::exmap values, unsigned digits) : values_(std::move(values)), digits_(digits) {}

    static Elem zero() { return 0; }
    static bool is_zero(const Elem& x) { return cln::zerop(x); }
    static Elem conj(const Elem& x) { return cln::conjugate(x); }
    static void accumulate(Elem& acc, const Elem& x) { acc = acc + x; }
    static void add_mul(Elem& acc, const Elem& x, const Elem& y) { acc = acc + x * y; }
    // x*y and its mirror from the four real products of x = a + ib, y = c + id,
    // each rounded exactly as CLN's complex product would round it:
    //   x y = (ac - bd) + i(ad + bc),  conj(x) y = (ac + bd) + i(ad - bc).
    static void add_mul_mirror(Elem& sum, Elem& mirror, const Elem& x, const Elem& y, bool conj_second) {
        const cln::cl_R b = cln::imagpart(x), d = cln::imagpart(y);
        if (cln::zerop(b) || cln::zerop(d)) {  // CLN has a separate rule for real factors
            sum = sum + x * y;
            mirror = mirror + (conj_second ? x * cln::conjugate(y) : cln::conjugate(x) * y);
            return;
        }
        const cln::cl_R a = cln::realpart(x), c = cln::realpart(y);
        const cln::cl_R ac = a * c, bd = b * d, ad = a * d, bc = b * c;
        // Componentwise, as CLN adds complex numbers, without the temporaries.
        sum = cln::complex(cln::realpart(sum) + (ac - bd), cln::imagpart(sum) + (ad + bc));
        mirror =
            cln::complex(cln::realpart(mirror) + (ac + bd), cln::imagpart(mirror) + (conj_second ? bc - ad : ad - bc));
    }
    static Elem real_part_times2(const Elem& x) { return 2 * cln::realpart(x); }
    static Elem times_ik_power(const Elem& x, long k, int m) { return x * cln::expt(cln::complex(0, k), m); }
    Elem constant(const GiNaC::ex& e) const;
    Elem rational(long p, long q) const {
        return cln::cl_float(cln::cl_RA(p) / cln::cl_RA(q), cln::float_format(digits_));
    }
    static GiNaC::ex to_ex(const Elem& x) {
        if (cln::zerop(cln::imagpart(x))) return GiNaC::numeric(cln::realpart(x));  // (as the double ring)
        return GiNaC::numeric(x);
    }
    static Elem reduce(const Elem& x) { return x; }
    static constexpr bool exact = false;
    unsigned digits() const { return digits_; }
    const GiNaC::exmap& values() const { return values_; }

private:
    GiNaC::exmap values_;
    unsigned digits_;
};

// IEEE double complex numbers.
class ComplexDoubleRing {
public:
    using Elem = std::complex<double>;
    explicit ComplexDoubleRing(GiNaC::exmap values) : values_(std::move(values)) {}

    static Elem zero() { return 0.0; }
    static bool is_zero(const Elem& x) { return x.real() == 0.0 && x.imag() == 0.0; }
    static Elem conj(const Elem& x) { return std::conj(x); }
    static void accumulate(Elem& acc, const Elem& x) { acc += x; }
    // acc += x*y with the textbook product (what operator* computes for
    // finite values), without its NaN-recovery branch in the inner loop.
    static void add_mul(Elem& acc, const Elem& x, const Elem& y) {
        const double re = x.real() * y.real() - x.imag() * y.imag();
        const double im = x.real() * y.imag() + x.imag() * y.real();
        acc = Elem(acc.real() + re, acc.imag() + im);
    }
    static void add_mul_mirror(Elem& sum, Elem& mirror, const Elem& x, const Elem& y, bool conj_second) {
        const double ac = x.real() * y.real(), bd = x.imag() * y.imag();
        const double ad = x.real() * y.imag(), bc = x.imag() * y.real();
        sum = Elem(sum.real() + (ac - bd), sum.imag() + (ad + bc));
        mirror = Elem(mirror.real() + (ac + bd), mirror.imag() + (conj_second ? bc - ad : ad - bc));
    }
    static Elem real_part_times2(const Elem& x) { return 2.0 * x.real(); }
    static Elem times_ik_power(const Elem& x, long k, int m) {
        Elem f = 1.0;
        for (int i = 0; i < m; ++i) f *= Elem(0.0, static_cast<double>(k));
        return x * f;
    }
    Elem constant(const GiNaC::ex& e) const;
    Elem rational(long p, long q) const { return static_cast<double>(p) / static_cast<double>(q); }
    // A zero imaginary part is dropped: a complex 2.1+0.0*I would make
    // every function of it complex (atan2 gives 2.1+5e-20*I).
    static GiNaC::ex to_ex(const Elem& x) {
        if (x.imag() == 0.0) return GiNaC::numeric(x.real());
        return GiNaC::numeric(x.real()) + GiNaC::I * GiNaC::numeric(x.imag());
    }
    static Elem reduce(const Elem& x) { return x; }
    static constexpr bool exact = false;
    const GiNaC::exmap& values() const { return values_; }

private:
    GiNaC::exmap values_;
};

}  // namespace bristlebot
