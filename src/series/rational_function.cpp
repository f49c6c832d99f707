#include "series/rational_function.h"

#include "model/canonical_print.h"
#include "series/irrational_constant.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>

namespace bristlebot {

using namespace GiNaC;

namespace {

// exp of a constant as a polynomial indeterminate. GiNaC merges products of
// exponentials as it evaluates (exp(1)^2 becomes exp(2)), so exp(c) as an
// opaque atom is not an indeterminate: a product of two such atoms comes back
// as a third, unrelated one, and an exact zero test fails (once: "equation 1
// does not vanish at order 1" for exp(2 v) with v0 = 1/2). Instead exp(c),
// c = sum_i q_i m_i (m_i distinct monomials of the parameters, or 1), is
// prod_i G(m_i)^(q_i) with one symbol G(m) standing for exp(m) per monomial:
// exp(1) is transcendental (Lindemann) and the exp(m_i) are algebraically
// independent over Q(parameters) (Ax), so the ring computes with true
// indeterminates. A non-integer q_i (exp(1/2) beside exp(1) would be a
// square root of it) is refused like sqrt(2). tanh, sinh, cosh of a constant
// are written through exp; tan through sin/cos. log(c) is one real symbol per
// argument as well: GiNaC cannot take the real part or the conjugate of
// log(a) for a real symbol a (it does not know that a > 0, which the model
// reader has proved), so log(a) as an opaque atom gave complex coefficients
// their imaginary parts wrong. The reader has split each log over its
// positive factors (log(a^2) is 2 log(a)), so distinct arguments are
// distinct logs; exp(k log(b)) is b^k.
class ExpGenerators {
public:
    static ExpGenerators& shared() {
        static ExpGenerators g;
        return g;
    }
    ex rewrite(const ex& e) {
        if (!has_elementary(e)) return e;
        return rewrite_node(e);
    }
    ex restore(const ex& e) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (back_.empty() || !has_generator(e)) return e;
        return e.subs(back_);
    }
    bool is_generator(const ex& s) {
        std::lock_guard<std::mutex> lock(mutex_);
        return back_.count(s) != 0;
    }

private:
    static bool has_elementary(const ex& e) {
        for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
            if (is_ex_the_function(*it, exp) || is_ex_the_function(*it, tanh) || is_ex_the_function(*it, sinh) ||
                is_ex_the_function(*it, cosh) || is_ex_the_function(*it, tan) || is_ex_the_function(*it, log))
                return true;
        return false;
    }
    bool has_generator(const ex& e) const {
        for (const auto& [g, v] : back_)
            if (e.has(g)) return true;
        return false;
    }
    ex rewrite_node(const ex& e) {
        if (is_ex_the_function(e, exp)) return exponential(rewrite_node(e.op(0)));
        if (is_ex_the_function(e, tanh)) {
            const ex x = exponential(2 * rewrite_node(e.op(0)));
            return (x - 1) / (x + 1);
        }
        if (is_ex_the_function(e, sinh) || is_ex_the_function(e, cosh)) {
            const ex a = rewrite_node(e.op(0));
            const ex p = exponential(a), m = exponential(-a);
            return is_ex_the_function(e, sinh) ? (p - m) / 2 : (p + m) / 2;
        }
        if (is_ex_the_function(e, log)) return generator("log", rewrite_node(e.op(0)));
        if (is_ex_the_function(e, tan)) {
            const ex a = rewrite_node(e.op(0));
            return sin(a) / cos(a);
        }
        if (e.nops() == 0) return e;
        struct Rewrite : map_function {
            ExpGenerators& g;
            explicit Rewrite(ExpGenerators& generators) : g(generators) {}
            ex operator()(const ex& x) override { return g.rewrite_node(x); }
        } rewrite(*this);
        return e.map(rewrite);
    }
    ex exponential(const ex& argument) {
        ex product = 1;
        for (const auto& [q, monomial] : exponent_terms(argument)) {
            if (const ex* b = log_argument(monomial)) {  // exp(q log b) = b^q, b > 0
                product *= pow(*b, q);
                continue;
            }
            if (!q.is_integer())
                throw IrrationalConstant("the constant exp(" + canonical_string(q * monomial) +
                                         ") is not a rational function of the parameters and exp(" +
                                         canonical_string(monomial) + ")");
            product *= pow(generator("exp", monomial), q);
        }
        return product;
    }
    // The symbol standing for function(argument) (exp or log).
    ex generator(const std::string& function, const ex& argument) {
        std::lock_guard<std::mutex> lock(mutex_);
        auto& of = function == "exp" ? exp_of_ : log_of_;
        auto it = of.find(argument);
        if (it != of.end()) return it->second;
        // The name is what a message shows; '(' is never part of a user's name.
        const realsymbol g(function + "(" + canonical_string(argument) + ")");
        of.emplace(argument, g);
        back_[g] = function == "exp" ? exp(restore_locked(argument)) : log(restore_locked(argument));
        if (function == "log") log_argument_[g] = argument;
        return g;
    }
    // b if m is the symbol of log(b).
    const ex* log_argument(const ex& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        auto it = log_argument_.find(m);
        return it == log_argument_.end() ? nullptr : &it->second;
    }
    ex restore_locked(const ex& e) const { return back_.empty() ? e : e.subs(back_); }

    std::mutex mutex_;
    std::map<ex, ex, ex_is_less> exp_of_, log_of_, log_argument_;
    exmap back_;
};

}  // namespace

std::vector<std::pair<numeric, ex>> exponent_terms(const ex& argument) {
    const ex c = expand(argument);
    std::vector<std::pair<numeric, ex>> terms;
    for (std::size_t i = 0; i < (is_a<add>(c) ? c.nops() : 1); ++i) {
        const ex term = is_a<add>(c) ? c.op(i) : c;
        numeric q = 1;
        ex monomial = term;
        if (is_a<numeric>(term)) {
            q = ex_to<numeric>(term), monomial = 1;
        } else if (is_a<mul>(term) && is_a<numeric>(term.op(term.nops() - 1))) {
            q = ex_to<numeric>(term.op(term.nops() - 1));
            monomial = term / q;
        }
        if (!q.is_zero()) terms.emplace_back(q, monomial);
    }
    return terms;
}

namespace {

void trim(std::vector<unsigned>& den) {
    while (!den.empty() && den.back() == 0) den.pop_back();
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

RationalFunction::RationalFunction(Polynomial re, Polynomial im, std::vector<unsigned> den, DenominatorBasis* basis)
    : basis_(basis) {
    if (re.is_zero() && im.is_zero()) return;
    trim(den);
    parts_.push_back({std::move(re), std::move(im), std::move(den)});
}

RationalFunction::RationalFunction(const cln::cl_RA& number, DenominatorBasis* basis) : basis_(basis) {
    fmpq_t q;
    fmpq_init(q);
    to_fmpq(q, number);
    Polynomial re(q);
    fmpq_clear(q);
    if (!re.is_zero()) parts_.push_back({std::move(re), Polynomial(), {}});
}

RationalFunction RationalFunction::from_ex(const ex& e_in, DenominatorBasis& basis) {
    const ex e = ExpGenerators::shared().rewrite(e_in);
    const ex nd = numer_denom(normal(e));
    std::vector<unsigned> den;
    const ex unit = basis.factorize(nd.op(1), den);
    Polynomial im;
    Polynomial re = Polynomial::from_ex(expand(nd.op(0) / unit), basis.variables(), &im);
    return RationalFunction(std::move(re), std::move(im), std::move(den), &basis);
}

const RationalFunction::Fraction& RationalFunction::combined() const {
    static const Fraction zero;
    if (parts_.empty()) return zero;
    if (parts_.size() == 1) return parts_.front();
    std::vector<unsigned> common;
    for (const Fraction& f : parts_) {
        if (f.den.size() > common.size()) common.resize(f.den.size(), 0);
        for (std::size_t i = 0; i < f.den.size(); ++i) common[i] = std::max(common[i], f.den[i]);
    }
    Fraction sum{Polynomial(), Polynomial(), common};
    Polynomial factor;
    for (Fraction& f : parts_) {
        if (lift_factor(f.den, common, *basis_, factor)) lift(f.re, f.im, factor);
        sum.re += f.re;
        sum.im += f.im;
    }
    parts_.clear();
    if (!sum.is_zero()) parts_.push_back(std::move(sum));
    return parts_.empty() ? zero : parts_.front();
}

template <class F>
void RationalFunction::add_fraction(F&& f) {
    for (auto it = parts_.begin(); it != parts_.end(); ++it) {
        if (it->den != f.den) continue;  // both trimmed: equal denominators, equal vectors
        it->re += f.re;
        it->im += f.im;
        if (it->is_zero()) parts_.erase(it);
        return;
    }
    parts_.push_back(std::forward<F>(f));  // a copy, or the numerators taken over from a temporary
}

RationalFunction& RationalFunction::operator+=(const RationalFunction& o) {
    if (!basis_) basis_ = o.basis_;
    if (this == &o) {
        const RationalFunction copy = o;
        for (const Fraction& f : copy.parts_) add_fraction(f);
    } else {
        for (const Fraction& f : o.parts_) add_fraction(f);
    }
    return *this;
}

RationalFunction& RationalFunction::operator+=(RationalFunction&& o) {
    if (this == &o) return *this += static_cast<const RationalFunction&>(o);
    if (!basis_) basis_ = o.basis_;
    if (parts_.empty()) {
        parts_ = std::move(o.parts_);
    } else {
        for (Fraction& f : o.parts_) add_fraction(std::move(f));
    }
    o.parts_.clear();
    return *this;
}

RationalFunction operator+(const RationalFunction& a, const RationalFunction& b) {
    RationalFunction r = a;
    r += b;
    return r;
}

RationalFunction operator-(const RationalFunction& a) {
    RationalFunction r = a;
    for (auto& f : r.parts_) {
        f.re.negate();
        f.im.negate();
    }
    return r;
}

RationalFunction operator-(const RationalFunction& a, const RationalFunction& b) { return a + (-b); }

RationalFunction operator*(const RationalFunction& a, const RationalFunction& b) {
    DenominatorBasis* basis = a.basis_ ? a.basis_ : b.basis_;
    // A sum times one fraction: each of its fractions times that one, their
    // denominators kept apart (the lifting to a common one is deferred to
    // where the value is used otherwise; the products are no larger).
    if (a.parts_.size() == 1 || b.parts_.size() == 1) {
        const RationalFunction& single = a.parts_.size() == 1 ? a : b;
        const RationalFunction& sum = a.parts_.size() == 1 ? b : a;
        RationalFunction r;
        r.basis_ = basis;
        for (const RationalFunction::Fraction& f : sum.parts_) {
            RationalFunction::Fraction p = RationalFunction::fraction_product(f, single.parts_.front());
            if (!p.is_zero()) r.parts_.push_back(std::move(p));
        }
        return r;
    }
    const RationalFunction::Fraction &x = a.combined(), &y = b.combined();
    if (x.is_zero() || y.is_zero()) return RationalFunction();
    RationalFunction r;
    r.basis_ = basis;
    RationalFunction::Fraction p = RationalFunction::fraction_product(x, y);
    if (!p.is_zero()) r.parts_.push_back(std::move(p));
    return r;
}

namespace {
// The denominator exponents of a product (trimmed if both are).
std::vector<unsigned> product_exponents(const std::vector<unsigned>& x, const std::vector<unsigned>& y) {
    std::vector<unsigned> den(std::max(x.size(), y.size()), 0);
    for (std::size_t i = 0; i < den.size(); ++i) den[i] = (i < x.size() ? x[i] : 0) + (i < y.size() ? y[i] : 0);
    return den;
}
}  // namespace

RationalFunction::Fraction RationalFunction::fraction_product(const Fraction& x, const Fraction& y) {
    std::vector<unsigned> den = product_exponents(x.den, y.den);
    // (xr + i xi)(yr + i yi), skipping the zero parts.
    Polynomial re, im;
    const bool xr = !x.re.is_zero(), xi = !x.im.is_zero(), yr = !y.re.is_zero(), yi = !y.im.is_zero();
    if (xr && yr) re = x.re * y.re;
    if (xi && yi) re -= x.im * y.im;
    if (xr && yi) im = x.re * y.im;
    if (xi && yr) im += x.im * y.re;
    trim(den);
    return Fraction{std::move(re), std::move(im), std::move(den)};
}

std::pair<RationalFunction, RationalFunction> RationalFunction::product_and_mirror(const RationalFunction& a,
                                                                                   const RationalFunction& b,
                                                                                   bool conj_second) {
    const Fraction &x = a.combined(), &y = b.combined();
    if (x.is_zero() || y.is_zero()) return {RationalFunction(), RationalFunction()};
    std::vector<unsigned> den = product_exponents(x.den, y.den);
    const bool xr = !x.re.is_zero(), xi = !x.im.is_zero(), yr = !y.re.is_zero(), yi = !y.im.is_zero();
    Polynomial ac, bd, ad, bc;
    if (xr && yr) ac = x.re * y.re;
    if (xi && yi) bd = x.im * y.im;
    if (xr && yi) ad = x.re * y.im;
    if (xi && yr) bc = x.im * y.re;
    // product (ac - bd) + i(ad + bc); mirror (ac + bd) + i(bc - ad) or (ac + bd) + i(ad - bc)
    Polynomial re = ac, im = ad, mirror_re = std::move(ac), mirror_im = conj_second ? bc : ad;
    if (xi && yi) re -= bd, mirror_re += bd;
    if (xi && yr) im += bc;
    if (conj_second ? xr && yi : xi && yr) mirror_im -= conj_second ? ad : bc;
    DenominatorBasis* basis = a.basis_ ? a.basis_ : b.basis_;
    RationalFunction mirror(std::move(mirror_re), std::move(mirror_im), den, basis);
    return {RationalFunction(std::move(re), std::move(im), std::move(den), basis), std::move(mirror)};
}

RationalFunction RationalFunction::conj() const {
    RationalFunction r = *this;
    for (auto& f : r.parts_) f.im.negate();
    return r;
}
RationalFunction RationalFunction::real_part() const {
    const Fraction& f = combined();
    return RationalFunction(f.re, Polynomial(), f.den, basis_);
}
RationalFunction RationalFunction::imag_part() const {
    const Fraction& f = combined();
    return RationalFunction(f.im, Polynomial(), f.den, basis_);
}

RationalFunction RationalFunction::times(long number) const {
    RationalFunction r = *this;
    fmpz_t s;
    fmpz_init_set_si(s, number);
    for (auto& f : r.parts_) {
        f.re.scale(s);
        f.im.scale(s);
    }
    fmpz_clear(s);
    if (number == 0) r.parts_.clear();
    return r;
}

RationalFunction RationalFunction::times_ik_power(long k, int m) const {
    const Fraction& f = combined();
    // (ik)^m = k^m i^m
    fmpz_t km;
    fmpz_init(km);
    fmpz_set_si(km, k);
    fmpz_pow_ui(km, km, static_cast<ulong>(m));
    Polynomial re = f.re, im = f.im;
    re.scale(km);
    im.scale(km);
    fmpz_clear(km);
    switch (m % 4) {
        case 0:
            return RationalFunction(std::move(re), std::move(im), f.den, basis_);
        case 1:
            return RationalFunction(std::move(im.negate()), std::move(re), f.den, basis_);
        case 2:
            return RationalFunction(std::move(re.negate()), std::move(im.negate()), f.den, basis_);
        default:
            return RationalFunction(std::move(im), std::move(re.negate()), f.den, basis_);
    }
}

bool is_exp_stand_in(const ex& s) { return ExpGenerators::shared().is_generator(s); }

ex RationalFunction::numerator() const {
    const Fraction& f = combined();
    return basis_ ? ExpGenerators::shared().restore(Polynomial::to_ex(f.re, f.im, basis_->variables())) : ex(0);
}

RationalFunction RationalFunction::canonical() const {
    const Fraction& f = combined();
    if (f.is_zero()) return RationalFunction();
    Polynomial re = f.re, im = f.im, qre, qim;
    std::vector<unsigned> den = f.den;
    // The basis factors are real, so re + i im is divisible by one iff both
    // parts are.
    for (std::size_t i = 0; i < den.size(); ++i) {
        const Polynomial& factor = basis_->polynomial_power(i, 1);
        while (den[i] > 0 && Polynomial::divides(re, factor, qre) && Polynomial::divides(im, factor, qim)) {
            re = std::move(qre);
            im = std::move(qim);
            --den[i];
        }
    }
    return RationalFunction(std::move(re), std::move(im), std::move(den), basis_);
}

ex RationalFunction::denominator() const {
    const Fraction& f = combined();
    ex d = 1;
    for (std::size_t i = 0; i < f.den.size(); ++i)
        if (f.den[i] > 0) d *= pow(basis_->factor(i), f.den[i]);
    return ExpGenerators::shared().restore(d);
}

ex RationalFunction::to_ex() const { return is_zero() ? ex(0) : numerator() / denominator(); }

}  // namespace bristlebot
