#include "emit/cpp_code.h"

#include <cln/dfloat.h>
#include <cln/rational.h>
#include <cln/real.h>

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
    const Model& m = *d.model;
    for (const auto& p : m.parameters)
        if (ex(p.symbol).subs(d.point.substitutions()).is_equal(p.symbol)) out.push_back({p.name, p.symbol});
    for (const auto& a : m.angles)
        if (ex(a.tan_symbol).subs(d.point.substitutions()).is_equal(a.tan_symbol))
            out.push_back({a.tan_symbol.get_name(), a.tan_symbol});
    return out;
}

std::string literal(const numeric& n) {
    if (!n.is_real()) throw std::runtime_error("C++ export: complex coefficient");
    if (n.is_integer() && abs(n) < numeric(1L << 52)) return std::to_string(n.to_long()) + ".0";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", n.to_double());
    std::string s = buf;
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
}

// Emits straight-line code for expressions; every compound subexpression
// is computed once into a local.
class CodeGen {
public:
    CodeGen(const std::vector<FreeSymbol>& syms, const std::string& indent, bool dd = true) : indent_(indent), dd_(dd) {
        for (const auto& s : syms) leaf_[s.symbol] = "p." + s.name;
    }
    std::string emit(const ex& e) {
        if (is_a<numeric>(e)) return literal(ex_to<numeric>(e));
        if (is_a<symbol>(e)) {
            auto it = leaf_.find(e);
            if (it == leaf_.end()) throw std::runtime_error("C++ export: unexpected symbol " + ex_to<symbol>(e).get_name());
            return it->second;
        }
        auto it = memo_.find(e);
        if (it != memo_.end()) return it->second;
        if (!has_symbol(e)) {  // a constant (sqrt(2), Pi - atan(3/4), ...): evaluate to 40 digits
            const long saved = Digits;
            Digits = 40;
            const ex v = e.evalf();
            Digits = saved;
            if (!is_a<numeric>(v)) throw std::runtime_error("C++ export: constant does not evaluate to a number");
            return literal(ex_to<numeric>(v));
        }
        std::string rhs;
        if (dd_ && is_a<add>(e) && e.nops() >= kDoubleDoubleTerms) {
            rhs = emit_dd_sum(e);
        } else if (is_a<add>(e)) {
            for (std::size_t i = 0; i < e.nops(); ++i) {
                const ex t = e.op(i);
                // a - b instead of a + (-1*b)
                if (i > 0 && is_a<mul>(t) && is_a<numeric>(t.op(t.nops() - 1)) && ex_to<numeric>(t.op(t.nops() - 1)).is_negative()) {
                    rhs += " - " + emit(-t);
                } else if (i > 0 && is_a<numeric>(t) && ex_to<numeric>(t).is_negative()) {
                    rhs += " - " + emit(-t);
                } else {
                    rhs += (i ? " + " : "") + emit(t);
                }
            }
        } else if (is_a<mul>(e)) {
            std::string num, den;
            for (std::size_t i = 0; i < e.nops(); ++i) {
                const ex f = e.op(i);
                if (is_a<power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_negative()) {
                    const std::string s = emit(pow(f.op(0), -f.op(1)));
                    den += (den.empty() ? "" : " * ") + s;
                } else {
                    num += (num.empty() ? "" : " * ") + emit(f);
                }
            }
            if (num.empty()) num = "1.0";
            rhs = den.empty() ? num : "(" + num + ") / (" + den + ")";
        } else if (is_a<power>(e)) {
            const ex b = e.op(0), x = e.op(1);
            if (!is_a<numeric>(x)) {
                rhs = "std::pow(" + emit(b) + ", " + emit(x) + ")";
            } else {
                const numeric n = ex_to<numeric>(x);
                if (n.is_pos_integer()) {
                    const long k = n.to_long();
                    if (k == 1) return emit(b);
                    const std::string half = emit(pow(b, k / 2));
                    rhs = half + " * " + half;
                    if (k % 2) rhs += " * " + emit(b);
                } else if (n.is_negative()) {
                    rhs = "1.0 / " + emit(pow(b, -n));
                } else if (n.denom() == 2) {
                    const std::string root = "std::sqrt(" + emit(b) + ")";
                    const numeric whole = (n.numer() - 1) / 2;
                    rhs = whole.is_zero() ? root : root + " * " + emit(pow(b, whole));
                } else {
                    rhs = "std::pow(" + emit(b) + ", " + literal(n) + ")";
                }
            }
        } else if (is_a<function>(e)) {
            const std::string name = ex_to<function>(e).get_name();
            static const std::map<std::string, std::string> known = {
                {"atan2", "std::atan2"}, {"sin", "std::sin"}, {"cos", "std::cos"}, {"tan", "std::tan"},
                {"exp", "std::exp"},     {"log", "std::log"}, {"atan", "std::atan"}, {"abs", "std::fabs"}};
            auto k = known.find(name);
            if (k == known.end()) throw std::runtime_error("C++ export: unsupported function " + name);
            rhs = k->second + "(";
            for (std::size_t i = 0; i < e.nops(); ++i) rhs += (i ? ", " : "") + emit(e.op(i));
            rhs += ")";
        } else {
            throw std::runtime_error("C++ export: unsupported expression");
        }
        const std::string name = "t" + std::to_string(count_++);
        body_ << indent_ << "const double " << name << " = " << rhs << ";\n";
        memo_[e] = name;
        return name;
    }
    std::string body() const { return body_.str(); }
    // Sums of at least this many terms are accumulated in double-double
    // arithmetic (monomials too), so cancellation between the terms of a
    // long numerator polynomial costs no accuracy.
    static constexpr std::size_t kDoubleDoubleTerms = 6;

    std::string dd_constant(const numeric& c) {
        const double hi = c.to_double();
        const numeric rest = c - numeric(cln::rational(cln::cl_DF(hi)));
        return "dd{" + literal(numeric(cln::rational(cln::cl_DF(hi)))) + ", " +
               literal(rest) + "}";
    }
    std::string emit_dd_pow(const ex& base, long n) {
        const ex key = pow(base, n);
        auto it = dd_memo_.find(key);
        if (it != dd_memo_.end()) return it->second;
        std::string rhs;
        if (n == 1) {
            rhs = "dd{" + emit(base) + ", 0.0}";
        } else {
            const std::string half = emit_dd_pow(base, n / 2);
            rhs = "dd_mul(" + half + ", " + half + ")";
            if (n % 2) rhs = "dd_mul_d(" + rhs + ", " + emit(base) + ")";
        }
        const std::string name = "u" + std::to_string(count_++);
        body_ << indent_ << "const dd " << name << " = " << rhs << ";\n";
        dd_memo_[key] = name;
        return name;
    }
    std::string emit_dd_sum(const ex& e) {
        const std::string acc = "s" + std::to_string(count_++);
        body_ << indent_ << "dd " << acc << "{0.0, 0.0};\n";
        for (const ex& t : e) {
            numeric coef = 1;
            std::string term;
            std::vector<std::string> doubles;
            const exvector fs = is_a<mul>(t) ? exvector(t.begin(), t.end()) : exvector{t};
            for (const ex& f : fs) {
                if (is_a<numeric>(f)) {
                    coef *= ex_to<numeric>(f);
                } else if (is_a<power>(f) && is_a<symbol>(f.op(0)) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_pos_integer()) {
                    const std::string u = emit_dd_pow(f.op(0), ex_to<numeric>(f.op(1)).to_long());
                    term = term.empty() ? u : "dd_mul(" + term + ", " + u + ")";
                } else {
                    doubles.push_back(emit(f));
                }
            }
            if (term.empty()) term = dd_constant(coef);
            else if (!coef.is_equal(1)) term = "dd_mul(" + term + ", " + dd_constant(coef) + ")";
            for (const auto& x : doubles) term = "dd_mul_d(" + term + ", " + x + ")";
            body_ << indent_ << acc << " = dd_add(" << acc << ", " << term << ");\n";
        }
        return acc + ".hi + " + acc + ".lo";
    }
    static bool has_symbol(const ex& e) {
        for (const_preorder_iterator i = e.preorder_begin(); i != e.preorder_end(); ++i)
            if (is_a<symbol>(*i)) return true;
        return false;
    }

private:
    std::string indent_;
    bool dd_ = true;
    std::map<ex, std::string, ex_is_less> leaf_, memo_, dd_memo_;
    std::ostringstream body_;
    int count_ = 0;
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

std::string cpp_namespace(const Derivation& d) { return "order" + std::to_string(d.order); }

std::vector<std::pair<std::string, ex>> cpp_entries(const Derivation& d) {
    std::vector<std::pair<std::string, ex>> out;
    for (const auto& name : d.series_names) {
        const auto& orders = d.series.at(name);
        for (std::size_t j = 0; j < orders.size(); ++j)
            for (const Harmonic& h : orders[j]) {
                const std::string stem = name + "_" + std::to_string(j) + "_";
                out.push_back({stem + "cos_" + std::to_string(h.k), h.cos});
                if (h.k > 0) out.push_back({stem + "sin_" + std::to_string(h.k), h.sin});
            }
    }
    for (std::size_t j = 0; j < d.mean_velocity.size(); ++j) out.push_back({"mean_velocity_" + std::to_string(j), d.mean_velocity[j]});
    for (std::size_t j = 0; j < d.forcing_amplitude.size(); ++j)
        out.push_back({"forcing_amplitude_" + std::to_string(j), d.forcing_amplitude[j]});
    for (std::size_t j = 0; j < d.eta_of_r0.size(); ++j) out.push_back({"eta_of_r0_" + std::to_string(j), d.eta_of_r0[j]});
    for (std::size_t p = 0; p < d.omega_inv.size(); ++p) out.push_back({"omega_inv_" + std::to_string(p), d.omega_inv[p]});
    out.push_back({"rho", d.rho});
    out.push_back({"phi", d.phi});
    return out;
}

CppCode cpp_code(const Derivation& d, const std::string& basename) {
    const auto syms = free_symbols(d);
    const auto entries = cpp_entries(d);
    const int K = d.order, H = max_harmonic(d);
    const std::string ns = cpp_namespace(d);
    std::ostringstream h, s;

    h << "// Generated by bristlebot export: model " << d.model->name << ", order " << K << ", ring " << d.ring << ".\n"
      << "// Depends only on the standard library.\n#pragma once\n\n#include <cstddef>\n\n"
      << "namespace bristlebot::generated::" << ns << " {\n\n"
      << "constexpr int order = " << K << ";\nconstexpr int max_harmonic = " << H << ";\n\n"
      << "// The parameters left symbolic by the derivation";
    if (!d.point.empty()) {
        h << "; fixed at the point";
        for (const auto& e : d.point.entries()) {
            std::ostringstream v;
            v << dflt << e.value;
            h << " " << e.name << "=" << v.str();
        }
    }
    h << ".\nstruct Parameters {\n";
    for (const auto& sym : syms) h << "    double " << sym.name << " = 0;\n";
    h << "};\n// Sets a parameter by name; false if there is no such free parameter.\n"
         "bool set_parameter(Parameters& p, const char* name, double value);\n\n";
    for (const auto& [name, e] : entries) h << "double " << name << "(const Parameters& p);\n";
    h << "\n// Lookup by order j and harmonic k (0 if absent).\n";
    for (const auto& name : d.series_names)
        for (int c = 1; c >= 0; --c) h << "double " << name << "_" << cs_name(c) << "(int j, int k, const Parameters& p);\n";
    h << "double mean_velocity(int j, const Parameters& p);\n"
      << "// Plain double evaluation of the mean velocity terms (faster, but no\n// double-double sums: cancellation can cost digits).\nnamespace fast {\n";
    for (std::size_t j = 0; j < d.mean_velocity.size(); ++j) h << "double mean_velocity_" << j << "(const Parameters& p);\n";
    h << "}  // namespace fast\n\n"
      << "// All coefficients at once (shared subexpressions computed once).\nstruct Coefficients {\n";
    for (const auto& name : d.series_names)
        h << "    double " << name << "_cos[" << K + 1 << "][" << H + 1 << "] = {}, " << name << "_sin[" << K + 1 << "][" << H + 1
          << "] = {};\n";
    h << "    double mean_velocity[" << K + 1 << "] = {};\n};\nCoefficients coefficients(const Parameters& p);\n\n"
      << "// Truncated series sum_{j<=" << K << "} eta^j x_j(tau) and its tau-derivative.\n";
    for (const auto& name : d.series_names) {
        h << "double " << name << "(const Coefficients& c, double eta, double tau);\n";
        h << "double " << name << "_dot(const Coefficients& c, double eta, double tau);\n";
        h << "double " << name << "(const Parameters& p, double eta, double tau);\n";
        h << "double " << name << "_dot(const Parameters& p, double eta, double tau);\n";
    }
    h << "// Mean velocity sum_{j<=" << K << "} eta^j <w_j>.\ndouble mean_velocity_sum(const Parameters& p, double eta);\n\n"
      << "struct Entry {\n    const char* name;\n    double (*function)(const Parameters&);\n    const char* exact;\n};\n"
      << "extern const Entry entries[];\nextern const std::size_t entry_count;\n\n}  // namespace bristlebot::generated::" << ns
      << "\n";

    s << "// Generated by bristlebot export: model " << d.model->name << ", order " << K << ".\n"
      << "#include \"" << basename << ".h\"\n\n#include <cmath>\n#include <cstring>\n\n"
      << "namespace bristlebot::generated::" << ns << " {\n\n"
      << "namespace {\n"
      << "// Double-double arithmetic (value hi + lo) for long sums.\n"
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
      << "inline dd dd_mul(dd a, dd b) {\n"
      << "    const double p = a.hi * b.hi;\n"
      << "    return quick_two_sum(p, product_error(a.hi, b.hi, p) + (a.hi * b.lo + a.lo * b.hi));\n}\n"
      << "inline dd dd_mul_d(dd a, double b) {\n"
      << "    const double p = a.hi * b;\n"
      << "    return quick_two_sum(p, product_error(a.hi, b, p) + a.lo * b);\n}\n"
      << "}  // namespace\n\n"
      << "bool set_parameter(Parameters& p, const char* name, double value) {\n";
    for (const auto& sym : syms)
        s << "    if (std::strcmp(name, \"" << sym.name << "\") == 0) { p." << sym.name << " = value; return true; }\n";
    s << "    (void)p; (void)name; (void)value;\n    return false;\n}\n\n";
    for (const auto& [name, e] : entries) {
        CodeGen g(syms, "    ");
        const std::string r = g.emit(e);
        s << "double " << name << "(const Parameters& p) {\n    (void)p;\n" << g.body() << "    return " << r << ";\n}\n\n";
    }
    for (const auto& name : d.series_names)
        for (int c = 1; c >= 0; --c) {
            s << "double " << name << "_" << cs_name(c) << "(int j, int k, const Parameters& p) {\n";
            const auto& orders = d.series.at(name);
            for (std::size_t j = 0; j < orders.size(); ++j)
                for (const Harmonic& hm : orders[j])
                    if (c || hm.k > 0)
                        s << "    if (j == " << j << " && k == " << hm.k << ") return " << name << "_" << j << "_" << cs_name(c)
                          << "_" << hm.k << "(p);\n";
            s << "    (void)p; (void)j; (void)k;\n    return 0.0;\n}\n\n";
        }
    s << "namespace fast {\n";
    for (std::size_t j = 0; j < d.mean_velocity.size(); ++j) {
        CodeGen g(syms, "    ", false);
        const std::string r = g.emit(d.mean_velocity[j]);
        s << "double mean_velocity_" << j << "(const Parameters& p) {\n    (void)p;\n" << g.body() << "    return " << r << ";\n}\n";
    }
    s << "}  // namespace fast\n\n";
    s << "double mean_velocity(int j, const Parameters& p) {\n";
    for (std::size_t j = 0; j < d.mean_velocity.size(); ++j)
        s << "    if (j == " << j << ") return mean_velocity_" << j << "(p);\n";
    s << "    (void)p;\n    return 0.0;\n}\n\n";
    {
        CodeGen g(syms, "    ");
        std::ostringstream assign;
        for (const auto& name : d.series_names) {
            const auto& orders = d.series.at(name);
            for (std::size_t j = 0; j < orders.size(); ++j)
                for (const Harmonic& hm : orders[j]) {
                    assign << "    c." << name << "_cos[" << j << "][" << hm.k << "] = " << g.emit(hm.cos) << ";\n";
                    if (hm.k > 0) assign << "    c." << name << "_sin[" << j << "][" << hm.k << "] = " << g.emit(hm.sin) << ";\n";
                }
        }
        for (std::size_t j = 0; j < d.mean_velocity.size(); ++j)
            assign << "    c.mean_velocity[" << j << "] = " << g.emit(d.mean_velocity[j]) << ";\n";
        s << "Coefficients coefficients(const Parameters& p) {\n    (void)p;\n    Coefficients c;\n"
          << g.body() << assign.str() << "    return c;\n}\n\n";
    }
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
      << "            x += derivative ? k * (sn[j][k] * ck[k] - cs[j][k] * sk[k]) : cs[j][k] * ck[k] + sn[j][k] * sk[k];\n"
      << "        total = total * eta + x;\n"
      << "    }\n    return total;\n}\n}  // namespace\n\n";
    for (const auto& name : d.series_names) {
        s << "double " << name << "(const Coefficients& c, double eta, double tau) { return sum(c." << name << "_cos, c." << name
          << "_sin, eta, tau, false); }\n";
        s << "double " << name << "_dot(const Coefficients& c, double eta, double tau) { return sum(c." << name << "_cos, c."
          << name << "_sin, eta, tau, true); }\n";
        s << "double " << name << "(const Parameters& p, double eta, double tau) { return " << name
          << "(coefficients(p), eta, tau); }\n";
        s << "double " << name << "_dot(const Parameters& p, double eta, double tau) { return " << name
          << "_dot(coefficients(p), eta, tau); }\n\n";
    }
    s << "double mean_velocity_sum(const Parameters& p, double eta) {\n    double total = 0.0;\n";
    for (int j = static_cast<int>(d.mean_velocity.size()) - 1; j >= 0; --j)
        s << "    total = total * eta + " << (d.mean_velocity[j].is_zero() ? std::string("0.0") : "mean_velocity_" + std::to_string(j) + "(p)")
          << ";\n";
    s << "    (void)p;\n    return total;\n}\n\n";
    s << "const Entry entries[] = {\n";
    for (const auto& [name, e] : entries) {
        std::ostringstream ex_str;
        ex_str << dflt << e;
        s << "    {\"" << name << "\", &" << name << ", \"" << ex_str.str() << "\"},\n";
    }
    s << "};\nconst std::size_t entry_count = sizeof entries / sizeof entries[0];\n\n}  // namespace bristlebot::generated::" << ns
      << "\n";
    return {h.str(), s.str()};
}

}  // namespace bristlebot
