#include "model/parameter_point.h"

#include <map>
#include <regex>
#include <sstream>

namespace bristlebot {

using namespace GiNaC;

numeric parse_exact_number(const std::string& text, const std::string& what) {
    static const std::regex fraction(R"(([+-]?\d+)(?:/(\d+))?)");
    static const std::regex decimal(R"(([+-]?)(\d*)\.?(\d*)(?:[eE]([+-]?\d+))?)");
    std::smatch g;
    if (std::regex_match(text, g, fraction)) {
        const numeric den = g[2].matched ? numeric(g[2].str().c_str()) : numeric(1);
        if (den.is_zero()) throw UsageError("malformed number for " + what + ": '" + text + "' (zero denominator)");
        return numeric(g[1].str().c_str()) / den;
    }
    if (std::regex_match(text, g, decimal) && (g[2].length() + g[3].length()) > 0 && text.find_first_of("0123456789") != std::string::npos) {
        const std::string digits = g[2].str() + g[3].str();
        long exponent = -static_cast<long>(g[3].length());
        if (g[4].matched) {
            if (g[4].length() > 6) throw UsageError("exponent out of range for " + what + ": '" + text + "'");
            exponent += std::stol(g[4].str());
        }
        numeric v = numeric(digits.c_str()) * pow(numeric(10), numeric(exponent));
        return g[1] == "-" ? -v : v;
    }
    throw UsageError("malformed number for " + what + ": '" + text + "' (expected a rational like 3/2 or a decimal like 0.25)");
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

ParameterPoint ParameterPoint::parse(const std::string& spec, const Model& model) {
    ParameterPoint pt;
    if (spec.empty()) return pt;
    std::map<std::string, numeric> given;
    std::stringstream in(spec);
    std::string item;
    while (std::getline(in, item, ',')) {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
            throw UsageError("malformed --at entry '" + item + "' (expected NAME=VALUE)");
        const std::string name = item.substr(0, eq), text = item.substr(eq + 1);
        if (given.count(name)) throw UsageError("parameter '" + name + "' given twice");
        given[name] = parse_exact_number(text, name);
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
        if (!known) throw UsageError("unknown parameter '" + name + "' (known: " + known_names(model) + ")");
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
                    pt.entries_.push_back({r.parameter, value, "derived from " + r.eliminated + " = " + r.elimination_text});
                }
            }
        }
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
