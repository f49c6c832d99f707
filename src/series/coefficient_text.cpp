#include "series/coefficient_text.h"

#include "model/canonical_print.h"

#include <flint/fmpq.h>
#include <flint/fmpq_mpoly.h>
#include <flint/fmpz.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

namespace bristlebot {

using namespace GiNaC;

namespace {

const fmpq_mpoly_ctx_struct* ctx() { return Polynomial::ctx(); }

// RAII for the few FLINT scalars used here.
struct Rational {
    fmpq_t q;
    Rational() { fmpq_init(q); }
    ~Rational() { fmpq_clear(q); }
    Rational(const Rational&) = delete;
    Rational& operator=(const Rational&) = delete;
};

// A rational as canonical_print's number() writes it: "p" or "p/q", the
// sign in front; beyond 63 bits through GiNaC's own printing.
std::string number(const fmpq_t q) {
    if (fmpz_fits_si(fmpq_numref(q)) && fmpz_fits_si(fmpq_denref(q))) {
        std::string s = std::to_string(fmpz_get_si(fmpq_numref(q)));
        if (!fmpz_is_one(fmpq_denref(q))) s += "/" + std::to_string(fmpz_get_si(fmpq_denref(q)));
        return s;
    }
    return canonical_string(numeric(to_cl_RA(q)));
}

using Exponents = std::array<ulong, VariableSet::max_variables>;

// One term c * prod x_i^e_i as print_mul writes it (a lone number as
// number(), factors sorted by their text, the coefficient in front unless
// it is 1 or -1).
std::string term(const fmpq_t c, const Exponents& e, const std::vector<std::string>& names) {
    std::array<std::string, VariableSet::max_variables> factors;
    std::size_t n = 0;
    for (std::size_t v = 0; v < names.size(); ++v)
        if (e[v]) factors[n++] = e[v] == 1 ? names[v] : names[v] + "^" + std::to_string(e[v]);
    if (n == 0) return number(c);
    for (std::size_t i = 1; i < n; ++i)  // (at most 8: insertion sort)
        for (std::size_t j = i; j > 0 && factors[j] < factors[j - 1]; --j) std::swap(factors[j], factors[j - 1]);
    std::string body;
    for (std::size_t i = 0; i < n; ++i) {
        if (i) body += '*';
        body += factors[i];
    }
    if (fmpq_is_one(c)) return body;
    if (fmpz_equal_si(fmpq_numref(c), -1) && fmpz_is_one(fmpq_denref(c))) return "-" + body;
    return number(c) + "*" + body;
}

// The text of a polynomial of at least one term: its terms sorted as
// print_add sorts them (by the text without a leading sign, then by sign).
std::string polynomial_text(const fmpq_mpoly_struct* p, const std::vector<std::string>& names) {
    const slong length = fmpq_mpoly_length(p, ctx());
    std::vector<std::string> terms;
    terms.reserve(static_cast<std::size_t>(length));
    Rational c;
    Exponents e{};
    for (slong t = 0; t < length; ++t) {
        fmpq_mpoly_get_term_coeff_fmpq(c.q, p, t, ctx());
        fmpq_mpoly_get_term_exp_ui(e.data(), p, t, ctx());
        terms.push_back(term(c.q, e, names));
    }
    if (terms.size() == 1) return terms[0];
    std::sort(terms.begin(), terms.end(), [](const std::string& a, const std::string& b) {
        std::string_view ua(a), ub(b);
        if (!ua.empty() && ua[0] == '-') ua.remove_prefix(1);
        if (!ub.empty() && ub[0] == '-') ub.remove_prefix(1);
        const int r = ua.compare(ub);
        return r != 0 ? r < 0 : a < b;
    });
    std::size_t size = 0;
    for (const auto& t : terms) size += t.size() + 1;
    std::string out;
    out.reserve(size);
    for (const auto& t : terms) {
        if (!out.empty() && t[0] != '-') out += '+';
        out += t;
    }
    return out;
}

// canonical_print's sum_sign of a polynomial: its sign at the generic point
// where the i-th of its symbols in name order is (2i + 3)/(i + 5) (+1 at a
// zero). The printer decides that sign exactly (in doubles only when
// rounding cannot matter, else exactly): so does this, in doubles with a
// wider margin, else by FLINT's exact evaluation. 0: undecided (declined),
// also for a sum that vanishes at the point.
int generic_sign(const fmpq_mpoly_struct* p, const std::vector<std::string>& names) {
    std::array<slong, VariableSet::max_variables> degrees{};
    fmpq_mpoly_degrees_si(degrees.data(), p, ctx());
    std::vector<std::size_t> occurring;
    for (std::size_t v = 0; v < names.size(); ++v)
        if (degrees[v] > 0) occurring.push_back(v);
    std::sort(occurring.begin(), occurring.end(), [&](std::size_t a, std::size_t b) { return names[a] < names[b]; });
    std::array<double, VariableSet::max_variables> value{};
    std::array<long, VariableSet::max_variables> numerator{}, denominator{};
    for (std::size_t i = 0; i < occurring.size(); ++i) {
        numerator[occurring[i]] = static_cast<long>(2 * i + 3);
        denominator[occurring[i]] = static_cast<long>(i + 5);
        value[occurring[i]] = double(2 * i + 3) / double(i + 5);
    }
    const slong length = fmpq_mpoly_length(p, ctx());
    double sum = 0, magnitude = 0;
    Rational c;
    Exponents e{};
    for (slong t = 0; t < length; ++t) {
        fmpq_mpoly_get_term_coeff_fmpq(c.q, p, t, ctx());
        fmpq_mpoly_get_term_exp_ui(e.data(), p, t, ctx());
        double x = fmpq_get_d(c.q);
        for (const std::size_t v : occurring)
            if (e[v]) x *= std::pow(value[v], static_cast<int>(e[v]));
        sum += x;
        magnitude += std::abs(x);
    }
    // Each term is within a few dozen roundings of its value, the sum within
    // `length` more: far below 1e-8 of the magnitude.
    if (std::isfinite(sum) && std::isfinite(magnitude) && magnitude > 1e-250 && std::abs(sum) > 1e-8 * magnitude)
        return sum < 0 ? -1 : 1;
    std::array<Rational, VariableSet::max_variables> point;
    std::array<fmpq*, VariableSet::max_variables> values;
    for (std::size_t v = 0; v < VariableSet::max_variables; ++v) {
        if (numerator[v]) fmpq_set_si(point[v].q, numerator[v], static_cast<ulong>(denominator[v]));
        values[v] = point[v].q;
    }
    Rational r;
    if (!fmpq_mpoly_evaluate_all_fmpq(r.q, p, values.data(), ctx())) return 0;
    // 0 at the point: the printer keeps the sum's sign as GiNaC stored it,
    // which depends on GiNaC's term order.
    return fmpq_sgn(r.q);
}

// p divided by its content (gcd of the numerators over the lcm of the
// denominators, as GiNaC's integer_content) and by the sign of
// generic_sign: p = unit * primitive. False if the sign is undecided.
bool normalize(const Polynomial& p, Polynomial& primitive, fmpq_t unit, const std::vector<std::string>& names) {
    fmpq_mpoly_content(unit, p.get(), ctx());
    fmpq_mpoly_scalar_div_fmpq(primitive.get(), p.get(), unit, ctx());
    const int s = generic_sign(primitive.get(), names);
    if (s == 0) return false;
    if (s < 0) {
        primitive.negate();
        fmpq_neg(unit, unit);
    }
    return true;
}

}  // namespace

CoefficientText::CoefficientText(DenominatorBasis& basis) : basis_(basis) {}

const CoefficientText::FactorText& CoefficientText::factor(std::size_t i) {
    auto [it, added] = factors_.try_emplace(i);
    FactorText& f = it->second;
    if (!added) return f;
    const Polynomial& b = basis_.polynomial_power(i, 1);
    f.terms = b.size();
    if (f.terms == 1) {
        // A plain symbol (coefficient 1, one variable to the first power).
        Rational c;
        Exponents e{};
        fmpq_mpoly_get_term_coeff_fmpq(c.q, b.get(), 0, ctx());
        fmpq_mpoly_get_term_exp_ui(e.data(), b.get(), 0, ctx());
        std::size_t vars = 0;
        for (std::size_t v = 0; v < names_.size(); ++v)
            if (e[v]) {
                ++vars;
                f.variable = v;
                if (e[v] != 1) vars = 2;
            }
        f.symbol = f.ok = fmpq_is_one(c.q) && vars == 1;
        return f;
    }
    if (f.terms < 2) return f;
    Polynomial primitive;
    if (!normalize(b, primitive, f.unit, names_)) return f;
    f.body = polynomial_text(primitive.get(), names_);
    f.ok = true;
    return f;
}

std::optional<std::string> CoefficientText::text(const RationalFunction& x) {
    VariableSet& vars = basis_.variables();
    if (names_.size() != vars.size()) {
        names_.clear();
        factors_.clear();
        usable_ = true;
        for (std::size_t v = 0; v < vars.size(); ++v) {
            const ex& s = vars.variable(v);
            if (!is_a<symbol>(s) || is_exp_stand_in(s)) usable_ = false;
            names_.push_back(is_a<symbol>(s) ? ex_to<symbol>(s).get_name() : std::string());
        }
    }
    if (!usable_) return std::nullopt;
    const RationalFunction y = x.canonical();
    if (y.is_zero()) return std::string("0");
    if (!y.imaginary_numerator().is_zero()) return std::nullopt;
    const Polynomial& n = y.real_numerator();
    const std::vector<unsigned>& den = y.denominator_exponents();
    std::vector<std::size_t> used;
    for (std::size_t i = 0; i < den.size(); ++i)
        if (den[i] > 0) used.push_back(i);
    // No denominator: the numerator as it is (GiNaC extracts no content from
    // a lone sum, and the printer does not normalize its sign).
    if (used.empty()) return polynomial_text(n.get(), names_);

    Rational coeff;
    std::vector<std::string> factors;
    const std::size_t terms = n.size();
    Exponents monomial{};
    if (terms >= 2) {
        // A sum times basis powers: GiNaC moves its content into the
        // coefficient, the printer its sign (sum_sign).
        Polynomial primitive;
        if (!normalize(n, primitive, coeff.q, names_)) return std::nullopt;
        factors.push_back("(" + polynomial_text(primitive.get(), names_) + ")");
    } else {
        fmpq_mpoly_get_term_coeff_fmpq(coeff.q, n.get(), 0, ctx());
        fmpq_mpoly_get_term_exp_ui(monomial.data(), n.get(), 0, ctx());
        for (std::size_t v = 0; v < names_.size(); ++v)
            if (monomial[v])
                factors.push_back(monomial[v] == 1 ? names_[v] : names_[v] + "^" + std::to_string(monomial[v]));
    }
    Rational power;
    bool sum_powers = false;
    for (const std::size_t i : used) {
        const FactorText& f = factor(i);
        if (!f.ok) return std::nullopt;
        const std::string e = std::to_string(den[i]);
        if (f.symbol) {
            // A symbol of the numerator's monomial would merge with it.
            if (terms < 2 && monomial[f.variable]) return std::nullopt;
            factors.push_back(names_[f.variable] + "^(-" + e + ")");
        } else {
            // A numerator equal to the factor would merge with it (a reduced
            // coefficient has none; declined by size alone).
            if (terms == f.terms) return std::nullopt;
            factors.push_back("(" + f.body + ")^(-" + e + ")");
            fmpq_pow_si(power.q, f.unit, static_cast<slong>(den[i]));
            fmpq_div(coeff.q, coeff.q, power.q);
            sum_powers = true;
        }
    }
    // A lone power of a sum with coefficient +-1: whether GiNaC writes it as
    // a power (not sign-normalized) or as -1 times a power depends on its
    // term order.
    if (factors.size() == 1 && sum_powers && fmpz_is_one(fmpq_denref(coeff.q)) && fmpz_is_pm1(fmpq_numref(coeff.q)))
        return std::nullopt;
    // Two factors that print alike would have been merged by GiNaC.
    std::sort(factors.begin(), factors.end());
    if (std::adjacent_find(factors.begin(), factors.end()) != factors.end()) return std::nullopt;
    std::string body;
    std::size_t size = 0;
    for (const auto& f : factors) size += f.size() + 1;
    body.reserve(size);
    for (const auto& f : factors) {
        if (!body.empty()) body += '*';
        body += f;
    }
    if (fmpq_is_one(coeff.q)) return body;
    if (fmpz_equal_si(fmpq_numref(coeff.q), -1) && fmpz_is_one(fmpq_denref(coeff.q))) return "-" + body;
    return number(coeff.q) + "*" + body;
}

}  // namespace bristlebot
