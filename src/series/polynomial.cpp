#include "series/polynomial.h"

#include "model/canonical_print.h"
#include "series/irrational_constant.h"

#include "base/errors.h"

#include <stdexcept>

#include <cln/integer.h>
#include <cln/rational.h>
#include <cln/real.h>

#include <map>

namespace bristlebot {

using namespace GiNaC;

std::size_t VariableSet::index_of(const ex& s) {
    for (std::size_t i = 0; i < vars_.size(); ++i)
        if (vars_[i].is_equal(s)) return i;
    if (vars_.size() == max_variables) throw ModelError("more than 8 free symbols in one derivation are not supported");
    vars_.push_back(s);
    return vars_.size() - 1;
}

PolynomialContext::PolynomialContext() { fmpq_mpoly_ctx_init(ctx_, VariableSet::max_variables, ORD_LEX); }
PolynomialContext::~PolynomialContext() { fmpq_mpoly_ctx_clear(ctx_); }

const PolynomialContext& PolynomialContext::shared() {
    static const PolynomialContext context;
    return context;
}

Polynomial::Polynomial(const fmpq_t constant) {
    fmpq_mpoly_init(p_, ctx());
    fmpq_mpoly_set_fmpq(p_, constant, ctx());
}

void to_fmpz(fmpz_t out, const cln::cl_I& x) {
    if (cln::integer_length(x) < 63) {
        fmpz_set_si(out, cln::cl_I_to_long(x));
        return;
    }
    const cln::cl_I a = cln::abs(x);
    const std::size_t words = (cln::integer_length(a) + 63) / 64;
    std::vector<ulong> limbs(words);
    for (std::size_t i = 0; i < words; ++i) limbs[i] = cln::cl_I_to_UQ(cln::ldb(a, cln::cl_byte(64, 64 * i)));
    fmpz_set_ui_array(out, limbs.data(), static_cast<slong>(words));
    if (cln::minusp(x)) fmpz_neg(out, out);
}

cln::cl_I to_cl_I(const fmpz_t x) {
    if (fmpz_fits_si(x)) return cln::cl_I(static_cast<long>(fmpz_get_si(x)));
    fmpz_t a;
    fmpz_init(a);
    fmpz_abs(a, x);
    const std::size_t words = (fmpz_bits(a) + 63) / 64;
    std::vector<ulong> limbs(words);
    fmpz_get_ui_array(limbs.data(), static_cast<slong>(words), a);
    fmpz_clear(a);
    cln::cl_I r = 0;
    for (std::size_t i = words; i-- > 0;) r = cln::ash(r, 64) + cln::cl_I(static_cast<unsigned long>(limbs[i]));
    return fmpz_sgn(x) < 0 ? -r : r;
}

void to_fmpq(fmpq_t out, const cln::cl_RA& x) {
    to_fmpz(fmpq_numref(out), cln::numerator(x));
    to_fmpz(fmpq_denref(out), cln::denominator(x));
}

cln::cl_RA to_cl_RA(const fmpq_t x) { return to_cl_I(fmpq_numref(x)) / to_cl_I(fmpq_denref(x)); }

namespace {
using Exponents = std::vector<ulong>;

// Adds c * monomial(exponents) to p (terms are combined afterwards).
void push(Polynomial& p, const cln::cl_RA& c, Exponents& exponents) {
    if (cln::zerop(c)) return;
    fmpq_t q;
    fmpq_init(q);
    to_fmpq(q, c);
    fmpq_mpoly_push_term_fmpq_ui(p.get(), q, exponents.data(), Polynomial::ctx());
    fmpq_clear(q);
}
}  // namespace

Polynomial Polynomial::from_ex(const ex& e, VariableSet& vars, Polynomial* imag) {
    Polynomial re, im;
    auto monomial = [&](const ex& m) {
        cln::cl_N coeff = 1;
        Exponents exponents(VariableSet::max_variables, 0);
        auto factor = [&](const ex& f) {
            if (is_a<numeric>(f)) {
                coeff = coeff * ex_to<numeric>(f).to_cl_N();
                return;
            }
            ex base = f;
            long p = 1;
            if (is_a<power>(f)) {
                base = f.op(0);
                if (!is_a<numeric>(f.op(1)) || !ex_to<numeric>(f.op(1)).is_pos_integer())
                    throw IrrationalConstant("the constant " + canonical_string(f) +
                                             " is not a rational function of the parameters");
                p = ex_to<numeric>(f.op(1)).to_long();
            }
            if (!is_a<symbol>(base) && !is_a<function>(base) && !is_a<constant>(base))
                throw ModelError("not an expanded polynomial");
            exponents[vars.index_of(base)] += static_cast<ulong>(p);
        };
        if (is_a<mul>(m))
            for (const ex& f : m) factor(f);
        else
            factor(m);
        const numeric c(coeff);
        if (!c.real().is_rational() || !c.imag().is_rational())
            throw ModelError("a coefficient of the model is not a rational number");
        push(re, cln::the<cln::cl_RA>(cln::realpart(coeff)), exponents);
        push(im, cln::the<cln::cl_RA>(cln::imagpart(coeff)), exponents);
    };
    if (is_a<add>(e))
        for (const ex& t : e) monomial(t);
    else if (!e.is_zero())
        monomial(e);
    fmpq_mpoly_sort_terms(re.get(), ctx());
    fmpq_mpoly_sort_terms(im.get(), ctx());
    fmpq_mpoly_combine_like_terms(re.get(), ctx());
    fmpq_mpoly_combine_like_terms(im.get(), ctx());
    if (imag)
        *imag = std::move(im);
    else if (!im.is_zero())
        throw InternalError("a real polynomial has an imaginary part");
    return re;
}

ex Polynomial::to_ex(const Polynomial& re, const Polynomial& im, const VariableSet& vars) {
    // Monomial -> (real, imaginary) coefficient; ordered so that the terms
    // are built in the same order on every run.
    std::map<Exponents, std::pair<cln::cl_RA, cln::cl_RA>> terms;
    fmpq_t q;
    fmpq_init(q);
    for (int part = 0; part < 2; ++part) {
        const Polynomial& p = part == 0 ? re : im;
        for (slong t = 0; t < fmpq_mpoly_length(p.get(), ctx()); ++t) {
            Exponents exponents(VariableSet::max_variables, 0);
            fmpq_mpoly_get_term_exp_ui(exponents.data(), p.get(), t, ctx());
            fmpq_mpoly_get_term_coeff_fmpq(q, p.get(), t, ctx());
            auto& c = terms.emplace(exponents, std::make_pair(cln::cl_RA(0), cln::cl_RA(0))).first->second;
            (part == 0 ? c.first : c.second) = to_cl_RA(q);
        }
    }
    fmpq_clear(q);
    // Built as (monomial, coefficient) pairs, each monomial one product of
    // powers: GiNaC evaluates every term once, not once per factor.
    epvector sum;
    sum.reserve(terms.size());
    ex constant = 0;
    exvector factors;
    for (const auto& [exponents, c] : terms) {
        const numeric coefficient(cln::complex(c.first, c.second));
        factors.clear();
        for (std::size_t i = 0; i < vars.size(); ++i) {
            if (exponents[i] == 1)
                factors.push_back(vars.variable(i));
            else if (exponents[i])
                factors.push_back(pow(vars.variable(i), static_cast<int>(exponents[i])));
        }
        if (factors.empty())
            constant = coefficient;
        else
            sum.emplace_back(factors.size() == 1 ? factors[0] : ex(mul(factors)), coefficient);
    }
    return add(std::move(sum), constant);
}

}  // namespace bristlebot
