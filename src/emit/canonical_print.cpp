#include "emit/canonical_print.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

namespace bristlebot {

using namespace GiNaC;

namespace {

std::string number(const numeric& n) {
    std::ostringstream s;
    s << dflt << ex(n);
    return s.str();
}

bool needs_parens_as_factor(const ex& e) {
    return is_a<add>(e) || (is_a<numeric>(e) && (ex_to<numeric>(e).is_negative() || !ex_to<numeric>(e).is_integer()));
}

std::string print(const ex& e);
std::string print_add(const ex& e);

std::string factor_string(const ex& e) {
    const std::string s = print(e);
    return needs_parens_as_factor(e) || is_a<mul>(e) ? "(" + s + ")" : s;
}

std::string power_string(const ex& base, const ex& expo);
std::string print_power(const ex& e) { return power_string(e.op(0), e.op(1)); }

// +1 or -1 at a fixed generic point: the sign convention for sums inside
// products (GiNaC may store a sum a either as a or as -(-a)).
int sum_sign(const ex& a) {
    std::map<std::string, ex> by_name;
    for (const_preorder_iterator it = a.preorder_begin(); it != a.preorder_end(); ++it)
        if (is_a<symbol>(*it)) by_name.emplace(ex_to<symbol>(*it).get_name(), *it);
    exmap point;
    int i = 0;
    for (const auto& [name, sym] : by_name) point[sym] = numeric(2 * i + 3, i + 5), ++i;
    const ex v = a.subs(point).evalf().real_part();
    return is_a<numeric>(v) && ex_to<numeric>(v).is_negative() ? -1 : 1;
}

std::string power_string(const ex& base, const ex& expo) {
    if (expo.is_equal(numeric(1, 2))) return "sqrt(" + print(base) + ")";
    std::string b = print(base);
    if (is_a<add>(base) || is_a<mul>(base) || is_a<power>(base) || is_a<numeric>(base)) b = "(" + b + ")";
    if (expo.is_equal(1)) return b;
    std::string x = print(expo);
    if (!(is_a<numeric>(expo) && ex_to<numeric>(expo).is_pos_integer())) x = "(" + x + ")";
    return b + "^" + x;
}

std::string print_mul(const ex& e) {
    numeric coeff = 1;
    std::vector<std::string> factors;
    for (const ex& f : e) {
        if (is_a<numeric>(f)) {
            coeff *= ex_to<numeric>(f);
            continue;
        }
        ex base = f, expo = 1;
        if (is_a<power>(f)) base = f.op(0), expo = f.op(1);
        const bool integer_power = is_a<numeric>(expo) && ex_to<numeric>(expo).is_integer();
        if (is_a<add>(base) && integer_power && sum_sign(base) < 0) {
            base = expand(-base);
            if (ex_to<numeric>(expo).is_odd()) coeff = -coeff;
        }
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
    // Sort by text without a leading sign, so that x and -x sit together.
    std::sort(terms.begin(), terms.end(), [](const std::string& a, const std::string& b) {
        const std::string ua = a[0] == '-' ? a.substr(1) : a, ub = b[0] == '-' ? b.substr(1) : b;
        return ua != ub ? ua < ub : a < b;
    });
    std::string out;
    for (const auto& t : terms) {
        if (out.empty()) out = t;
        else out += (t[0] == '-' ? "" : "+") + t;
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

}  // namespace

std::string canonical_string(const ex& e) { return print(e); }

}  // namespace bristlebot
