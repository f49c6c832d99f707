#include "model/expression_reader.h"

#include "model/canonical_print.h"
#include "model/model.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <unordered_map>

namespace bristlebot {

using namespace GiNaC;

const std::vector<std::string>& language_functions() {
    static const std::vector<std::string> names{"sin", "cos",  "tan",  "atan", "exp",
                                                "log", "sqrt", "sinh", "cosh", "tanh"};
    return names;
}

const std::set<std::string>& reserved_names() {
    static const std::set<std::string> names = [] {
        std::set<std::string> s(language_functions().begin(), language_functions().end());
        for (const char* n : {"Pi", "pi", "I", "Euler", "Catalan", "tau"}) s.insert(n);
        return s;
    }();
    return names;
}

int provable_sign(const ex& e, const std::function<bool(const ex&)>& positive) {
    if (is_a<numeric>(e)) {
        const numeric& x = ex_to<numeric>(e);
        if (!x.is_real() || x.is_zero()) return 0;
        return x.is_positive() ? 1 : -1;
    }
    if (is_a<constant>(e)) return e.is_equal(Pi) ? 1 : 0;
    if (is_a<symbol>(e)) return positive(e) ? 1 : 0;
    if (is_a<mul>(e)) {
        int sign = 1;
        for (std::size_t i = 0; i < e.nops(); ++i) {
            const int s = provable_sign(e.op(i), positive);
            if (s == 0) return 0;
            sign *= s;
        }
        return sign;
    }
    if (is_a<add>(e)) {
        const int first = provable_sign(e.op(0), positive);
        for (std::size_t i = 1; i < e.nops(); ++i)
            if (provable_sign(e.op(i), positive) != first) return 0;
        return first;
    }
    if (is_a<power>(e)) {
        const int base = provable_sign(e.op(0), positive);
        if (base > 0) return 1;
        const ex& expo = e.op(1);
        if (base < 0 && is_a<numeric>(expo) && ex_to<numeric>(expo).is_integer())
            return ex_to<numeric>(expo).is_even() ? 1 : -1;
        return 0;
    }
    if (is_ex_the_function(e, exp) || is_ex_the_function(e, cosh)) return 1;
    if (is_ex_the_function(e, sinh) || is_ex_the_function(e, tanh) || is_ex_the_function(e, atan))
        return provable_sign(e.op(0), positive);  // odd and increasing
    return 0;
}

namespace {

bool identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)); }
bool space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

class Reader {
public:
    Reader(const std::string& text, const ExpressionContext& c) : t_(text), c_(c) {}

    ex read() {
        const ex e = read_sum();
        skip();
        if (i_ < t_.size()) {
            const char ch = t_[i_];
            if (ch == ')') fail("unbalanced ')'");
            if (identifier_char(ch) || ch == '(') fail("an operator is missing before " + shown_here());
            fail("unexpected " + shown_here());
        }
        if (bare_tau_) fail("tau may appear only as sin(k*tau) or cos(k*tau)");
        facts(e);
        return e;
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        c_.fail(what);
        throw std::logic_error("ExpressionContext::fail returned");
    }

    void skip() {
        while (i_ < t_.size() && space(t_[i_])) ++i_;
    }
    bool at(char ch) {
        skip();
        return i_ < t_.size() && t_[i_] == ch;
    }
    std::string shown_here() const {
        const unsigned char u = static_cast<unsigned char>(t_[i_]);
        return u >= 32 && u < 127 ? "character '" + std::string(1, t_[i_]) + "'" : "byte " + std::to_string(u);
    }

    ex read_sum() {
        ex acc = read_product();
        for (;;) {
            if (at('+')) {
                ++i_;
                const ex r = read_product();
                acc = guarded([&] { return acc + r; });
            } else if (at('-')) {
                ++i_;
                const ex r = read_product();
                acc = guarded([&] { return acc - r; });
            } else {
                return acc;
            }
        }
    }

    ex read_product() {
        ex acc = read_signed();
        for (;;) {
            if (at('*')) {
                ++i_;
                const ex r = read_signed();
                acc = guarded([&] { return acc * r; });
            } else if (at('/')) {
                ++i_;
                const ex d = read_signed();
                if (d.is_zero()) fail("division by zero");
                acc = guarded([&] { return acc / d; });
            } else {
                return acc;
            }
        }
    }

    ex read_signed() {
        bool negative = false;
        while (at('-') || at('+')) negative ^= t_[i_++] == '-';
        const ex p = read_power();
        return negative ? -p : p;
    }

    ex read_power() {
        const ex base = read_atom();
        if (!at('^')) return base;
        facts(base);
        ++i_;
        const numeric a = exponent();
        if (!a.is_integer() && is_constant(base) && !base.is_zero() && provable_sign(base, c_.positive) < 0)
            fail("the fractional power " + quoted(base) + "^(" + canonical_string(a) +
                 ") is not a real number: its base is negative");
        if (base.is_zero() && a.is_negative()) fail("division by zero (0 to a negative power)");
        if (!a.is_integer() && is_constant(base) && !base.is_zero() && provable_sign(base, c_.positive) == 0)
            condition(base, false, canonical_string(base) + "^(" + canonical_string(a) + ")");
        const ex r = guarded([&] { return pow(base, a); });
        bounded_power(r);
        return r;
    }

    // GiNaC simplifies (x^a)^b to x^(ab): the product must stay within the limits too.
    void bounded_power(const ex& r) {
        if (!is_a<power>(r) || !is_a<numeric>(r.op(1))) return;
        const numeric x = ex_to<numeric>(r.op(1));
        if (!x.is_rational() || abs(x.numer()) > ModelLimits::max_exponent || x.denom() > ModelLimits::max_exponent)
            fail("exponent " + canonical_string(x) + " is beyond the limit " +
                 std::to_string(ModelLimits::max_exponent));
    }

    // N, -N, (N), (-N), (P/Q), (-P/Q): bounded, so that no exponent can ask for unbounded work.
    numeric exponent() {
        const std::string bad =
            "the exponent of '^' must be a rational number such as 3, -2 or (1/2) with numerator and denominator at "
            "most " +
            std::to_string(ModelLimits::max_exponent);
        auto integer = [&]() -> long {
            skip();
            const std::size_t b = i_;
            while (i_ < t_.size() && digit(t_[i_])) ++i_;
            const std::string d = t_.substr(b, i_ - b);
            if (d.empty() || d.size() > 6 || std::stol(d) > ModelLimits::max_exponent) fail(bad);
            return std::stol(d);
        };
        const bool paren = at('(');
        if (paren) ++i_;
        const bool minus = at('-');
        if (minus) ++i_;
        const long p = integer();
        long q = 1;
        if (paren && at('/')) {
            ++i_;
            q = integer();
            if (q == 0) fail("division by zero in the exponent");
        }
        if (paren) {
            if (!at(')')) fail(bad);
            ++i_;
        } else if (i_ < t_.size() && (t_[i_] == '.' || t_[i_] == '^' || identifier_char(t_[i_]))) {
            fail(bad);
        }
        return numeric(minus ? -p : p, q);
    }

    ex read_atom() {
        skip();
        if (i_ >= t_.size()) fail("an operand is missing at the end");
        const char ch = t_[i_];
        if (ch == '(') {
            open();
            const ex e = read_sum();
            close();
            return e;
        }
        if (digit(ch)) {
            const std::size_t b = i_;
            while (i_ < t_.size() && digit(t_[i_])) ++i_;
            if (i_ < t_.size() && (t_[i_] == '.' || identifier_char(t_[i_]))) {
                // The whole malformed token (`0.5`, `2x`), not its first character past the digits.
                const bool decimal = t_[i_] == '.';
                std::size_t e = i_ + 1;
                while (e < t_.size() && (t_[e] == '.' || identifier_char(t_[e]))) ++e;
                fail("malformed number '" + t_.substr(b, e - b) + "'" +
                     (decimal ? " (numbers are exact: write a fraction such as 3/2)" : ""));
            }
            return numeric(t_.substr(b, i_ - b).c_str());
        }
        if (identifier_start(ch)) {
            const std::size_t b = i_;
            while (i_ < t_.size() && identifier_char(t_[i_])) ++i_;
            const std::string n = t_.substr(b, i_ - b);
            std::size_t primes = 0;
            while (i_ < t_.size() && t_[i_] == '\'') ++i_, ++primes;
            if (primes == 0 && at('(')) return call(n);
            if (primes == 0 && n == "tau") {
                bare_tau_ = true;
                return c_.tau;
            }
            return c_.name(n, primes);
        }
        if (ch == '\'') fail("a prime (') must follow a function name");
        if (ch == ')') fail("an operand is missing before ')'");
        if (ch == '+' || ch == '-' || ch == '*' || ch == '/' || ch == '^')
            fail("an operand is missing before '" + std::string(1, ch) + "'");
        fail("unexpected " + shown_here());
    }

    void open() {
        ++i_;
        if (++depth_ > ModelLimits::max_nesting)
            fail("parentheses nested deeper than " + std::to_string(ModelLimits::max_nesting));
    }
    void close() {
        if (!at(')')) fail(i_ < t_.size() ? "expected ')' at " + shown_here() : "unbalanced '('");
        ++i_;
        --depth_;
    }

    static std::string function_list() {
        std::string s;
        for (const auto& f : language_functions()) s += (s.empty() ? "" : ", ") + f;
        return s;
    }

    ex call(const std::string& n) {
        const auto& fs = language_functions();
        if (n == "abs" || n == "sign")
            fail("'" + n + "' is not in the language: it is not smooth at 0, so " + n +
                 " of a function of the small parameter has no power series (write the sign as a parameter, or a "
                 "smooth law such as tanh)");
        if (std::find(fs.begin(), fs.end(), n) == fs.end()) {
            bool declared = true;
            try {
                c_.name(n, 0);
            } catch (...) {
                declared = false;
            }
            fail((declared ? "'" + n + "' is not a function" : "unknown function '" + n + "'") +
                 " (functions: " + function_list() + ")");
        }
        open();
        if (at(')')) fail("function '" + n + "' without an argument");
        const bool outer_tau = bare_tau_;
        bare_tau_ = false;
        const ex x = read_sum();
        close();
        facts(x);
        const bool arg_tau = bare_tau_;
        bare_tau_ = outer_tau;
        if (arg_tau && (n == "sin" || n == "cos")) return harmonic(n, x);
        if (arg_tau) fail("tau may appear only as sin(k*tau) or cos(k*tau) with an integer k");
        return apply(n, x);
    }

    // sin(k*tau), cos(k*tau): k a nonzero integer, |k| within the limit;
    // a negative k by parity (sin odd, cos even).
    ex harmonic(const std::string& n, const ex& x) {
        facts(x);
        const ex arg = expand(x);
        const ex k = arg.coeff(c_.tau, 1);
        if (!is_a<numeric>(k) || !ex_to<numeric>(k).is_integer() || !arg.is_equal(expand(k * c_.tau)))
            fail("tau may appear only as sin(k*tau) or cos(k*tau) with an integer k (found " + n + "(" +
                 canonical_string(x) + "))");
        const numeric kk = abs(ex_to<numeric>(k));
        if (kk > ModelLimits::max_harmonic)
            fail("harmonic " + canonical_string(kk) + " of tau is beyond the limit " +
                 std::to_string(ModelLimits::max_harmonic));
        if (c_.max_harmonic) *c_.max_harmonic = std::max(*c_.max_harmonic, static_cast<int>(kk.to_long()));
        const ex positive = kk * c_.tau;
        if (n == "cos") return cos(positive);
        return ex_to<numeric>(k).is_negative() ? -sin(positive) : sin(positive);
    }

    ex apply(const std::string& n, const ex& x) {
        if (n == "sqrt") {
            if (is_constant(x) && !x.is_zero() && provable_sign(x, c_.positive) < 0)
                fail("sqrt(" + canonical_string(x) + ") is not a real number: its argument is negative");
            if (is_constant(x) && !x.is_zero() && provable_sign(x, c_.positive) == 0)
                condition(x, false, "sqrt(" + canonical_string(x) + ")");
            return guarded([&] { return sqrt(x); });
        }
        if (n == "log" && is_constant(x)) {
            if (x.is_zero()) fail("log(0) is not a number");
            if (provable_sign(x, c_.positive) < 0)
                fail("log(" + canonical_string(x) + ") is not a real number: its argument is negative");
            if (provable_sign(x, c_.positive) == 0) condition(x, true, "log(" + canonical_string(x) + ")");
        }
        return guarded([&]() -> ex {
            if (n == "sin") return sin(x);
            if (n == "cos") return cos(x);
            if (n == "tan") return tan(x);
            if (n == "atan") return atan(x);
            if (n == "exp") return exp(x);
            if (n == "log") return is_constant(x) ? split_log(x) : log(x);
            if (n == "sinh") return sinh(x);
            if (n == "cosh") return cosh(x);
            return tanh(x);
        });
    }

    void condition(const ex& argument, bool strict, const std::string& written) {
        if (!c_.real_conditions) return;
        for (const RealCondition& r : *c_.real_conditions)
            if (r.argument.is_equal(argument) && r.strict == strict) return;
        c_.real_conditions->push_back({argument, strict, written});
    }

    // log of a constant over its provably positive factors, as a sum:
    // log(q b1^k1 b2^k2 ...) = log q + k1 log b1 + ..., and log q over the
    // primes of q. A constant's log then has one form however the model
    // writes it (log(a^2) and 2 log(a), log(6) and log(2) + log(3)), so the
    // exact rings, which hold each log as an independent symbol, see
    // identities among logs as identities. Exact for positive factors and
    // real exponents (principal branch); anything else stays log(x).
    ex split_log(const ex& x) {
        const exvector factors = is_a<mul>(x) ? exvector(x.begin(), x.end()) : exvector{x};
        numeric q = 1;
        ex sum = 0;
        for (const ex& f : factors) {
            if (is_a<numeric>(f)) {
                q *= ex_to<numeric>(f);
                continue;
            }
            const bool real_power = is_a<power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_rational();
            const ex base = real_power ? f.op(0) : f;
            if (provable_sign(base, c_.positive) <= 0) return log(x);
            sum += (real_power ? f.op(1) : ex(1)) * log(base);
        }
        if (!q.is_rational() || !q.is_positive()) return log(x);
        return sum + log_of_integer(q.numer()) - log_of_integer(q.denom());
    }
    // Trial division by the primes below 2^16; a larger cofactor stays one log.
    static ex log_of_integer(numeric n) {
        ex sum = 0;
        for (long p = 2; p < 65536 && numeric(p * p) <= n; p += p == 2 ? 1 : 2) {
            long k = 0;
            while (irem(n, numeric(p)).is_zero()) n = iquo(n, numeric(p)), ++k;
            if (k) sum += k * log(ex(p));
        }
        if (n != 1) sum += log(ex(n));
        return sum;
    }

    // GiNaC's evaluation of a node, its errors in the user's terms.
    template <class F>
    ex guarded(F&& build) {
        try {
            return build();
        } catch (const std::overflow_error&) {
        } catch (const pole_error&) {
        } catch (const std::domain_error&) {
        }
        fail("division by zero");
    }

    // What the checks need to know of a subexpression, computed once per
    // node of the DAG (the ex is kept so that its address is not reused).
    struct Facts {
        ex keep;
        std::size_t size = 1;  // tree nodes, capped at max_tree_size + 1
        bool constant = true;  // no function of tau, no small parameter, no tau
    };
    const Facts& facts(const ex& e) {
        const basic* key = &ex_to<basic>(e);
        auto it = facts_.find(key);
        if (it != facts_.end()) return it->second;
        Facts f;
        f.keep = e;
        constexpr std::size_t cap = max_expression_tree_size;
        if (is_a<symbol>(e)) f.constant = !c_.variable(e);
        for (std::size_t i = 0; i < e.nops(); ++i) {
            const Facts& o = facts(e.op(i));
            f.size = std::min(cap + 1, f.size + o.size);
            f.constant = f.constant && o.constant;
        }
        if (f.size > cap)
            fail("the expression is too large: more than " + std::to_string(cap) +
                 " operations once its abbreviations ('let') are substituted");
        return facts_.emplace(key, std::move(f)).first->second;
    }
    bool is_constant(const ex& e) { return facts(e).constant; }

    static std::string quoted(const ex& e) {
        const std::string s = canonical_string(e);
        return is_a<numeric>(e) && ex_to<numeric>(e).is_nonneg_integer() ? s : "(" + s + ")";
    }

    const std::string& t_;
    const ExpressionContext& c_;
    std::size_t i_ = 0;
    int depth_ = 0;
    bool bare_tau_ = false;  // tau read outside the argument of sin/cos
    std::unordered_map<const basic*, Facts> facts_;
};

}  // namespace

ex read_expression(const std::string& text, const ExpressionContext& context) { return Reader(text, context).read(); }

}  // namespace bristlebot
