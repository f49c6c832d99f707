#include "series/zero_test.h"

#include "model/canonical_print.h"
#include "series/rational_function.h"

#include <cln/integer.h>
#include <cln/integer_io.h>
#include <cln/rational.h>
#include <cln/rational_io.h>
#include <cln/real.h>
#include <cln/float.h>
#include <mpfr.h>

#include <algorithm>
#include <cstring>
#include <complex>
#include <map>
#include <sstream>
#include <set>
#include <vector>

namespace bristlebot {

using namespace GiNaC;

namespace {

// ---------------------------------------------------------------------------
// Real balls [mid - rad, mid + rad]: mid rounded to nearest at `bits`, rad
// an upper bound (rounded up) of every error so far. A result that MPFR
// rounds (correctly, to nearest) is off by at most half an ulp, and an ulp
// of y is at most 2^(1 - bits) |y|: that is added to the radius.
// ---------------------------------------------------------------------------
struct NotEnclosable {};

class Ball {
public:
    explicit Ball(long bits) : bits_(bits) {
        mpfr_init2(mid_, bits);
        mpfr_init2(rad_, 64);
        mpfr_set_zero(mid_, 1);
        mpfr_set_zero(rad_, 1);
    }
    Ball(const Ball& o) : Ball(o.bits_) {
        mpfr_set(mid_, o.mid_, MPFR_RNDN);
        mpfr_set(rad_, o.rad_, MPFR_RNDU);
    }
    Ball& operator=(const Ball& o) {
        if (this != &o) {
            mpfr_set_prec(mid_, o.bits_);
            bits_ = o.bits_;
            mpfr_set(mid_, o.mid_, MPFR_RNDN);
            mpfr_set(rad_, o.rad_, MPFR_RNDU);
        }
        return *this;
    }
    ~Ball() {
        mpfr_clear(mid_);
        mpfr_clear(rad_);
    }

    static Ball rational(const cln::cl_RA& q, long bits) {
        Ball b(bits);
        mpq_t r;
        mpq_init(r);
        std::ostringstream s;
        s << q;
        mpq_set_str(r, s.str().c_str(), 10);
        mpq_canonicalize(r);
        const int inexact = mpfr_set_q(b.mid_, r, MPFR_RNDN);
        mpq_clear(r);
        b.add_rounding(inexact);
        return b;
    }
    static Ball constant(int (*f)(mpfr_ptr, mpfr_rnd_t), long bits) {
        Ball b(bits);
        b.add_rounding(f(b.mid_, MPFR_RNDN));
        return b;
    }

    bool exact_zero() const { return mpfr_zero_p(mid_) && mpfr_zero_p(rad_); }
    // 0 is outside the ball.
    bool excludes_zero() const { return mpfr_cmpabs(mid_, rad_) > 0; }
    bool positive() const { return mpfr_sgn(mid_) > 0 && excludes_zero(); }
    double mid() const { return mpfr_get_d(mid_, MPFR_RNDN); }
    // The midpoint exactly, m 2^e.
    cln::cl_RA dyadic() const {
        if (mpfr_zero_p(mid_)) return 0;
        mpz_t m;
        mpz_init(m);
        const long e = mpfr_get_z_2exp(m, mid_);
        char* text = mpz_get_str(nullptr, 10, m);
        const cln::cl_I mantissa(text);
        void (*release)(void*, size_t);
        mp_get_memory_functions(nullptr, nullptr, &release);
        release(text, std::strlen(text) + 1);
        mpz_clear(m);
        return e >= 0 ? cln::cl_RA(cln::ash(mantissa, e)) : mantissa / cln::ash(cln::cl_I(1), -e);
    }
    double radius() const { return mpfr_get_d(rad_, MPFR_RNDU); }
    // |mid| <= 2^-(bits-2) * rad: the radius dominates, more bits will not help much.
    bool relative_error_below(long bits) const {
        if (mpfr_zero_p(rad_)) return true;
        if (mpfr_zero_p(mid_)) return false;
        return mpfr_get_exp(mid_) - mpfr_get_exp(rad_) > bits + 1;
    }

    friend Ball operator+(const Ball& a, const Ball& b) {
        Ball r(a.bits_);
        const int inexact = mpfr_add(r.mid_, a.mid_, b.mid_, MPFR_RNDN);
        mpfr_add(r.rad_, a.rad_, b.rad_, MPFR_RNDU);
        r.add_rounding(inexact);
        return r;
    }
    Ball negated() const {
        Ball r(*this);
        mpfr_neg(r.mid_, r.mid_, MPFR_RNDN);
        return r;
    }
    friend Ball operator*(const Ball& a, const Ball& b) {
        Ball r(a.bits_);
        const int inexact = mpfr_mul(r.mid_, a.mid_, b.mid_, MPFR_RNDN);
        // |a||rb| + |b||ra| + ra rb
        mpfr_t t;
        mpfr_init2(t, 64);
        mpfr_abs_up(r.rad_, a.mid_);
        mpfr_mul(r.rad_, r.rad_, b.rad_, MPFR_RNDU);
        mpfr_abs_up(t, b.mid_);
        mpfr_mul(t, t, a.rad_, MPFR_RNDU);
        mpfr_add(r.rad_, r.rad_, t, MPFR_RNDU);
        mpfr_mul(t, a.rad_, b.rad_, MPFR_RNDU);
        mpfr_add(r.rad_, r.rad_, t, MPFR_RNDU);
        mpfr_clear(t);
        r.add_rounding(inexact);
        return r;
    }
    // 1/a; |1/x - 1/m| <= r / (|m| (|m| - r)) for |x - m| <= r < |m|.
    Ball inverse() const {
        if (!excludes_zero()) throw NotEnclosable{};
        Ball r(bits_);
        const int inexact = mpfr_ui_div(r.mid_, 1, mid_, MPFR_RNDN);
        mpfr_t low, t;
        mpfr_init2(low, 64);
        mpfr_init2(t, 64);
        mpfr_abs_down(low, mid_);
        mpfr_sub(low, low, rad_, MPFR_RNDD);  // |m| - r > 0, rounded down
        mpfr_abs_down(t, mid_);
        mpfr_mul(t, t, low, MPFR_RNDD);
        if (mpfr_sgn(t) <= 0) {
            mpfr_clear(low);
            mpfr_clear(t);
            throw NotEnclosable{};
        }
        mpfr_div(r.rad_, rad_, t, MPFR_RNDU);
        mpfr_clear(low);
        mpfr_clear(t);
        r.add_rounding(inexact);
        return r;
    }
    // f(x) for a function whose derivative on the ball is at most `slope`
    // in absolute value: |f(x) - f(m)| <= slope r.
    Ball apply(int (*f)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t), const mpfr_t slope) const {
        Ball r(bits_);
        const int inexact = f(r.mid_, mid_, MPFR_RNDN);
        if (!mpfr_number_p(r.mid_)) throw NotEnclosable{};
        mpfr_mul(r.rad_, rad_, slope, MPFR_RNDU);
        r.add_rounding(inexact);
        return r;
    }
    // The ends of the ball, rounded outward.
    void upper(mpfr_t out) const { mpfr_add(out, mid_, rad_, MPFR_RNDU); }
    void lower(mpfr_t out) const { mpfr_sub(out, mid_, rad_, MPFR_RNDD); }
    // sup |x| over the ball, rounded up.
    void sup_abs(mpfr_t out) const {
        mpfr_abs_up(out, mid_);
        mpfr_add(out, out, rad_, MPFR_RNDU);
    }
    long bits() const { return bits_; }

private:
    static void mpfr_abs_up(mpfr_t out, const mpfr_t x) { mpfr_abs(out, x, MPFR_RNDU); }
    static void mpfr_abs_down(mpfr_t out, const mpfr_t x) { mpfr_abs(out, x, MPFR_RNDD); }
    void add_rounding(int inexact) {
        if (!inexact) return;
        if (mpfr_zero_p(mid_)) throw NotEnclosable{};  // underflow
        mpfr_t u;
        mpfr_init2(u, 64);
        mpfr_abs(u, mid_, MPFR_RNDU);
        mpfr_mul_2si(u, u, 1 - bits_, MPFR_RNDU);
        mpfr_add(rad_, rad_, u, MPFR_RNDU);
        mpfr_clear(u);
    }

    long bits_;
    mpfr_t mid_, rad_;
};

// Complex balls: a real ball for each part.
struct Complex {
    Ball re, im;
    bool real() const { return im.exact_zero(); }
    bool excludes_zero() const { return re.excludes_zero() || im.excludes_zero(); }
};

Complex operator+(const Complex& a, const Complex& b) { return {a.re + b.re, a.im + b.im}; }
Complex operator*(const Complex& a, const Complex& b) {
    if (a.real() && b.real()) return {a.re * b.re, Ball(a.re.bits())};
    return {a.re * b.re + (a.im * b.im).negated(), a.re * b.im + a.im * b.re};
}
Complex inverse(const Complex& a) {
    if (a.real()) return {a.re.inverse(), Ball(a.re.bits())};
    const Ball n = (a.re * a.re + a.im * a.im).inverse();  // excludes 0 if a does
    return {a.re * n, (a.im * n).negated()};
}
Complex power(const Complex& base, long n) {
    Complex x = n < 0 ? inverse(base) : base;
    unsigned long e = static_cast<unsigned long>(n < 0 ? -n : n);
    Complex result{Ball::rational(1, base.re.bits()), Ball(base.re.bits())};
    while (e) {
        if (e & 1) result = result * x;
        e >>= 1;
        if (e) x = x * x;
    }
    return result;
}

using RealFunction = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);

// f of a real ball, with the bound on |f'| over the ball that `slope` computes.
template <class Slope>
Ball real_function(const Ball& x, RealFunction f, Slope slope) {
    mpfr_t s;
    mpfr_init2(s, 64);
    slope(s);
    try {
        Ball r = x.apply(f, s);
        mpfr_clear(s);
        return r;
    } catch (...) {
        mpfr_clear(s);
        throw;
    }
}

class Evaluator {
public:
    explicit Evaluator(long bits) : bits_(bits) {}

    Complex operator()(const ex& e) const {
        if (is_a<numeric>(e)) {
            const numeric n = ex_to<numeric>(e);
            if (!n.real().is_rational() || !n.imag().is_rational()) throw NotEnclosable{};  // a float
            return {Ball::rational(cln::the<cln::cl_RA>(n.real().to_cl_N()), bits_),
                    Ball::rational(cln::the<cln::cl_RA>(n.imag().to_cl_N()), bits_)};
        }
        if (is_a<add>(e)) {
            Complex sum = zero();
            for (const ex& t : canonical_operands(e)) sum = sum + (*this)(t);
            return sum;
        }
        if (is_a<mul>(e)) {
            Complex product = one();
            for (const ex& f : canonical_operands(e)) product = product * (*this)(f);
            return product;
        }
        if (is_a<GiNaC::power>(e)) {
            const ex exponent = e.op(1);
            if (is_a<numeric>(exponent) && ex_to<numeric>(exponent).is_integer())
                return power((*this)(e.op(0)), ex_to<numeric>(exponent).to_long());
            // x^y = exp(y log x) for a positive real x.
            const Complex base = (*this)(e.op(0)), y = (*this)(exponent);
            if (!base.real() || !y.real() || !base.re.positive()) throw NotEnclosable{};
            return real(exp(y.re * log(base.re)));
        }
        if (is_a<constant>(e)) {
            if (e == Pi) return real(Ball::constant(mpfr_const_pi, bits_));
            if (e == Euler) return real(Ball::constant(mpfr_const_euler, bits_));
            if (e == Catalan) return real(Ball::constant(mpfr_const_catalan, bits_));
            throw NotEnclosable{};
        }
        if (is_a<function>(e) && e.nops() == 1) {
            const Complex a = (*this)(e.op(0));
            if (!a.real()) throw NotEnclosable{};
            const Ball& x = a.re;
            if (is_ex_the_function(e, sin)) return real(bounded(x, mpfr_sin));
            if (is_ex_the_function(e, cos)) return real(bounded(x, mpfr_cos));
            if (is_ex_the_function(e, atan)) return real(bounded(x, mpfr_atan));
            if (is_ex_the_function(e, tanh)) return real(bounded(x, mpfr_tanh));
            if (is_ex_the_function(e, tan)) return real(bounded(x, mpfr_sin) * bounded(x, mpfr_cos).inverse());
            if (is_ex_the_function(e, exp)) return real(exp(x));
            if (is_ex_the_function(e, log)) return real(log(x));
            if (is_ex_the_function(e, sinh) || is_ex_the_function(e, cosh)) {
                // |sinh'|, |cosh'| <= cosh(sup |x|)
                return real(real_function(x, is_ex_the_function(e, sinh) ? mpfr_sinh : mpfr_cosh, [&](mpfr_t s) {
                    x.sup_abs(s);
                    mpfr_cosh(s, s, MPFR_RNDU);
                }));
            }
        }
        throw NotEnclosable{};  // a free symbol, or a function the enclosure does not know
    }

private:
    Complex zero() const { return {Ball(bits_), Ball(bits_)}; }
    Complex one() const { return {Ball::rational(1, bits_), Ball(bits_)}; }
    Complex real(const Ball& b) const { return {b, Ball(bits_)}; }
    static Ball bounded(const Ball& x, RealFunction f) {
        return real_function(x, f, [](mpfr_t s) { mpfr_set_ui(s, 1, MPFR_RNDU); });
    }
    static Ball exp(const Ball& x) {
        return real_function(x, mpfr_exp, [&](mpfr_t s) {
            x.upper(s);
            mpfr_exp(s, s, MPFR_RNDU);
        });
    }
    static Ball log(const Ball& x) {
        if (!x.positive()) throw NotEnclosable{};
        return real_function(x, mpfr_log, [&](mpfr_t s) {
            x.lower(s);  // > 0
            mpfr_ui_div(s, 1, s, MPFR_RNDU);
        });
    }
    long bits_;
};

std::optional<Complex> ball(const ex& c, long bits) {
    try {
        return Evaluator(bits)(c);
    } catch (const NotEnclosable&) {
        return std::nullopt;
    }
}

// ---------------------------------------------------------------------------
// The exact branch.
// ---------------------------------------------------------------------------

bool has_transcendental_atom(const ex& e) {
    if (is_a<constant>(e) || is_a<function>(e)) return true;
    if (is_a<GiNaC::power>(e) && !(is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_integer())) return true;
    if (is_a<numeric>(e)) return !ex_to<numeric>(e).is_cinteger() && !ex_to<numeric>(e).is_crational();
    for (std::size_t i = 0; i < e.nops(); ++i)
        if (has_transcendental_atom(e.op(i))) return true;
    return false;
}

// sin, cos, tan through t = tan(x/2), every other atom an independent
// symbol; the result is rational in symbols. Keyed by canonical text, so
// the same atom is one symbol however GiNaC stores it.
class RationalImage {
public:
    ex operator()(const ex& e) {
        if (is_a<numeric>(e)) {
            if (!ex_to<numeric>(e).is_crational()) return atom(e);  // a float: opaque
            return e;
        }
        if (is_a<symbol>(e)) return e;
        if (is_a<add>(e) || is_a<mul>(e)) {
            exvector ops;
            for (const ex& o : canonical_operands(e)) ops.push_back((*this)(o));
            return is_a<add>(e) ? ex(add(ops)) : ex(mul(ops));
        }
        if (is_a<GiNaC::power>(e) && is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_integer())
            return pow((*this)(e.op(0)), e.op(1));
        if (is_a<function>(e) && e.nops() == 1 &&
            (is_ex_the_function(e, sin) || is_ex_the_function(e, cos) || is_ex_the_function(e, tan))) {
            const ex t = half_angle(e.op(0));
            if (is_ex_the_function(e, sin)) return 2 * t / (1 + t * t);
            if (is_ex_the_function(e, cos)) return (1 - t * t) / (1 + t * t);
            return 2 * t / (1 - t * t);
        }
        if (is_ex_the_function(e, exp)) return exponential(e.op(0));
        return atom(e);
    }

    // exp(q1 m1 + q2 m2 + ...) as G(m1)^q1 G(m2)^q2 ..., one symbol G(m) per
    // monomial m of the argument (the exact rings' own representation,
    // series/rational_function.cpp): GiNaC merges exp(1)^2 into exp(2), so
    // exp(2) and exp(1)^2 as two opaque atoms would hide the identity
    // between them and a residual that is 0 would not be proved 0. A
    // non-integer q (exp(1/2)) keeps G(m q) to the first power: the
    // identity exp(1/2)^2 = exp(1) is then not seen, which can only leave
    // a zero undecided, never make a nonzero zero.
    ex exponential(const ex& argument) {
        ex product = 1;
        for (const auto& [q, monomial] : exponent_terms(argument))
            product *= q.is_integer() ? pow(atom(exp(monomial)), q) : atom(exp(q * monomial));
        return product;
    }

private:
    ex named(std::map<std::string, symbol>& table, const ex& key) {
        const std::string text = canonical_string(key);
        auto it = table.find(text);
        if (it == table.end()) it = table.emplace(text, symbol("zero_test_atom")).first;
        return it->second;
    }
    ex half_angle(const ex& x) { return named(half_angles_, x); }
    ex atom(const ex& e) { return named(atoms_, e); }
    std::map<std::string, symbol> half_angles_, atoms_;
};

bool normalizes_to_zero(const ex& e) {
    try {
        return normal(e).is_zero();
    } catch (const std::exception&) {
        return false;  // (division by zero inside: not a proof of anything)
    }
}

// The free symbols of e in canonical (name) order.
std::vector<ex> free_symbols(const ex& e) {
    std::map<std::string, ex> found;
    for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (is_a<symbol>(*it)) found.emplace(ex_to<symbol>(*it).get_name(), *it);
    std::vector<ex> out;
    for (auto& [name, s] : found) out.push_back(s);
    return out;
}

// Nonzero at the point (no free symbols): a ball at 64, 256, 1024, 4096 bits excludes 0.
bool enclosure_excludes_zero(const ex& c) {
    for (long bits = 64; bits <= 4096; bits *= 4) {
        const std::optional<Complex> b = ball(c, bits);
        if (!b) return false;
        if (b->excludes_zero()) return true;
    }
    return false;
}

}  // namespace

ZeroVerdict decide_zero(const ex& c, const exmap& values) {
    ex v;
    try {
        v = c.subs(values);
    } catch (const std::exception&) {
        return ZeroVerdict::undecided;  // (GiNaC evaluates at substitution: 1/0)
    }
    if (v.is_zero()) return ZeroVerdict::zero;
    const std::vector<ex> free = free_symbols(v);
    if (!has_transcendental_atom(v)) {
        // A rational function over Q(i): normal() is exact arithmetic.
        if (free.empty()) return ZeroVerdict::nonzero;  // a nonzero numeric
        try {
            return normal(v).is_zero() ? ZeroVerdict::zero : ZeroVerdict::nonzero;
        } catch (const std::exception&) {
            return ZeroVerdict::undecided;
        }
    }
    if (normalizes_to_zero(RationalImage()(v))) return ZeroVerdict::zero;
    if (free.empty()) return enclosure_excludes_zero(v) ? ZeroVerdict::nonzero : ZeroVerdict::undecided;
    // Free parameters: nonzero at one sample point proves it is not the zero
    // function. The samples are positive non-integers (parameters declared
    // > 0 take them; log and powers are defined there), distinct per symbol.
    static const int samples[][2] = {{7, 5}, {11, 13}, {17, 7}, {23, 29}, {31, 11}};
    for (int s = 0; s < 3; ++s) {
        exmap at;
        for (std::size_t i = 0; i < free.size(); ++i) {
            const auto& q = samples[(static_cast<std::size_t>(s) + i) % 5];
            at[free[i]] = numeric(q[0] + 3 * static_cast<int>(i), q[1]);
        }
        ex sample;
        try {
            sample = v.subs(at);
        } catch (const std::exception&) {
            continue;
        }
        if (enclosure_excludes_zero(sample)) return ZeroVerdict::nonzero;
    }
    return ZeroVerdict::undecided;
}

bool proved_zero(const ex& c, const exmap& values, const std::string& what) {
    switch (decide_zero(c, values)) {
        case ZeroVerdict::zero:
            return true;
        case ZeroVerdict::nonzero:
            return false;
        case ZeroVerdict::undecided:
            break;
    }
    throw UndecidedZero("cannot decide whether " + what +
                        " vanishes: no exact simplification proves it 0 and no enclosure to 4096 bits excludes 0");
}

bool is_rational_expression(const ex& c) { return !has_transcendental_atom(c); }

std::optional<Enclosure> enclose(const ex& c, long bits) {
    const std::optional<Complex> b = ball(c, bits);
    if (!b) return std::nullopt;
    return Enclosure{b->re.mid(), b->im.mid(), std::max(b->re.radius(), b->im.radius())};
}

std::optional<cln::cl_N> certified_value(const ex& c, long bits) {
    for (long b = bits + 64; b <= bits + 4096; b *= 4) {
        const std::optional<Complex> z = ball(c, b);
        if (!z) return std::nullopt;
        const bool re_ok = z->re.exact_zero() || z->re.relative_error_below(bits);
        const bool im_ok = z->im.exact_zero() || z->im.relative_error_below(bits);
        if (re_ok && im_ok) return cln::complex(z->re.dyadic(), z->im.dyadic());
    }
    return std::nullopt;
}

std::optional<std::complex<double>> certified_double(const ex& c) {
    // 120 bits: the rounding to double is then the correctly rounded one
    // except within 2^-120 of a tie (as evalf at 40 digits, which it replaces).
    const std::optional<cln::cl_N> v = certified_value(c, 120);
    if (!v) return std::nullopt;
    return std::complex<double>(cln::double_approx(cln::realpart(*v)), cln::double_approx(cln::imagpart(*v)));
}

}  // namespace bristlebot
