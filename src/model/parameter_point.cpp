#include "model/parameter_point.h"
#include "model/canonical_print.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

namespace bristlebot {

using namespace GiNaC;

namespace {

// Digits from position i on; returns the end of the run.
std::size_t digit_run(const std::string& t, std::size_t i) {
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    return i;
}

// The value as typed, shortened for an error message.
std::string shown(const std::string& text) {
    std::string s;
    for (const char c : text) {
        if (s.size() >= 40) return s + "...";
        s += (c >= 0x20 && c < 0x7f) ? c : '?';
    }
    return s;
}

}  // namespace

numeric parse_exact_number(const std::string& text, const std::string& what) {
    // A hand-written scanner, not std::regex: libstdc++'s regex recurses per
    // character and overflows the stack on long input. A value longer than
    // this is a typo, not a parameter.
    constexpr std::size_t max_length = 1000;
    if (text.size() > max_length)
        throw UsageError("value for " + what + " is too long (" + std::to_string(text.size()) +
                         " characters, at most " + std::to_string(max_length) + ")");
    const auto malformed = [&]() {
        return UsageError("malformed number for " + what + ": '" + shown(text) +
                          "' (expected a rational like 3/2 or a decimal like 0.25)");
    };
    std::size_t i = 0;
    const bool negative = i < text.size() && text[i] == '-';
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    const std::size_t int_begin = i, int_end = digit_run(text, i);
    i = int_end;
    // [+-]digits/digits
    if (int_end > int_begin && i < text.size() && text[i] == '/') {
        const std::size_t den_end = digit_run(text, i + 1);
        if (den_end == i + 1 || den_end != text.size()) throw malformed();
        const numeric den(text.substr(i + 1).c_str());
        if (den.is_zero())
            throw UsageError("malformed number for " + what + ": '" + shown(text) + "' (zero denominator)");
        const numeric num(text.substr(int_begin, int_end - int_begin).c_str());
        return (negative ? -num : num) / den;
    }
    // [+-]digits[.digits][(e|E)[+-]digits], at least one mantissa digit
    std::size_t frac_begin = i, frac_end = i;
    if (i < text.size() && text[i] == '.') {
        frac_begin = i + 1;
        frac_end = digit_run(text, frac_begin);
        i = frac_end;
    }
    if (int_end == int_begin && frac_end == frac_begin) throw malformed();
    long exponent = -static_cast<long>(frac_end - frac_begin);
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        std::size_t e = i + 1;
        if (e < text.size() && (text[e] == '+' || text[e] == '-')) ++e;
        const std::size_t e_end = digit_run(text, e);
        if (e_end == e || e_end != text.size()) throw malformed();
        if (e_end - e > 6) throw UsageError("exponent out of range for " + what + ": '" + shown(text) + "'");
        exponent += std::stol(text.substr(i + 1));
        i = e_end;
    }
    if (i != text.size()) throw malformed();
    // The magnitude, not only the exponent's digits, is bounded: 1e999999
    // would be a million-digit integer. A nonzero value lies in
    // [10^-1000, 10^1000): the decimal exponent of its leading digit (as
    // written, plus the written exponent) is in [-1000, 1000).
    constexpr long max_magnitude = 1000;
    long lead = 0;
    bool nonzero = false;
    for (std::size_t k = int_begin; k < int_end && !nonzero; ++k)
        if (text[k] != '0') nonzero = true, lead = static_cast<long>(int_end - k) - 1;
    for (std::size_t k = frac_begin; k < frac_end && !nonzero; ++k)
        if (text[k] != '0') nonzero = true, lead = -static_cast<long>(k - frac_begin) - 1;
    const long magnitude = lead + exponent + static_cast<long>(frac_end - frac_begin);
    if (nonzero && (magnitude >= max_magnitude || magnitude < -max_magnitude))
        throw UsageError("exponent out of range for " + what + ": '" + shown(text) + "' (a value must lie between 1e-" +
                         std::to_string(max_magnitude) + " and 1e" + std::to_string(max_magnitude) + ")");
    const std::string digits =
        text.substr(int_begin, int_end - int_begin) + text.substr(frac_begin, frac_end - frac_begin);
    const numeric v = numeric(digits.c_str()) * pow(numeric(10), numeric(exponent));
    return negative ? -v : v;
}

numeric exact_decimal(double v, const std::string& what) {
    if (!std::isfinite(v)) throw UsageError("value for " + what + " is not a finite number");
    char buf[40];
    for (int digits = 15; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    return parse_exact_number(buf, what);
}

namespace {
std::string str(const ex& e) {
    std::ostringstream s;
    s << e;
    return s.str();
}

std::string known_names(const Model& m) {
    std::string s;
    for (const auto& p : m.parameters()) s += (s.empty() ? "" : ", ") + p.name;
    for (const auto& a : m.angles()) s += ", " + a.name + ", " + a.tan_symbol.get_name();
    return s;
}
}  // namespace

bool ParameterPoint::has(const std::string& name) const {
    for (const auto& e : entries_)
        if (e.name == name) return true;
    return false;
}

std::string ParameterPoint::missing(const Model& model) const {
    std::string names;
    auto add = [&](const std::string& name) { names += (names.empty() ? "" : ", ") + name; };
    for (const auto& p : model.parameters())
        if (!is_a<numeric>(ex(p.symbol).subs(numeric_).evalf())) add(p.name);
    for (const auto& a : model.angles())
        if (!is_a<numeric>(ex(a.tan_symbol).subs(numeric_).evalf())) add(a.name);
    return names;
}

ParameterPoint ParameterPoint::parse(const std::string& spec, const Model& model) {
    if (spec.empty()) return from_values({}, model);
    std::map<std::string, numeric> given;
    std::stringstream in(spec);
    std::string item;
    while (std::getline(in, item, ',')) {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
            throw UsageError("malformed --at entry '" + shown(item) + "' (expected NAME=VALUE)");
        const std::string name = item.substr(0, eq), text = item.substr(eq + 1);
        if (given.count(name)) throw UsageError("parameter '" + shown(name) + "' given twice");
        given[name] = parse_exact_number(text, name);
    }
    return from_values(given, model);
}

ParameterPoint ParameterPoint::with_origin(const std::string& origin) const {
    ParameterPoint pt = *this;
    for (ParameterEntry& e : pt.entries_)
        if (e.origin == "given") e.origin = origin;
    return pt;
}

ParameterPoint ParameterPoint::from_doubles(const std::map<std::string, double>& values, const Model& model) {
    std::map<std::string, numeric> exact;
    for (const auto& [name, v] : values) exact[name] = exact_decimal(v, name);
    return from_values(exact, model);
}

ParameterPoint ParameterPoint::from_values(const std::map<std::string, numeric>& given, const Model& model) {
    ParameterPoint pt;
    if (given.empty()) {
        // A model without parameters is numeric as it stands.
        pt.all_numeric_ = model.parameters().empty() && model.angles().empty();
        return pt;
    }
    for (const auto& [name, v] : given) {
        bool known = false;
        for (const auto& p : model.parameters())
            if (p.name == name) {
                known = true;
                if (p.positive && !(v > 0)) throw UsageError(name + " must be > 0 (got " + str(v) + ")");
                pt.exact_[p.symbol] = v;
                pt.entries_.push_back({name, v, "given"});
            }
        for (const auto& a : model.angles()) {
            if (name == a.name) {
                known = true;
                if (given.count(a.tan_symbol.get_name()))
                    throw UsageError("give either " + a.name + " or " + a.tan_symbol.get_name() + ", not both");
                if (!(v > 0) || !(v < ex_to<numeric>(evalf(Pi / 2))))
                    throw UsageError(a.name + " must lie in (0, pi/2) radians (got " + str(v) + ")");
                // Kept as tan(v), unevaluated: every evalf then evaluates it at
                // its own precision (a 17-digit float here would limit --digits).
                pt.numeric_[a.tan_symbol] = tan(v);
                pt.entries_.push_back({name, v, "given"});
            } else if (name == a.tan_symbol.get_name()) {
                known = true;
                if (!(v > 0)) throw UsageError(name + " must be > 0 (alpha in (0, pi/2); got " + str(v) + ")");
                pt.exact_[a.tan_symbol] = v;
                pt.entries_.push_back({name, v, "given"});
            }
        }
        if (!known) throw UsageError("unknown parameter '" + shown(name) + "' (known: " + known_names(model) + ")");
    }
    // The model's relation between parameters (bristle-bot: xi = lambda*omega^2).
    if (model.reversal()) {
        const Reversal& r = *model.reversal();
        const realsymbol* x = model.parameter_symbol(r.eliminated);
        const realsymbol* p = model.parameter_symbol(r.parameter);
        if (x && p) {
            if (!given.count(r.eliminated)) {
                const ex value = r.elimination.subs(pt.exact_);
                pt.exact_[*x] = value;
                pt.entries_.push_back({r.eliminated, value, "derived: " + r.eliminated + " = " + r.elimination_text});
            } else if (!given.count(r.parameter)) {
                const int n = r.elimination.degree(*p);
                const ex a = normal(r.elimination / pow(*p, n));
                const ex rest = a.subs(pt.exact_);
                if (n > 0 && !a.has(*p) && is_a<numeric>(rest)) {
                    const ex value = pow(pt.exact_[*x] / rest, numeric(1, n));
                    pt.exact_[*p] = value;
                    pt.entries_.push_back(
                        {r.parameter, value, "derived from " + r.eliminated + " = " + r.elimination_text});
                }
            }
        }
    }
    // A derived value must lie in its parameter's declared range, as a given
    // one must (mu > 0 derived as sqrt(-2) is no point of the model).
    for (const auto& e : pt.entries_) {
        if (e.origin == "given") continue;
        for (const auto& p : model.parameters()) {
            if (p.name != e.name) continue;
            const ex v = e.value.evalf();
            if (!is_a<numeric>(v)) continue;  // other parameters still symbolic
            const numeric n = ex_to<numeric>(v);
            const std::string derived = e.name + " = " + canonical_string(e.value) + " (" + e.origin + ")";
            if (!n.is_real() || (is_a<numeric>(e.value) && !ex_to<numeric>(e.value).is_real()))
                throw UsageError(derived + " is not real; choose values for which it is");
            if (p.positive && !(n > 0)) throw UsageError(derived + " must be > 0 as declared");
        }
    }
    // The model is real at the point: log(b) needs b > 0, sqrt(b) b >= 0,
    // where the declared ranges left the sign open (a --numeric run would
    // otherwise drop the imaginary part of log(-3) and print a wrong number).
    for (const RealCondition& r : model.real_conditions()) {
        const ex v = r.argument.subs(pt.exact_);
        int sign = 2;  // unknown
        if (is_a<numeric>(v) && ex_to<numeric>(v).is_real()) {
            const numeric& n = ex_to<numeric>(v);
            sign = n.is_zero() ? 0 : n.is_positive() ? 1 : -1;
        } else {
            const ex f = v.evalf();
            if (is_a<numeric>(f) && ex_to<numeric>(f).is_real() && abs(ex_to<numeric>(f)) > numeric(1, 1000000))
                sign = ex_to<numeric>(f).is_positive() ? 1 : -1;
            else if (is_a<numeric>(f))
                throw UsageError(r.written + " cannot be shown real at this point (its argument " +
                                 canonical_string(r.argument) + " is within 1e-6 of 0" +
                                 "); choose another point");
        }
        if (sign == 2) continue;  // other parameters still symbolic
        if (sign < 0 || (sign == 0 && r.strict))
            throw UsageError(r.written + " is not a real number at this point: its argument " +
                             canonical_string(r.argument) + " is " + canonical_string(v) +
                             (r.strict ? ", not > 0" : ", not >= 0") +
                             (is_a<symbol>(r.argument) ? " (choose another point, or declare 'parameter " +
                                                             canonical_string(r.argument) + " > 0')"
                                                       : " (choose another point)"));
    }
    for (const auto& [s, v] : pt.exact_) pt.numeric_[s] = v;
    pt.all_numeric_ = true;
    for (const auto& p : model.parameters()) {
        const ex v = ex(p.symbol).subs(pt.numeric_);
        pt.all_numeric_ = pt.all_numeric_ && is_a<numeric>(v.evalf());
    }
    for (const auto& a : model.angles())
        pt.all_numeric_ = pt.all_numeric_ && is_a<numeric>(ex(a.tan_symbol).subs(pt.numeric_).evalf());
    return pt;
}

}  // namespace bristlebot
