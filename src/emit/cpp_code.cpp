#include "emit/cpp_code.h"

#include "series/scoped_digits.h"

#include "model/canonical_print.h"
#include "emit/cpp_text.h"
#include "emit/formula_export.h"
#include "model/parameter_point.h"

#include <cln/dfloat.h>
#include <cln/rational.h>
#include <cln/real.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

namespace bristlebot {

using namespace GiNaC;

namespace {

struct FreeSymbol {
    std::string name;
    ex symbol;
};

std::vector<FreeSymbol> free_symbols(const Derivation& d) {
    std::vector<FreeSymbol> out;
    for (const FreeParameter& p : free_parameters(d)) out.push_back({p.name, p.symbol});
    return out;
}

// A polynomial in "variables" (free symbols, and non-polynomial factors
// such as sqrt(...) treated as opaque inputs) with rational coefficients,
// in a deterministic form: variables sorted by their canonical text, terms
// sorted by exponent vector (descending). Independent of GiNaC's print
// order, so the emitted code is the same on every run.
struct PolyTerm {
    std::vector<int> e;
    numeric c;
};
struct Poly {
    std::vector<std::string> keys;  // canonical text of each variable
    std::vector<ex> vars;
    std::vector<PolyTerm> terms;
};

// Splits a term into its numeric coefficient and (variable, exponent) factors.
void split_term(const ex& t, numeric& c, std::vector<std::pair<ex, int>>& f) {
    c = 1;
    const exvector fs = is_a<mul>(t) ? exvector(t.begin(), t.end()) : exvector{t};
    for (const ex& x : fs) {
        if (is_a<numeric>(x))
            c *= ex_to<numeric>(x);
        else if (is_a<power>(x) && is_a<symbol>(x.op(0)) && is_a<numeric>(x.op(1)) &&
                 ex_to<numeric>(x.op(1)).is_pos_integer())
            f.push_back({x.op(0), static_cast<int>(ex_to<numeric>(x.op(1)).to_long())});
        else
            f.push_back({x, 1});
    }
}

Poly to_poly(const ex& sum) {
    std::map<std::string, ex> by_key;
    std::vector<std::pair<numeric, std::vector<std::pair<std::string, int>>>> raw;
    for (const ex& t : sum) {
        numeric c;
        std::vector<std::pair<ex, int>> f;
        split_term(t, c, f);
        std::vector<std::pair<std::string, int>> keyed;
        for (const auto& [x, n] : f) {
            const std::string k = canonical_string(x);
            by_key.emplace(k, x);
            keyed.push_back({k, n});
        }
        raw.push_back({c, keyed});
    }
    Poly p;
    std::map<std::string, int> index;
    for (const auto& [k, x] : by_key)
        index[k] = static_cast<int>(p.keys.size()), p.keys.push_back(k), p.vars.push_back(x);
    std::map<std::vector<int>, numeric> merged;
    for (const auto& [c, keyed] : raw) {
        std::vector<int> e(p.keys.size(), 0);
        for (const auto& [k, n] : keyed) e[index[k]] += n;
        merged[e] += c;
    }
    for (auto it = merged.rbegin(); it != merged.rend(); ++it)
        if (!it->second.is_zero()) p.terms.push_back({it->first, it->second});
    return p;
}

bool exact_double(const numeric& c) { return c.is_real() && numeric(cln::rational(cln::cl_DF(c.to_double()))) == c; }

std::string literal(const numeric& n) {
    if (!n.is_real()) throw std::runtime_error("C++ export: complex coefficient");
    if (n.is_integer() && abs(n) < numeric(1L << 52)) return std::to_string(n.to_long()) + ".0";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", n.to_double());
    std::string s = buf;
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
}

std::string literal(double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    std::string s = buf;
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
}

// Coefficient tables of the polynomials, for the double-double fallback;
// shared by all functions of one source file.
struct PolynomialTables {
    std::ostringstream text;
    int count = 0;
    std::size_t max_vars = 1;
    unsigned max_exponent = 1;
};

// Emits straight-line code for expressions; every compound subexpression
// is computed once into a local (keyed by its canonical text, so sharing
// does not depend on how GiNaC happens to store it). Sums that are
// polynomials are evaluated in Horner form together with an error bound
// (type vb, see the generated source); a polynomial whose bound exceeds
// 2^-46 of its value (cancellation) is re-evaluated in double-double.
class CodeGen {
public:
    CodeGen(const std::vector<FreeSymbol>& syms, const std::string& indent, PolynomialTables& tables)
        : indent_(indent), tables_(tables) {
        for (const auto& s : syms) leaf_[s.name] = "p." + cpp_member_name(s.name);
    }
    std::string emit(const ex& e) {
        if (is_a<numeric>(e)) return literal(ex_to<numeric>(e));
        if (is_a<symbol>(e)) {
            auto it = leaf_.find(ex_to<symbol>(e).get_name());
            if (it == leaf_.end())
                throw std::runtime_error("C++ export: unexpected symbol " + ex_to<symbol>(e).get_name());
            return it->second;
        }
        if (!has_symbol(e)) return constant(e);
        const std::string key = canonical_string(e);
        auto it = memo_.find(key);
        if (it != memo_.end()) return it->second;
        std::string name;
        if (is_a<add>(e))
            name = polynomial(e);
        else if (is_a<power>(e) && is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_pos_integer())
            name = int_power(e.op(0), ex_to<numeric>(e.op(1)).to_long());
        else
            name = local("double", rhs(e));
        memo_[key] = name;
        return name;
    }
    std::string body() const { return body_.str(); }

private:
    std::string indent_;
    PolynomialTables& tables_;
    std::map<std::string, std::string> leaf_, memo_;
    std::ostringstream body_;
    int count_ = 0;

    std::string local(const std::string& type, const std::string& value) {
        const std::string name = "t" + std::to_string(count_++);
        body_ << indent_ << "const " << type << " " << name << " = " << value << ";\n";
        return name;
    }

    static bool has_symbol(const ex& e) {
        for (const_preorder_iterator i = e.preorder_begin(); i != e.preorder_end(); ++i)
            if (is_a<symbol>(*i)) return true;
        return false;
    }

    // A constant (sqrt(2), Pi - atan(3/4), ...): its value to 40 digits.
    static std::string constant(const ex& e) {
        const ex v = [&] {
            const ScopedDigits precision(40);
            return e.evalf();
        }();
        if (!is_a<numeric>(v)) throw std::runtime_error("C++ export: constant does not evaluate to a number");
        return literal(ex_to<numeric>(v));
    }

    std::string rhs(const ex& e) {
        if (is_a<mul>(e)) return product(e);
        if (is_a<power>(e)) return power_rhs(e.op(0), e.op(1));
        if (is_a<function>(e)) return function_call(e);
        throw std::runtime_error("C++ export: unsupported expression");
    }

    // c * a * b / (d * e): factors in canonical order, sums with a sign
    // fixed by their leading term (GiNaC may store a sum a as -(-a)). The
    // normalized factor is never rebuilt as a GiNaC power: GiNaC would
    // pull the sign out again.
    std::string product(const ex& e) {
        numeric coeff = 1;
        struct Factor {
            std::string key;
            ex base;
            numeric n;  // integer exponent, or 0 for "general power `base`"
        };
        std::vector<Factor> factors;
        for (const ex& f : e) {
            if (is_a<numeric>(f)) {
                coeff *= ex_to<numeric>(f);
                continue;
            }
            ex base = f, expo = 1;
            if (is_a<power>(f)) base = f.op(0), expo = f.op(1);
            if (!(is_a<numeric>(expo) && ex_to<numeric>(expo).is_integer())) {
                factors.push_back({canonical_string(f), f, 0});
                continue;
            }
            const numeric n = ex_to<numeric>(expo);
            if (is_a<add>(base) && to_poly(base).terms.front().c.is_negative()) {
                base = expand(-base);
                if (n.is_odd()) coeff = -coeff;
            }
            factors.push_back({canonical_string(base) + "^" + number_text(n), base, n});
        }
        std::sort(factors.begin(), factors.end(), [](const Factor& a, const Factor& b) { return a.key < b.key; });
        std::string num, den;
        for (const Factor& f : factors) {
            std::string& side = f.n.is_negative() ? den : num;
            const std::string v = f.n.is_zero() ? emit(f.base) : int_power(f.base, abs(f.n).to_long());
            side += (side.empty() ? "" : " * ") + v;
        }
        if (!coeff.is_equal(1) && !coeff.is_equal(-1)) num = literal(coeff) + (num.empty() ? "" : " * " + num);
        if (num.empty()) num = "1.0";
        std::string r =
            den.empty() ? num : (den.find(' ') == std::string::npos ? num + " / " + den : num + " / (" + den + ")");
        return coeff.is_equal(-1) ? "-(" + r + ")" : r;
    }

    static std::string number_text(const numeric& n) {
        std::ostringstream s;
        s << n;
        return s.str();
    }

    // base^n (n >= 1) by squaring, each power computed once.
    std::string int_power(const ex& base, long n) {
        if (n == 1) return emit(base);
        const std::string key = "ipow:" + canonical_string(base) + "^" + std::to_string(n);
        auto it = memo_.find(key);
        if (it != memo_.end()) return it->second;
        const std::string half = int_power(base, n / 2);
        return memo_[key] = local("double", half + " * " + half + (n % 2 ? " * " + emit(base) : ""));
    }

    std::string power_rhs(const ex& b, const ex& x) {
        if (!is_a<numeric>(x)) return "std::pow(" + emit(b) + ", " + emit(x) + ")";
        const numeric n = ex_to<numeric>(x);
        if (n.is_integer())
            return n.is_negative() ? "1.0 / " + int_power(b, (-n).to_long()) : int_power(b, n.to_long());
        if (n.denom() == 2) {
            const std::string root = "std::sqrt(" + emit(b) + ")";
            const numeric whole = (n.numer() - 1) / 2;  // floor for odd numerators
            if (whole.is_zero()) return root;
            return whole.is_negative() ? root + " / " + int_power(b, (-whole).to_long())
                                       : root + " * " + int_power(b, whole.to_long());
        }
        return "std::pow(" + emit(b) + ", " + literal(n) + ")";
    }

    std::string function_call(const ex& e) {
        const std::string name = ex_to<function>(e).get_name();
        static const std::map<std::string, std::string> known = {
            {"atan2", "std::atan2"}, {"sin", "std::sin"},   {"cos", "std::cos"},   {"tan", "std::tan"},
            {"exp", "std::exp"},     {"log", "std::log"},   {"atan", "std::atan"}, {"abs", "std::fabs"},
            {"sinh", "std::sinh"},   {"cosh", "std::cosh"}, {"tanh", "std::tanh"}};
        auto k = known.find(name);
        if (k == known.end()) throw std::runtime_error("C++ export: unsupported function " + name);
        std::string r = k->second + "(";
        for (std::size_t i = 0; i < e.nops(); ++i) r += (i ? ", " : "") + emit(e.op(i));
        return r + ")";
    }

    // --- polynomials: Horner form with an error bound ----------------------
    std::vector<std::string> var_values_;  // of the polynomial being emitted
    std::vector<std::string> var_keys_;

    std::string input(int v) {
        const std::string key = "input:" + var_keys_[v];
        auto it = memo_.find(key);
        if (it != memo_.end()) return it->second;
        return memo_[key] = local("vb", "input(" + var_values_[v] + ")");
    }
    // x^g as vb (its bound lane is |x|^g), by squaring.
    std::string vb_power(int v, int g) {
        if (g == 1) return input(v);
        const std::string key = "power:" + var_keys_[v] + "^" + std::to_string(g);
        auto it = memo_.find(key);
        if (it != memo_.end()) return it->second;
        const std::string half = vb_power(v, g / 2);
        return memo_[key] = local("vb", half + " * " + half + (g % 2 ? " * " + input(v) : ""));
    }

    // Horner form of sum(terms); `above` is the number of roundings between
    // this subpolynomial and the result. Each coefficient's bound lane is
    // (roundings on its path) * |c|, so the bound lane of the result is
    // sum_t m_t |term_t| >= |error| / u (first order; x^g computed with
    // g - 1 roundings counts as g - 1).
    std::string horner(const std::vector<PolyTerm>& terms, int above) {
        std::vector<int> uses(var_keys_.size(), 0);
        for (const auto& t : terms)
            for (std::size_t v = 0; v < t.e.size(); ++v) uses[v] += t.e[v] > 0;
        const int best = static_cast<int>(std::max_element(uses.begin(), uses.end()) - uses.begin());
        if (uses[best] == 0) {  // a constant
            const numeric& c = terms.front().c;
            const double w = (above + (exact_double(c) ? 0 : 1)) * std::fabs(c.to_double());
            return "vb{" + literal(c) + ", " + literal(w) + "}";
        }
        std::map<int, std::vector<PolyTerm>> groups;
        for (PolyTerm t : terms) {
            const int k = t.e[best];
            t.e[best] = 0;
            groups[k].push_back(t);
        }
        std::vector<int> ks;
        for (const auto& [k, g] : groups) ks.push_back(k);
        const std::size_t n = ks.size() - 1;
        // p = x^k0 (q_k0 + x^(k1-k0) (q_k1 + ...)); roundings below step i:
        std::vector<int> below(n + 1);
        below[0] = ks[0];  // the final multiplication by x^k0
        for (std::size_t i = 1; i <= n; ++i) below[i] = below[i - 1] + (ks[i] - ks[i - 1]) + 1;
        std::string h = horner(groups[ks[n]], above + below[n]);
        for (std::size_t i = n; i-- > 0;)
            h = local("vb", h + " * " + vb_power(best, ks[i + 1] - ks[i]) + " + " +
                                horner(groups[ks[i]], above + below[i] + 1));
        if (ks[0] > 0) h = local("vb", h + " * " + vb_power(best, ks[0]));
        return h;
    }

    std::string polynomial(const ex& sum) {
        const Poly p = to_poly(sum);
        std::vector<std::string> values;
        for (const ex& v : p.vars) values.push_back(emit(v));
        const auto saved_values = var_values_;
        const auto saved_keys = var_keys_;
        var_values_ = values;
        var_keys_ = p.keys;
        const std::string h = horner(p.terms, 0);
        var_values_ = saved_values;
        var_keys_ = saved_keys;
        const std::string table = table_of(p);
        const std::string name = "t" + std::to_string(count_++);
        std::string xs;
        for (const auto& v : values) xs += (xs.empty() ? "" : ", ") + v;
        body_ << indent_ << "double " << name << " = " << h << "[0];\n"
              << indent_ << "if (!(" << h << "[1] * kBoundScale <= std::fabs(" << name << "))) {\n"
              << indent_ << "    const double x[] = {" << xs << "};\n"
              << indent_ << "    " << name << " = polynomial_dd(" << table << ", sizeof " << table << " / sizeof "
              << table << "[0], x);\n"
              << indent_ << "}\n";
        return name;
    }

    std::string table_of(const Poly& p) {
        const std::string name = "poly" + std::to_string(tables_.count++);
        tables_.max_vars = std::max(tables_.max_vars, p.keys.size());
        tables_.text << "const Monomial " << name << "[] = {\n";
        for (const auto& t : p.terms) {
            const double hi = t.c.to_double();
            const numeric lo = t.c - numeric(cln::rational(cln::cl_DF(hi)));
            tables_.text << "    {" << literal(hi) << ", " << literal(lo.to_double()) << ", {";
            for (std::size_t v = 0; v < t.e.size(); ++v) {
                tables_.text << (v ? ", " : "") << t.e[v];
                tables_.max_exponent = std::max<unsigned>(tables_.max_exponent, static_cast<unsigned>(t.e[v]));
            }
            tables_.text << "}},\n";
        }
        tables_.text << "};\n";
        return name;
    }
};

std::string cs_name(bool cosine) { return cosine ? "cos" : "sin"; }

int max_harmonic(const Derivation& d) {
    int h = 0;
    for (const auto& [name, orders] : d.series)
        for (const auto& hl : orders)
            for (const auto& hm : hl) h = std::max(h, hm.k);
    return h;
}

}  // namespace

std::string cpp_identifier(const std::string& name) {
    std::string out;
    for (char ch : name) {
        const bool ok = std::isalnum(static_cast<unsigned char>(ch)) != 0;
        if (ok)
            out += ch;
        else if (!out.empty() && out.back() != '_')
            out += '_';  // no "__": reserved in C++
    }
    while (!out.empty() && out.back() == '_') out.pop_back();
    if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "model_" + out;
    return out;
}

std::string cpp_namespace(const Derivation& d) {
    return cpp_identifier(d.model->name()) + "_order" + std::to_string(d.order);
}

std::string cpp_default_basename(const Model& model, int order) {
    return cpp_identifier(model.name()) + "_order" + std::to_string(order);
}

static std::string cpp_regenerate_command(const Derivation& d, const std::string& basename) {
    std::string output = "--cpp DIR";
    if (basename != cpp_default_basename(*d.model, d.order)) output += " --basename " + basename;
    return regenerate_command(d, output);
}

std::vector<std::pair<std::string, ex>> cpp_entries(const Derivation& d) {
    std::vector<std::pair<std::string, ex>> out;
    using Kind = CoefficientEntry::Kind;
    for (const CoefficientEntry& c : coefficient_entries(d))
        out.push_back({c.kind == Kind::Series ? cpp_name(c.series) + "_" + std::to_string(c.j) + "_" +
                                                    cs_name(c.cosine) + "_" + std::to_string(c.k)
                       : c.kind == Kind::Constant ? "constant_" + cpp_name(c.series) + "_" + std::to_string(c.j)
                                                  : c.name,
                       c.value});
    return out;
}

// The model's example point (its `example` statement) as exact substitutions;
// empty if it declares none.
static exmap example_values(const Model& m) {
    if (m.example_point().empty()) return {};
    return ParameterPoint::parse(m.example_point(), m).substitutions();
}

CppCode cpp_code(const Derivation& d, const std::string& basename) {
    const auto syms = free_symbols(d);
    const auto entries = cpp_entries(d);
    const int K = d.order, H = max_harmonic(d);
    const std::string ns = cpp_namespace(d);
    std::ostringstream h, s;

    h << "// Generated by bristlebot export: model " << cpp_comment_text(d.model->name());
    if (!d.model->title().empty()) h << " (" << cpp_comment_text(d.model->title()) << ")";
    h << ",\n// order " << K << " in " << cpp_comment_text(d.model->small().get_name()) << ", coefficient ring "
      << d.ring << ".\n";
    if (d.point.empty()) {
        h << "// Parameters: all symbolic (";
    } else {
        h << "// Parameter point:";
        for (const auto& e : d.point.entries()) h << " " << cpp_comment_text(e.name + "=" + canonical_string(e.value));
        h << "; symbolic (";
    }
    for (std::size_t i = 0; i < syms.size(); ++i) h << (i ? ", " : "") << cpp_member_name(syms[i].name);
    h << (syms.empty() ? "none" : "") << ": members of Parameters).\n"
      << "// Regenerate with: " << cpp_comment_text(cpp_regenerate_command(d, basename)) << "\n"
      << "// Namespace bristlebot::generated::" << ns << "; depends only on the standard library.\n"
      << "#pragma once\n\n#include <cstddef>\n#include <limits>\n\n"
      << "namespace bristlebot::generated::" << ns << " {\n\n"
      << "constexpr int order = " << K << ";\nconstexpr int max_harmonic = " << H << ";\n\n"
      << "// The parameters left symbolic by the derivation";
    if (!d.point.empty()) {
        h << "; fixed at the point";
        for (const auto& e : d.point.entries()) {
            std::ostringstream v;
            v << dflt << e.value;
            h << " " << cpp_comment_text(e.name + "=" + v.str());
        }
    }
    h << ".\n";
    const exmap example = example_values(*d.model);
    if (!syms.empty())
        h << "// Defaults: the model's example point where it gives the parameter, else NaN, so that a\n"
             "// result from a member left unset is NaN, never a plausible number.\n";
    h << "struct Parameters {\n";
    for (const auto& sym : syms) {
        const auto it = example.find(sym.symbol);
        if (it != example.end() && is_a<numeric>(it->second) && ex_to<numeric>(it->second).is_real()) {
            char v[40];
            std::snprintf(v, sizeof v, "%.17g", ex_to<numeric>(it->second).to_double());
            h << "    double " << cpp_member_name(sym.name) << " = " << v << ";  // example point: " << canonical_string(it->second)
              << "\n";
        } else {
            h << "    double " << cpp_member_name(sym.name) << " = std::numeric_limits<double>::quiet_NaN();\n";
        }
    }
    h << "};\n// Sets a parameter by name; false if there is no such free parameter.\n"
         "bool set_parameter(Parameters& p, const char* name, double value);\n\n";
    for (const auto& [name, e] : entries) h << "double " << name << "(const Parameters& p);\n";
    h << "\n// Lookup by order j and harmonic k (0 if absent).\n";
    for (const auto& name : d.series_names)
        for (int c = 1; c >= 0; --c)
            h << "double " << cpp_name(name) << "_" << cs_name(c) << "(int j, int k, const Parameters& p);\n";
    // A model without `velocity` has no mean velocity: no functions that would return 0 for it.
    const bool velocity = !d.mean_velocity.empty();
    if (velocity) h << "double mean_velocity(int j, const Parameters& p);\n";
    h << "\n// All coefficients at once.\nstruct Coefficients {\n";
    for (const auto& name : d.series_names)
        h << "    double " << cpp_name(name) << "_cos[" << K + 1 << "][" << H + 1 << "] = {}, " << cpp_name(name)
          << "_sin[" << K + 1
          << "][" << H + 1 << "] = {};\n";
    if (velocity) h << "    double mean_velocity[" << K + 1 << "] = {};\n";
    h << "};\nCoefficients coefficients(const Parameters& p);\n\n"
      << "// Truncated series sum_{j<=" << K << "} eta^j x_j(tau) and its tau-derivative.\n";
    for (const auto& series : d.series_names) {
        const std::string name = cpp_name(series);
        h << "double " << name << "(const Coefficients& c, double eta, double tau);\n";
        h << "double " << name << "_dot(const Coefficients& c, double eta, double tau);\n";
        h << "double " << name << "(const Parameters& p, double eta, double tau);\n";
        h << "double " << name << "_dot(const Parameters& p, double eta, double tau);\n";
    }
    if (velocity)
        h << "// Mean velocity sum_{j<=" << K << "} eta^j <" << *d.model->velocity()
          << "_j>.\ndouble mean_velocity_sum(const Parameters& p, double eta);\n";
    h << "\n";
    // A resonant model's unknown constants c = sum_j eta^j c_j (only there:
    // a model without constants gets exactly the code it got before).
    for (const auto& c : d.model->constants()) {
        const std::string name = cpp_name(c.name);
        h << "// Constant " << cpp_comment_text(c.name) << ": coefficient c_j (0 if j > order) and sum_{j<=" << K
          << "} eta^j c_j.\n"
          << "double constant_" << name << "(int j, const Parameters& p);\n"
          << "double constant_" << name << "_sum(const Parameters& p, double eta);\n\n";
    }
    h << "struct Entry {\n    const char* name;\n    double (*function)(const Parameters&);\n    const char* "
         "exact;\n};\n"
      << "extern const Entry entries[];\nextern const std::size_t entry_count;\n\n}  // namespace "
         "bristlebot::generated::"
      << ns << "\n";

    PolynomialTables tables;
    std::ostringstream functions;
    for (const auto& [name, e] : entries) {
        CodeGen g(syms, "    ", tables);
        const std::string r = g.emit(e);
        functions << "double " << name << "(const Parameters& p) {\n    (void)p;\n"
                  << g.body() << "    return " << r << ";\n}\n\n";
    }

    s << "// Generated by bristlebot export: model " << cpp_comment_text(d.model->name()) << ", order " << K << ".\n"
      << "#include \"" << basename << ".h\"\n\n#include <cmath>\n#include <cstring>\n\n"
      << "namespace bristlebot::generated::" << ns << " {\n\n"
      << "namespace {\n"
      << "// Polynomials are evaluated in Horner form on pairs vb = (v, a): v is the\n"
      << "// double value and a = sum over the terms of m_t |term_t|, with m_t the\n"
      << "// number of roundings on the term's path, so |v - exact| <= u a (u = 2^-53,\n"
      << "// to first order). When u a > 2^-46 |v| (cancellation), the polynomial is\n"
      << "// re-evaluated in double-double from its coefficient table.\n"
      << "// With GCC/Clang vb is a two-lane vector, so both lanes cost one SIMD\n"
      << "// operation; elsewhere a plain struct with the same operations.\n"
      << "#if defined(__GNUC__) || defined(__clang__)\n"
      << "typedef double vb __attribute__((vector_size(16)));\n"
      << "#else\n"
      << "struct vb {\n    double x[2];\n    double operator[](int i) const { return x[i]; }\n};\n"
      << "inline vb operator*(vb a, vb b) { return vb{a[0] * b[0], a[1] * b[1]}; }\n"
      << "inline vb operator+(vb a, vb b) { return vb{a[0] + b[0], a[1] + b[1]}; }\n"
      << "#endif\n"
      << "inline vb input(double x) { return vb{x, std::fabs(x)}; }\n"
      << "constexpr double kBoundScale = 1.01 * 0x1p-53 / 0x1p-46;\n\n"
      << "// Double-double arithmetic (value hi + lo) for the fallback.\n"
      << "struct dd { double hi, lo; };\n"
      << "inline dd quick_two_sum(double a, double b) { const double s = a + b; return {s, b - (s - a)}; }\n"
      << "inline dd two_sum(double a, double b) {\n"
      << "    const double s = a + b, bb = s - a;\n"
      << "    return {s, (a - (s - bb)) + (b - bb)};\n}\n"
      << "inline dd dd_add(dd a, dd b) {\n"
      << "    dd s = two_sum(a.hi, b.hi);\n    const dd t = two_sum(a.lo, b.lo);\n"
      << "    s = quick_two_sum(s.hi, s.lo + t.hi);\n    return quick_two_sum(s.hi, s.lo + t.lo);\n}\n"
      << "// Exact error of a*b: one fma where the hardware has it, Dekker's split otherwise.\n"
      << "inline double product_error(double a, double b, double p) {\n"
      << "#if defined(__FMA__) || defined(__aarch64__) || defined(__ARM_FEATURE_FMA)\n"
      << "    return std::fma(a, b, -p);\n"
      << "#else\n"
      << "    const double ta = 134217729.0 * a, ah = ta - (ta - a), al = a - ah;\n"
      << "    const double tb = 134217729.0 * b, bh = tb - (tb - b), bl = b - bh;\n"
      << "    return ((ah * bh - p) + ah * bl + al * bh) + al * bl;\n"
      << "#endif\n}\n"
      << "inline dd dd_mul_d(dd a, double b) {\n"
      << "    const double p = a.hi * b;\n"
      << "    return quick_two_sum(p, product_error(a.hi, b, p) + a.lo * b);\n}\n\n"
      << "// One term of a polynomial: coefficient hi + lo, exponents of the variables.\n"
      << "struct Monomial {\n    double hi, lo;\n    unsigned char e[" << tables.max_vars << "];\n};\n"
      << "inline dd dd_mul(dd a, dd b) {\n"
      << "    const double p = a.hi * b.hi;\n"
      << "    return quick_two_sum(p, product_error(a.hi, b.hi, p) + (a.hi * b.lo + a.lo * b.hi));\n}\n";
    // The fallback only where a polynomial has a table (none when every
    // coefficient is a number): no unused function in the generated code.
    if (tables.count > 0)
        s << "// The powers x_v^k are built once per call (as far as the terms need\n"
          << "// them), so each term costs one double-double product per variable.\n"
          << "double polynomial_dd(const Monomial* m, std::size_t n, const double* x) {\n"
          << "    dd power[" << tables.max_vars << "][" << tables.max_exponent + 1 << "];\n"
          << "    int built[" << tables.max_vars << "];\n"
          << "    for (std::size_t v = 0; v < " << tables.max_vars
          << "; ++v) { power[v][0] = dd{1.0, 0.0}; built[v] = 0; }\n"
          << "    dd s{0.0, 0.0};\n"
          << "    for (std::size_t i = 0; i < n; ++i) {\n"
          << "        dd t{m[i].hi, m[i].lo};\n"
          << "        for (std::size_t v = 0; v < " << tables.max_vars << "; ++v) {\n"
          << "            const int e = m[i].e[v];\n"
          << "            if (e == 0) continue;\n"
          << "            for (; built[v] < e; ++built[v]) power[v][built[v] + 1] = dd_mul_d(power[v][built[v]], "
             "x[v]);\n"
          << "            t = dd_mul(t, power[v][e]);\n"
          << "        }\n"
          << "        s = dd_add(s, t);\n"
          << "    }\n"
          << "    return s.hi + s.lo;\n}\n";
    s << "\n"
      << tables.text.str() << "}  // namespace\n\n"
      << "bool set_parameter(Parameters& p, const char* name, double value) {\n";
    for (const auto& sym : syms)
        s << "    if (std::strcmp(name, " << cpp_string_literal(sym.name) << ") == 0) { p." << cpp_member_name(sym.name)
          << " = value; return true; }\n";
    s << "    (void)p; (void)name; (void)value;\n    return false;\n}\n\n" << functions.str();
    for (const auto& name : d.series_names)
        for (int c = 1; c >= 0; --c) {
            s << "double " << cpp_name(name) << "_" << cs_name(c) << "(int j, int k, const Parameters& p) {\n";
            const auto& orders = d.series.at(name);
            for (std::size_t j = 0; j < orders.size(); ++j)
                for (const Harmonic& hm : orders[j])
                    if (c || hm.k > 0)
                        s << "    if (j == " << j << " && k == " << hm.k << ") return " << cpp_name(name) << "_" << j << "_"
                          << cs_name(c) << "_" << hm.k << "(p);\n";
            s << "    (void)p; (void)j; (void)k;\n    return 0.0;\n}\n\n";
        }
    if (velocity) {
        s << "double mean_velocity(int j, const Parameters& p) {\n";
        for (std::size_t j = 0; j < d.mean_velocity.size(); ++j)
            s << "    if (j == " << j << ") return mean_velocity_" << j << "(p);\n";
        s << "    (void)p;\n    return 0.0;\n}\n\n";
    }
    s << "Coefficients coefficients(const Parameters& p) {\n    Coefficients c;\n";
    for (const auto& series : d.series_names) {
        const std::string name = cpp_name(series);
        const auto& orders = d.series.at(series);
        for (std::size_t j = 0; j < orders.size(); ++j)
            for (const Harmonic& hm : orders[j]) {
                const std::string stem = name + "_" + std::to_string(j) + "_";
                s << "    c." << name << "_cos[" << j << "][" << hm.k << "] = " << stem << "cos_" << hm.k << "(p);\n";
                if (hm.k > 0)
                    s << "    c." << name << "_sin[" << j << "][" << hm.k << "] = " << stem << "sin_" << hm.k
                      << "(p);\n";
            }
    }
    for (std::size_t j = 0; j < d.mean_velocity.size(); ++j)
        s << "    c.mean_velocity[" << j << "] = mean_velocity_" << j << "(p);\n";
    s << "    return c;\n}\n\n";
    s << "namespace {\n"
      << "// cos k tau, sin k tau for k = 0..max_harmonic by the angle-addition recurrence.\n"
      << "void harmonics(double tau, double* ck, double* sk) {\n"
      << "    ck[0] = 1.0; sk[0] = 0.0;\n"
      << "    if (max_harmonic == 0) return;\n"
      << "    const double c1 = std::cos(tau), s1 = std::sin(tau);\n"
      << "    ck[1] = c1; sk[1] = s1;\n"
      << "    for (int k = 2; k <= max_harmonic; ++k) {\n"
      << "        ck[k] = ck[k - 1] * c1 - sk[k - 1] * s1;\n"
      << "        sk[k] = sk[k - 1] * c1 + ck[k - 1] * s1;\n"
      << "    }\n}\n"
      << "double sum(const double (*cs)[" << H + 1 << "], const double (*sn)[" << H + 1
      << "], double eta, double tau, bool derivative) {\n"
      << "    double ck[" << H + 1 << "], sk[" << H + 1 << "];\n    harmonics(tau, ck, sk);\n"
      << "    double total = 0.0;\n"
      << "    for (int j = order; j >= 0; --j) {\n"
      << "        double x = 0.0;\n"
      << "        for (int k = 0; k <= max_harmonic; ++k)\n"
      << "            x += derivative ? k * (sn[j][k] * ck[k] - cs[j][k] * sk[k]) : cs[j][k] * ck[k] + sn[j][k] * "
         "sk[k];\n"
      << "        total = total * eta + x;\n"
      << "    }\n    return total;\n}\n}  // namespace\n\n";
    for (const auto& series : d.series_names) {
        const std::string name = cpp_name(series);
        s << "double " << name << "(const Coefficients& c, double eta, double tau) { return sum(c." << name
          << "_cos, c." << name << "_sin, eta, tau, false); }\n";
        s << "double " << name << "_dot(const Coefficients& c, double eta, double tau) { return sum(c." << name
          << "_cos, c." << name << "_sin, eta, tau, true); }\n";
        s << "double " << name << "(const Parameters& p, double eta, double tau) { return " << name
          << "(coefficients(p), eta, tau); }\n";
        s << "double " << name << "_dot(const Parameters& p, double eta, double tau) { return " << name
          << "_dot(coefficients(p), eta, tau); }\n\n";
    }
    if (velocity) {
        s << "double mean_velocity_sum(const Parameters& p, double eta) {\n    double total = 0.0;\n";
        for (int j = static_cast<int>(d.mean_velocity.size()) - 1; j >= 0; --j)
            s << "    total = total * eta + "
              << (d.mean_velocity[j].is_zero() ? std::string("0.0") : "mean_velocity_" + std::to_string(j) + "(p)")
              << ";\n";
        s << "    (void)p;\n    return total;\n}\n\n";
    }
    for (const auto& c : d.model->constants()) {
        const std::string name = "constant_" + cpp_name(c.name);
        const auto& values = d.constants.at(c.name);
        s << "double " << name << "(int j, const Parameters& p) {\n";
        for (std::size_t j = 0; j < values.size(); ++j)
            s << "    if (j == " << j << ") return " << name << "_" << j << "(p);\n";
        s << "    (void)p;\n    return 0.0;\n}\n\n";
        s << "double " << name << "_sum(const Parameters& p, double eta) {\n    double total = 0.0;\n";
        for (int j = static_cast<int>(values.size()) - 1; j >= 0; --j)
            s << "    total = total * eta + "
              << (values[static_cast<std::size_t>(j)].is_zero() ? std::string("0.0")
                                                                : name + "_" + std::to_string(j) + "(p)")
              << ";\n";
        s << "    (void)p;\n    return total;\n}\n\n";
    }
    s << "const Entry entries[] = {\n";
    for (const auto& [name, e] : entries) {
        s << "    {" << cpp_string_literal(name) << ", &" << name << ", " << cpp_string_literal(canonical_string(e))
          << "},\n";
    }
    s << "};\nconst std::size_t entry_count = sizeof entries / sizeof entries[0];\n\n}  // namespace "
         "bristlebot::generated::"
      << ns << "\n";
    return {h.str(), s.str()};
}

}  // namespace bristlebot
