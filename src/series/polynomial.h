// Polynomial: an element of Q[x_0, ..., x_7], the numerators of the
// symbolic ring, stored as a FLINT fmpq_mpoly (an integer polynomial times a
// rational content, FLINT's Monagan-Pearce heap products, exact division).
// PolynomialContext is the FLINT context of that ring: eight variables in
// lexicographic order, read-only once made, so one process-wide instance
// serves every derivation (and every thread); which symbol is variable i is
// the business of a VariableSet, one per derivation.
// Both are thin RAII wrappers: init in the constructor, clear in the
// destructor, moves that steal the FLINT struct.
#pragma once

#include <flint/fmpq.h>
#include <flint/fmpq_mpoly.h>
#include <flint/fmpz.h>

#include <cln/integer.h>
#include <cln/rational.h>
#include <ginac/ginac.h>

#include <cstddef>
#include <vector>

namespace bristlebot {

// Conversions between CLN and FLINT integers and rationals (limb by limb).
void to_fmpz(fmpz_t out, const cln::cl_I& x);
cln::cl_I to_cl_I(const fmpz_t x);
void to_fmpq(fmpq_t out, const cln::cl_RA& x);
cln::cl_RA to_cl_RA(const fmpq_t x);

class VariableSet {
public:
    static constexpr std::size_t max_variables = 8;
    // Index of symbol s (registered on first use).
    std::size_t index_of(const GiNaC::ex& s);
    const GiNaC::ex& variable(std::size_t i) const { return vars_[i]; }
    std::size_t size() const { return vars_.size(); }

private:
    std::vector<GiNaC::ex> vars_;
};

class PolynomialContext {
public:
    PolynomialContext();
    ~PolynomialContext();
    PolynomialContext(const PolynomialContext&) = delete;
    PolynomialContext& operator=(const PolynomialContext&) = delete;
    const fmpq_mpoly_ctx_struct* get() const { return ctx_; }
    static const PolynomialContext& shared();

private:
    fmpq_mpoly_ctx_t ctx_;
};

class Polynomial {
public:
    Polynomial() { fmpq_mpoly_init(p_, ctx()); }
    explicit Polynomial(const fmpq_t constant);
    ~Polynomial() { fmpq_mpoly_clear(p_, ctx()); }
    Polynomial(const Polynomial& o) {
        fmpq_mpoly_init(p_, ctx());
        fmpq_mpoly_set(p_, o.p_, ctx());
    }
    Polynomial(Polynomial&& o) noexcept {
        *p_ = *o.p_;
        fmpq_mpoly_init(o.p_, ctx());
    }
    Polynomial& operator=(const Polynomial& o) {
        if (this != &o) fmpq_mpoly_set(p_, o.p_, ctx());
        return *this;
    }
    Polynomial& operator=(Polynomial&& o) noexcept {
        if (this != &o) fmpq_mpoly_swap(p_, o.p_, ctx());
        return *this;
    }

    // A real expanded polynomial in registered symbols (rational numbers
    // only); its imaginary part goes to `imag` when given, else it is an
    // error.
    static Polynomial from_ex(const GiNaC::ex& expanded, VariableSet& vars, Polynomial* imag = nullptr);
    // sum of re_m + i im_m over the union of the monomials of re and im.
    static GiNaC::ex to_ex(const Polynomial& re, const Polynomial& im, const VariableSet& vars);

    bool is_zero() const { return fmpq_mpoly_is_zero(p_, ctx()) != 0; }
    std::size_t size() const { return static_cast<std::size_t>(fmpq_mpoly_length(p_, ctx())); }
    bool operator==(const Polynomial& o) const { return fmpq_mpoly_equal(p_, o.p_, ctx()) != 0; }

    // Exact division: true and q = a/b if b divides a.
    static bool divides(const Polynomial& a, const Polynomial& b, Polynomial& q) {
        return fmpq_mpoly_divides(q.p_, a.p_, b.p_, ctx()) != 0;
    }
    Polynomial& negate() {
        fmpq_mpoly_neg(p_, p_, ctx());
        return *this;
    }
    Polynomial& scale(const fmpz_t s) {
        fmpq_mpoly_scalar_mul_fmpz(p_, p_, s, ctx());
        return *this;
    }
    Polynomial& scale(const fmpq_t s) {
        fmpq_mpoly_scalar_mul_fmpq(p_, p_, s, ctx());
        return *this;
    }
    Polynomial& operator+=(const Polynomial& o) {
        fmpq_mpoly_add(p_, p_, o.p_, ctx());
        return *this;
    }
    Polynomial& operator-=(const Polynomial& o) {
        fmpq_mpoly_sub(p_, p_, o.p_, ctx());
        return *this;
    }
    friend Polynomial operator+(const Polynomial& a, const Polynomial& b) {
        Polynomial r;
        fmpq_mpoly_add(r.p_, a.p_, b.p_, ctx());
        return r;
    }
    friend Polynomial operator-(const Polynomial& a, const Polynomial& b) {
        Polynomial r;
        fmpq_mpoly_sub(r.p_, a.p_, b.p_, ctx());
        return r;
    }
    friend Polynomial operator*(const Polynomial& a, const Polynomial& b) {
        Polynomial r;
        fmpq_mpoly_mul(r.p_, a.p_, b.p_, ctx());
        return r;
    }

    fmpq_mpoly_struct* get() { return p_; }
    const fmpq_mpoly_struct* get() const { return p_; }
    static const fmpq_mpoly_ctx_struct* ctx() { return PolynomialContext::shared().get(); }

private:
    fmpq_mpoly_t p_;
};

}  // namespace bristlebot
