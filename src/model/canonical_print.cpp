#include "model/canonical_print.h"

#include <cln/integer.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

namespace bristlebot {

using namespace GiNaC;

namespace {

std::string number(const numeric& n) {
    // Most coefficients are small rationals: printed as GiNaC prints them
    // ("-3", "5/4") without a stream per number.
    const auto fits_long = [](const numeric& i) { return cln::integer_length(cln::the<cln::cl_I>(i.to_cl_N())) < 63; };
    if (n.is_rational()) {
        const numeric p = n.numer(), q = n.denom();
        if (fits_long(p) && fits_long(q)) {
            std::string s = std::to_string(p.to_long());
            if (!q.is_equal(numeric(1))) s += "/" + std::to_string(q.to_long());
            return s;
        }
    }
    std::ostringstream s;
    s << dflt << ex(n);
    return s.str();
}

bool needs_parens_as_factor(const ex& e) {
    return is_a<add>(e) || (is_a<numeric>(e) && (ex_to<numeric>(e).is_negative() || !ex_to<numeric>(e).is_integer()));
}

std::string print(const ex& e);
std::string print_add(const ex& e);

// The order of the terms of a sum: by text without a leading sign, so that
// x and -x sit together, then by the sign.
void sort_terms(std::vector<std::string>& terms) {
    std::sort(terms.begin(), terms.end(), [](const std::string& a, const std::string& b) {
        std::string_view ua(a), ub(b);
        if (!ua.empty() && ua[0] == '-') ua.remove_prefix(1);
        if (!ub.empty() && ub[0] == '-') ub.remove_prefix(1);
        const int c = ua.compare(ub);
        return c != 0 ? c < 0 : a < b;
    });
}

std::string factor_string(const ex& e) {
    const std::string s = print(e);
    return needs_parens_as_factor(e) || is_a<mul>(e) ? "(" + s + ")" : s;
}

std::string power_string(const ex& base, const ex& expo);
std::string print_power(const ex& e) { return power_string(e.op(0), e.op(1)); }

// +1 or -1 at a fixed generic point: the sign convention for sums inside
// products (GiNaC may store a sum a either as a or as -(-a)).
// The generic point: the i-th symbol in name order takes (2i + 3)/(i + 5).
// Fast path: a polynomial (rational coefficients, whole powers of symbols)
// evaluated in doubles, with the sum of the terms' magnitudes. Where the
// value exceeds a margin (1e-10 of that sum, more for huge sums), rounding cannot have changed its sign:
// it is the sign of the exact value, which the evaluation at GiNaC's
// precision in sum_sign finds too. Otherwise, or for any other expression,
// that evaluation decides.
bool double_sign(const ex& a, int& sign) {
    if (!is_a<add>(a)) return false;
    std::map<std::string, std::pair<ex, double>> value_of;
    for (const_preorder_iterator it = a.preorder_begin(); it != a.preorder_end(); ++it) {
        if (!is_a<symbol>(*it)) continue;
        const auto [entry, added] = value_of.emplace(ex_to<symbol>(*it).get_name(), std::make_pair(*it, 0.0));
        if (!added && !entry->second.first.is_equal(*it)) return false;  // two symbols of one name
    }
    int i = 0;
    for (auto& [name, v] : value_of) v.second = double(2 * i + 3) / double(i + 5), ++i;
    auto factor_value = [&](const ex& f, double& out) {
        if (is_a<numeric>(f)) {
            const numeric& n = ex_to<numeric>(f);
            if (!n.is_rational()) return false;
            out = n.to_double();
            return true;
        }
        ex base = f, expo = 1;
        if (is_a<power>(f)) base = f.op(0), expo = f.op(1);
        if (!is_a<symbol>(base) || !is_a<numeric>(expo) || !ex_to<numeric>(expo).is_integer()) return false;
        out = std::pow(value_of[ex_to<symbol>(base).get_name()].second, ex_to<numeric>(expo).to_int());
        return true;
    };
    double sum = 0, magnitude = 0;
    std::size_t terms = 0, most_factors = 1;
    for (const ex& term : a) {
        double t = 1, f = 0;
        if (is_a<mul>(term)) {
            for (const ex& x : term) {
                if (!factor_value(x, f)) return false;
                t *= f;
            }
            most_factors = std::max(most_factors, term.nops());
        } else {
            if (!factor_value(term, f)) return false;
            t = f;
        }
        sum += t;
        magnitude += std::abs(t);
        ++terms;
    }
    // Each term is within (factors + 2) roundings of its value, the sum within
    // `terms` more: far below this margin.
    const double margin = std::max(1e-10, 1e-14 * double(terms + most_factors)) * magnitude;
    if (!std::isfinite(sum) || !std::isfinite(magnitude) || !(std::abs(sum) > margin)) return false;
    sign = sum < 0 ? -1 : 1;
    return true;
}

int sum_sign(const ex& a) {
    int sign = 0;
    if (double_sign(a, sign)) return sign;
    std::map<std::string, ex> by_name;
    for (const_preorder_iterator it = a.preorder_begin(); it != a.preorder_end(); ++it)
        if (is_a<symbol>(*it)) by_name.emplace(ex_to<symbol>(*it).get_name(), *it);
    // The first point is the one double_sign uses. Where the sum vanishes
    // there (exactly, or to within the rounding of its terms), its sign at
    // that point would be round-off in GiNaC's term order, which differs
    // from run to run: the next points decide instead (a sum that is not
    // the zero function is nonzero at almost every point).
    for (int attempt = 0; attempt < 6; ++attempt) {
        exmap point;
        int i = 0;
        for (const auto& [name, sym] : by_name)
            point[sym] = attempt == 0 ? numeric(2 * i + 3, i + 5) : numeric(7 * i + 11 * attempt + 2, 3 * i + 13), ++i;
        const ex exact = a.subs(point);
        if (is_a<numeric>(exact) && ex_to<numeric>(exact).is_rational()) {
            const numeric& n = ex_to<numeric>(exact);
            if (!n.is_zero()) return n.is_negative() ? -1 : 1;
            continue;
        }
        const ex v = exact.evalf().real_part();
        if (!is_a<numeric>(v)) return 1;
        double magnitude = 0;
        for (const ex& term : a) {
            const ex t = term.subs(point).evalf();
            if (is_a<numeric>(t)) magnitude += std::abs(ex_to<numeric>(t).to_double());
        }
        const double value = ex_to<numeric>(v).to_double();
        if (std::abs(value) > 1e-12 * magnitude) return value < 0 ? -1 : 1;
    }
    return 1;
}

}  // namespace

int canonical_sum_sign(const ex& a) { return sum_sign(a); }

std::pair<ex, ex> written_quotient(const ex& e) {
    const auto denominator_factor = [](const ex& f) {
        return is_a<power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_negative();
    };
    if (denominator_factor(e)) return {1, pow(e.op(0), -e.op(1))};
    if (!is_a<mul>(e)) return {e, 1};
    ex numerator = 1, denominator = 1;
    for (const ex& f : e) {
        if (denominator_factor(f))
            denominator *= pow(f.op(0), -f.op(1));
        else
            numerator *= f;
    }
    return {numerator, denominator};
}

namespace {

std::string power_string(const ex& base, const ex& expo) {
    if (expo.is_equal(numeric(1, 2))) return "sqrt(" + print(base) + ")";
    std::string b = print(base);
    if (is_a<add>(base) || is_a<mul>(base) || is_a<power>(base) || is_a<numeric>(base)) b = "(" + b + ")";
    if (expo.is_equal(1)) return b;
    std::string x = print(expo);
    if (!(is_a<numeric>(expo) && ex_to<numeric>(expo).is_pos_integer())) x = "(" + x + ")";
    return b + "^" + x;
}

// One factor of a product as base^expo, with a sum base of negative
// leading sign negated (its sign moved into coeff) so that equal products
// print equally. Numeric factors multiply into coeff; returns false then.
bool split_factor(const ex& f, numeric& coeff, ex& base, ex& expo) {
    if (is_a<numeric>(f)) {
        coeff *= ex_to<numeric>(f);
        return false;
    }
    base = f, expo = 1;
    if (is_a<power>(f)) base = f.op(0), expo = f.op(1);
    const bool integer_power = is_a<numeric>(expo) && ex_to<numeric>(expo).is_integer();
    if (is_a<add>(base) && integer_power && sum_sign(base) < 0) {
        base = expand(-base);
        if (ex_to<numeric>(expo).is_odd()) coeff = -coeff;
    }
    return true;
}

std::string print_mul(const ex& e) {
    numeric coeff = 1;
    std::vector<std::string> factors;
    for (const ex& f : e) {
        ex base, expo;
        if (!split_factor(f, coeff, base, expo)) continue;
        factors.push_back(is_a<power>(f) ? power_string(base, expo)
                                         : (is_a<add>(base) ? "(" + print(base) + ")" : factor_string(base)));
    }
    std::sort(factors.begin(), factors.end());
    std::string body;
    for (const auto& f : factors) body += (body.empty() ? "" : "*") + f;
    if (coeff.is_equal(1)) return body;
    if (coeff.is_equal(-1)) return "-" + body;
    const std::string c = number(coeff);
    const bool plain = coeff.is_rational() && coeff.imag().is_zero();
    return (plain ? c : "(" + c + ")") + "*" + body;
}

std::string print_add(const ex& e) {
    std::vector<std::string> terms;
    for (const ex& t : e) terms.push_back(print(t));
    sort_terms(terms);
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

std::string print(const ex& e) {
    if (is_a<numeric>(e)) return number(ex_to<numeric>(e));
    if (is_a<symbol>(e)) return ex_to<symbol>(e).get_name();
    if (is_a<add>(e)) return print_add(e);
    if (is_a<mul>(e)) return print_mul(e);
    if (is_a<power>(e)) return print_power(e);
    if (is_a<function>(e)) {
        std::string s = ex_to<function>(e).get_name() + "(";
        for (std::size_t i = 0; i < e.nops(); ++i) s += (i ? "," : "") + print(e.op(i));
        return s + ")";
    }
    std::ostringstream s;
    s << dflt << e;
    return s.str();
}

// --- LaTeX ------------------------------------------------------------------
// The same canonical order (terms sorted by their text without sign, factors
// sorted by text, sums in products with the sign convention of sum_sign),
// typeset: fractions, \sqrt, ^{...}, TeX names of symbols, no '*'.

std::string latex(const ex& e);

std::string latex_numeric(const numeric& n) {
    if (n.is_integer()) return number(n);
    if (n.is_rational()) {
        const std::string sign = n.is_negative() ? "-" : "";
        return sign + "\\frac{" + number(abs(n.numer())) + "}{" + number(n.denom()) + "}";
    }
    std::ostringstream s;
    s << GiNaC::latex << ex(n);
    return s.str();
}

bool latex_needs_parens_as_base(const ex& b) {
    return is_a<add>(b) || is_a<mul>(b) || is_a<power>(b) ||
           (is_a<numeric>(b) && (ex_to<numeric>(b).is_negative() || !ex_to<numeric>(b).is_integer()));
}

std::string latex_power(const ex& base, const ex& expo) {
    if (expo.is_equal(numeric(1, 2))) return "\\sqrt{" + latex(base) + "}";
    std::string b = latex(base);
    if (latex_needs_parens_as_base(base)) b = "\\left(" + b + "\\right)";
    if (expo.is_equal(1)) return b;
    return b + "^{" + latex(expo) + "}";
}

// A product of `factors` (the operands of a mul, or a single power).
std::string latex_mul(const exvector& factors) {
    numeric coeff = 1;
    std::vector<std::string> num, den;
    for (const ex& f : factors) {
        ex base, expo;
        if (!split_factor(f, coeff, base, expo)) continue;
        if (is_a<numeric>(expo) && ex_to<numeric>(expo).is_negative())
            den.push_back(latex_power(base, -expo));
        else if (is_a<add>(base) && expo.is_equal(1))
            num.push_back("\\left(" + latex(base) + "\\right)");
        else
            num.push_back(latex_power(base, expo));
    }
    if (!coeff.is_real() || !coeff.is_rational()) {  // a float or complex coefficient: a plain factor
        num.insert(num.begin(), "\\left(" + latex_numeric(coeff) + "\\right)");
        coeff = 1;
    }
    std::sort(num.begin(), num.end());
    std::sort(den.begin(), den.end());
    const std::string sign = coeff.is_negative() ? "-" : "";
    const numeric a = abs(coeff);
    if (!a.numer().is_equal(1)) num.insert(num.begin(), number(a.numer()));
    if (!a.denom().is_equal(1)) den.insert(den.begin(), number(a.denom()));
    auto join = [](const std::vector<std::string>& v) {
        std::string s;
        for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
        return s.empty() ? std::string("1") : s;
    };
    if (den.empty()) return sign + join(num);
    return sign + "\\frac{" + join(num) + "}{" + join(den) + "}";
}

std::string latex_add(const ex& e) {
    std::vector<std::string> terms;
    for (const ex& t : e) terms.push_back(latex(t));
    sort_terms(terms);
    std::string out;
    for (const auto& t : terms) out += (out.empty() || t[0] == '-' ? "" : "+") + t;
    return out;
}

std::string latex_function(const ex& e) {
    static const std::map<std::string, std::string> names = {
        {"sin", "\\sin"}, {"cos", "\\cos"},   {"tan", "\\tan"},   {"atan", "\\arctan"}, {"exp", "\\exp"},
        {"log", "\\log"}, {"sinh", "\\sinh"}, {"cosh", "\\cosh"}, {"tanh", "\\tanh"}};
    const std::string name = ex_to<function>(e).get_name();
    std::string args;
    for (std::size_t i = 0; i < e.nops(); ++i) args += (i ? ", " : "") + latex(e.op(i));
    if (name == "abs") return "\\left|" + args + "\\right|";
    auto it = names.find(name);
    return (it != names.end() ? it->second : "\\operatorname{" + name + "}") + "\\left(" + args + "\\right)";
}

std::string latex(const ex& e) {
    if (is_a<numeric>(e)) return latex_numeric(ex_to<numeric>(e));
    if (is_a<add>(e)) return latex_add(e);
    if (is_a<mul>(e)) return latex_mul(exvector(e.begin(), e.end()));
    if (is_a<power>(e)) {
        if (is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_negative()) return latex_mul({e});
        return latex_power(e.op(0), e.op(1));
    }
    if (is_a<function>(e)) return latex_function(e);
    std::ostringstream s;  // symbols (their TeX names) and constants such as Pi
    s << GiNaC::latex << e;
    return s.str();
}

}  // namespace

std::string canonical_string(const ex& e) { return print(e); }
std::string canonical_latex(const ex& e) { return latex(e); }

exvector canonical_operands(const ex& e) {
    std::vector<std::pair<std::string, ex>> keyed;
    for (const ex& x : e) keyed.push_back({print(x), x});
    std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    exvector out;
    for (const auto& [k, x] : keyed) out.push_back(x);
    return out;
}

}  // namespace bristlebot
