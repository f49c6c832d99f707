#include "emit/latex_document.h"

#include "emit/latex_text.h"

#include "model/canonical_print.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

namespace bristlebot {

using namespace GiNaC;

namespace {

const std::set<std::string> kGreek = {"alpha", "beta",  "gamma",   "delta", "epsilon", "zeta", "eta",  "theta",
                                      "iota",  "kappa", "lambda",  "mu",    "nu",      "xi",   "pi",   "rho",
                                      "sigma", "tau",   "upsilon", "phi",   "chi",     "psi",  "omega"};

// A model name in math mode: Greek letters as commands, a trailing number as a
// subscript (alpha2 -> {\alpha_{2}}, c1 -> {c_{1}}), braced so that the
// callers' own subscripts (x_{j}) never make a double subscript; a name with
// '_' in italics as it is written (a_b_c -> \mathit{a\_b\_c}: '_' is a
// subscript in math mode).
std::string tex_name(const std::string& name) {
    if (name.find('_') != std::string::npos) {
        std::string t;
        for (const char c : name) t += c == '_' ? std::string("\\_") : std::string(1, c);
        return "\\mathit{" + t + "}";
    }
    std::size_t digits = name.size();
    while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
    if (digits > 0 && digits < name.size())
        return "{" + tex_name(name.substr(0, digits)) + "_{" + name.substr(digits) + "}}";
    return kGreek.count(name) ? "\\" + name : name;
}
// tan of an angle parameter: \tan\alpha, \tan phi0.
std::string tex_tan(const std::string& angle) {
    return "\\tan" + std::string(kGreek.count(angle) ? "" : " ") + tex_name(angle);
}

// ---------------------------------------------------------------------------
// Width estimate of a piece of math LaTeX, in points at 10pt.
struct WidthScanner {
    const std::string& s;
    std::size_t i = 0;
    double group(double scale) {  // after '{'
        double w = 0;
        while (i < s.size() && s[i] != '}') w += item(scale);
        if (i < s.size()) ++i;
        return w;
    }
    double arg(double scale) {
        while (i < s.size() && s[i] == ' ') ++i;
        if (i >= s.size()) return 0;
        if (s[i] == '{') {
            ++i;
            return group(scale);
        }
        return item(scale);
    }
    double item(double scale) {
        const char ch = s[i];
        if (ch == '\\') {
            std::size_t j = i + 1;
            while (j < s.size() && std::isalpha(static_cast<unsigned char>(s[j]))) ++j;
            if (j == i + 1) {
                i += 2;
                return 3 * scale;
            }  // "\," "\!" ...
            const std::string cmd = s.substr(i + 1, j - i - 1);
            i = j;
            if (cmd == "frac") {
                double a = arg(scale), b = arg(scale);
                return std::max(a, b) + 3 * scale;
            }
            if (cmd == "sqrt") return arg(scale) + 10 * scale;
            if (cmd == "mbox" || cmd == "operatorname" || cmd == "mathrm") return arg(scale) * 0.95;
            if (cmd == "dot" || cmd == "ddot" || cmd == "bar" || cmd == "hat") return arg(scale);
            if (cmd == "left" || cmd == "right" || cmd == "Bigl" || cmd == "Bigr" || cmd == "bigl" || cmd == "bigr")
                return 1 * scale;
            if (cmd == "quad") return 10;
            if (cmd == "qquad") return 20;
            if (cmd == "sin" || cmd == "cos" || cmd == "tan") return 16 * scale;
            if (cmd == "cdot" || cmd == "times") return 12 * scale;
            return 6.5 * scale;  // a Greek letter or symbol
        }
        ++i;
        switch (ch) {
            case '{':
                return group(scale);
            case '^':
            case '_':
                return arg(scale * 0.72);
            case ' ':
            case '&':
                return 0;
            case '+':
            case '-':
            case '=':
                return (scale < 1 ? 8 : 17) * scale;
            case '(':
            case ')':
            case '[':
            case ']':
            case ',':
                return 4.5 * scale;
            default:
                return 5.6 * scale;
        }
    }
};

double width_of(const std::string& s) {
    WidthScanner w{s};
    double total = 0;
    while (w.i < s.size()) total += w.item(1.0);
    return total;
}

const double kLineWidth = 460;  // estimate units; the estimate is conservative (\textwidth is about 480pt)

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
    for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
        s.replace(p, from.size(), to);
    return s;
}

std::string escape_text(const std::string& t) {
    std::string out;
    bool math = false;
    for (char ch : t) {
        if (ch == '$') {
            math = !math;
            out += ch;
            continue;
        }
        if (math) {
            out += ch;
            continue;
        }
        switch (ch) {
            case '&':
            case '%':
            case '#':
            case '_':
            case '{':
            case '}':
                out += '\\';
                out += ch;
                break;
            case '~':
                out += "\\textasciitilde{}";
                break;
            case '^':
                out += "\\textasciicircum{}";
                break;
            case '\\':
                out += "\\textbackslash{}";
                break;
            default:
                out += ch;
        }
    }
    return out;
}

// ---------------------------------------------------------------------------
class Printer {
public:
    explicit Printer(const Derivation& d) : d_(d) {
        const Model& m = *d.model;
        for (std::size_t a = 0; a < m.angles().size(); ++a) {
            const auto& ang = m.angles()[a];
            const std::string ph = std::string("\\TANANGLE") + char('A' + a);
            rename_[ang.tan_symbol] = realsymbol(ang.tan_symbol.get_name(), ph);
            post_.push_back({ph, tex_tan(ang.name)});
        }
        // GiNaC would print a_b_c as it is (a double subscript); the other
        // names keep GiNaC's own spelling (\xi, c1), which the reference files hold.
        const auto rename_underscored = [&](const ex& s) {
            const std::string& name = ex_to<symbol>(s).get_name();
            if (name.find('_') != std::string::npos && !rename_.count(s)) rename_[s] = realsymbol(name, tex_name(name));
        };
        for (const auto& p : m.parameters()) rename_underscored(p.symbol);
        rename_underscored(m.small());
        for (const auto& f : m.functions())
            for (int k = 0; k <= m.max_derivative(f.name); ++k) {
                std::string t = tex_name(f.name);
                t = k == 0   ? t
                    : k == 1 ? "\\dot{" + t + "}"
                    : k == 2 ? "\\ddot{" + t + "}"
                             : t + "^{(" + std::to_string(k) + ")}";
                rename_[m.derivative_symbol(f.name, k)] = realsymbol("d" + std::to_string(k) + f.name, t);
            }
    }

    // LaTeX of a short expression.
    std::string tex(const ex& e) const { return post(canonical_latex(e)); }

    // Prepares an expression: TeX symbols, named factors.
    ex prepare(const ex& e) { return name_factors(e.subs(rename_)); }

    // Lines of align* for "lhs = e". With expand, the sum is regrouped by
    // common non-polynomial factor (the named denominators).
    std::string equation(const std::string& lhs, const ex& e, bool expand_it = true) {
        const ex p = prepare(e);
        std::vector<std::string> tokens = expand_it ? grouped_tokens(p.expand()) : sum_tokens(p);
        return layout(lhs, tokens);
    }

    const std::vector<std::pair<realsymbol, ex>>& factors() const { return factors_; }
    ex renamed(const ex& e) const { return e.subs(rename_); }

    std::string layout(const std::string& lhs, const std::vector<std::string>& tokens) const {
        std::ostringstream out;
        out << lhs << " &= ";
        double used = width_of(lhs) * 0.5 + 20;
        bool first = true;
        for (const std::string& t : tokens) {
            const double w = width_of(t);
            if (!first && used + w > kLineWidth) {
                out << "\\\\\n  &\\qquad ";
                used = 40;
            }
            out << t << " ";
            used += w;
            first = false;
        }
        return out.str();
    }

private:
    const Derivation& d_;
    exmap rename_;
    std::vector<std::pair<std::string, std::string>> post_;
    std::vector<std::pair<realsymbol, ex>> factors_;
    std::map<ex, ex, ex_is_less> factor_of_;  // expanded polynomial -> symbol

    std::string post(std::string s) const {
        for (const auto& [ph, rep] : post_) {
            // ph^{N} -> \tan^{N}\alpha
            for (std::size_t p = s.find(ph + "^{"); p != std::string::npos; p = s.find(ph + "^{", p + 1)) {
                const std::size_t close = s.find('}', p + ph.size() + 2);
                const std::string exponent = s.substr(p + ph.size() + 2, close - p - ph.size() - 2);
                const std::string angle = rep.substr(4);
                s.replace(p, close + 1 - p, "\\tan^{" + exponent + "}" + angle);
            }
            s = replace_all(s, ph, rep + " ");
        }
        s = replace_all(s, "\\mbox{atan2}", "\\operatorname{atan2}");
        return s;
    }

    // Symbol for a polynomial factor; sign is set to -1 when -poly was named.
    ex factor_symbol(const ex& poly, bool allow_sign, int& sign) {
        const ex key = poly.expand();
        sign = 1;
        auto it = factor_of_.find(key);
        if (it != factor_of_.end()) return it->second;
        if (allow_sign) {
            auto neg = factor_of_.find((-key).expand());
            if (neg != factor_of_.end()) {
                sign = -1;
                return neg->second;
            }
        }
        ex stored = key;
        if (allow_sign) {  // prefer a positive constant term
            exmap zero;
            for (const auto& sym : symbols_in(key)) zero[sym] = 0;
            const ex c0 = key.subs(zero);
            if (is_a<numeric>(c0) && ex_to<numeric>(c0).is_negative()) {
                stored = (-key).expand();
                sign = -1;
            }
        }
        const int index = static_cast<int>(factors_.size()) + 1;
        realsymbol D("D" + std::to_string(index), "D_{" + std::to_string(index) + "}");
        factors_.push_back({D, stored});
        factor_of_[stored] = D;
        return D;
    }

    static std::vector<ex> symbols_in(const ex& e) {
        std::set<ex, ex_is_less> out;
        for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
            if (is_a<symbol>(*it)) out.insert(*it);
        return {out.begin(), out.end()};
    }

    ex name_factor_power(const ex& base, const ex& expo) {
        const bool integer = is_a<numeric>(expo) && ex_to<numeric>(expo).is_integer();
        int sign = 1;
        const ex D = factor_symbol(base, integer, sign);
        return sign == 1 ? pow(D, expo) : pow(-1, expo) * pow(D, expo);
    }

    ex name_factors(const ex& e) {
        if (is_a<power>(e)) {
            const ex base = e.op(0), expo = e.op(1);
            const bool positive_integer = is_a<numeric>(expo) && ex_to<numeric>(expo).is_pos_integer();
            if (!positive_integer && is_a<add>(base) && base.nops() > 1)
                return name_factor_power(name_factors(base), expo);
            if (!positive_integer && is_a<mul>(base)) {  // radicands: name their polynomial factors
                ex prod = 1;
                for (const ex& f : canonical_operands(base)) {
                    if (is_a<add>(f))
                        prod *= name_factor_power(name_factors(f), 1);
                    else if (is_a<power>(f) && is_a<add>(f.op(0)))
                        prod *= name_factor_power(name_factors(f.op(0)), f.op(1));
                    else
                        prod *= name_factors(f);
                }
                return pow(prod, expo);
            }
        }
        if (e.nops() == 0) return e;
        if (is_a<add>(e) ||
            is_a<mul>(e)) {  // canonical order, so that D_1, D_2, ... are numbered the same on every run
            ex r = is_a<add>(e) ? ex(0) : ex(1);
            for (const ex& x : canonical_operands(e)) r = is_a<add>(e) ? r + name_factors(x) : r * name_factors(x);
            return r;
        }
        struct Fn : map_function {
            Printer* self;
            explicit Fn(Printer* p) : self(p) {}
            ex operator()(const ex& x) override { return self->name_factors(x); }
        } fn(this);
        return e.map(fn);
    }

    static bool polynomial_factor(const ex& f) {
        if (is_a<symbol>(f)) return true;
        return is_a<power>(f) && is_a<symbol>(f.op(0)) && is_a<numeric>(f.op(1)) &&
               ex_to<numeric>(f.op(1)).is_pos_integer() && !ex_to<symbol>(f.op(0)).get_name().empty() &&
               ex_to<symbol>(f.op(0)).get_name()[0] != 'D';
    }
    static bool is_named(const ex& f) {
        return is_a<symbol>(f) && ex_to<symbol>(f).get_name().size() > 1 && ex_to<symbol>(f).get_name()[0] == 'D' &&
               std::isdigit(static_cast<unsigned char>(ex_to<symbol>(f).get_name()[1]));
    }

    std::string term_string(const ex& t, bool first) const {
        std::string s = tex(t);
        while (!s.empty() && s[0] == ' ') s.erase(0, 1);
        if (first || (!s.empty() && s[0] == '-')) return s;
        return "+" + s;
    }

    std::vector<std::string> sum_tokens(const ex& e) const {
        std::vector<std::string> out;
        if (!is_a<add>(e)) return {tex(e)};
        const exvector terms = canonical_operands(e);
        for (std::size_t i = 0; i < terms.size(); ++i) out.push_back(term_string(terms[i], i == 0));
        return out;
    }

    std::vector<std::string> grouped_tokens(const ex& e) const {
        struct Group {
            ex rest;
            std::vector<std::pair<numeric, ex>> terms;
        };
        std::vector<Group> groups;
        auto add_term = [&](const ex& t) {
            numeric coef = 1;
            ex poly = 1, rest = 1;
            const exvector fs = is_a<mul>(t) ? exvector(t.begin(), t.end()) : exvector{t};
            for (const ex& f : fs) {
                if (is_a<numeric>(f))
                    coef *= ex_to<numeric>(f);
                else if (polynomial_factor(f) && !is_named(f))
                    poly *= f;
                else
                    rest *= f;
            }
            for (auto& g : groups)
                if (g.rest.is_equal(rest)) {
                    g.terms.push_back({coef, poly});
                    return;
                }
            groups.push_back({rest, {{coef, poly}}});
        };
        if (is_a<add>(e))
            for (const ex& t : canonical_operands(e)) add_term(t);
        else
            add_term(e);
        std::vector<std::string> out;
        for (std::size_t g = 0; g < groups.size(); ++g) {
            Group& G = groups[g];
            if (G.terms.size() == 1) {
                out.push_back(term_string(G.terms[0].first * G.terms[0].second * G.rest, g == 0));
                continue;
            }
            std::stable_sort(G.terms.begin(), G.terms.end(), [](const auto& a, const auto& b) {
                const int da = a.second.is_equal(1) ? 0 : static_cast<int>(a.second.nops());
                const int db = b.second.is_equal(1) ? 0 : static_cast<int>(b.second.nops());
                return da < db;  // terms arrive in canonical order
            });
            numeric content = 0;
            for (const auto& [c, p] : G.terms)
                content =
                    content.is_zero() ? abs(c) : gcd(content.numer(), c.numer()) / lcm(content.denom(), c.denom());
            if (G.terms[0].first.is_negative()) content = -content;
            const ex prefix = abs(content) * G.rest;
            std::string head;
            if (!prefix.is_equal(1)) {
                const ex nd = numer_denom(prefix);
                std::string num = tex(nd.op(0)), den = tex(nd.op(1));
                head = nd.op(1).is_equal(1) ? num : "\\frac{" + num + "}{" + den + "}";
            }
            if (content.is_negative()) head = "-" + head;
            if (g > 0 && (head.empty() || head[0] != '-')) head = "+" + head;
            bool first = true;
            for (std::size_t i = 0; i < G.terms.size(); ++i) {
                std::string t = term_string(G.terms[i].first / content * G.terms[i].second, first);
                if (first) t = head + "\\Bigl(" + t;
                if (i + 1 == G.terms.size()) t += "\\Bigr)";
                out.push_back(t);
                first = false;
            }
        }
        return out;
    }
};

// Name of coefficient (order j, harmonic k, cos/sin) of series `name`.
std::string coefficient_name(const std::string& name, int j, int k, bool cosine) {
    const std::string base = tex_name(name);
    if (k == 0) return base + "_{" + std::to_string(j) + ",0}";
    const std::string sub = k == j ? std::to_string(j) : std::to_string(j) + "," + std::to_string(k);
    return base + "_{" + sub + "}^{" + (cosine ? "c" : "s") + "}";
}

std::string trig(int k, bool cosine) {
    const std::string arg = (k == 1 ? "" : std::to_string(k)) + "\\tau";
    return std::string(cosine ? "\\cos " : "\\sin ") + arg;
}

}  // namespace

std::string latex_document(const Derivation& d, const LatexAnnotations& annotations) {
    const Model& m = *d.model;
    const LatexNotation& notation = annotations.notation;
    Printer P(d);
    std::ostringstream body;
    auto align_block = [&](const std::vector<std::string>& lines) {
        if (lines.empty()) return;
        body << "\\begin{align*}\n";
        for (std::size_t i = 0; i < lines.size(); ++i) body << lines[i] << (i + 1 < lines.size() ? "\\\\\n" : "\n");
        body << "\\end{align*}\n";
    };
    const std::string eta = tex_name(m.small().get_name());

    // Model.
    body << "\\section{The model}\n";
    body << "Unknown $2\\pi$-periodic functions of $\\tau$:";
    bool first = true;
    for (const auto& f : m.functions())
        if (f.unknown) {
            body << (first ? " $" : ", $") << tex_name(f.name) << "$";
            first = false;
        }
    body << ". Dots denote $d/d\\tau$. The equations (each $=0$) are\n";
    {
        std::vector<std::string> lines;
        for (std::size_t i = 0; i < m.equations().size(); ++i)
            lines.push_back(P.equation("0", m.equations()[i], false));
        for (const auto& o : m.outputs()) lines.push_back(P.equation(tex_name(o.name), o.expression, false));
        align_block(lines);
    }
    for (const auto& f : m.functions())
        if (!f.unknown) {
            body << "The ansatz for $" << tex_name(f.name) << "$ is\n";
            std::string tuned;
            for (const auto& t : m.tunings())
                if (t.function == f.name) {
                    tuned = " + \\sum_{j\\ge 2}" + eta + "^{j}\\sum_{k\\ge " + std::to_string(t.min_harmonic) +
                            "}\\bigl(" + tex_name(f.name) + "_{j,k}^{c}\\cos k\\tau + " + tex_name(f.name) +
                            "_{j,k}^{s}\\sin k\\tau\\bigr)";
                    body << "";
                }
            body << "\\[ " << tex_name(f.name) << "(\\tau) = " << P.tex(P.renamed(f.fixed_part)) << tuned << " \\]\n";
            for (const auto& t : m.tunings())
                if (t.function == f.name)
                    body << "where, at every order, the harmonics $k\\ge " << t.min_harmonic << "$ of $"
                         << tex_name(f.name) << "$ are fixed by requiring the harmonics $k\\ge " << t.min_harmonic
                         << "$ of $" << tex_name(t.output) << "$ to vanish (tuning).\n";
        }
    body << notation.model_remark;
    body << "All series are expanded as $x(\\tau) = \\sum_{j=0}^{" << d.order << "} " << eta
         << "^{j} x_{j}(\\tau)$, and at order $j$ the coefficient of $\\cos k\\tau$ ($\\sin k\\tau$) of $x_j$ is "
            "written $x_{j}^{c}$ ($x_{j}^{s}$) when $k = j$, $x_{j,k}^{c}$ ($x_{j,k}^{s}$) otherwise, and $x_{j,0}$ "
            "is the mean.\n\n";
    body << "Order $K = " << d.order << "$, coefficient ring: " << escape_text(d.ring) << ". Parameters: ";
    first = true;
    auto param_line = [&](const std::string& label, const ex& sym) {
        const ex v = sym.subs(d.point.substitutions());
        body << (first ? "" : ", ") << "$" << label;
        if (!v.is_equal(sym)) body << " = " << P.tex(v);
        body << "$";
        first = false;
    };
    for (const auto& p : m.parameters()) param_line(tex_name(p.name), p.symbol);
    for (const auto& a : m.angles()) param_line(tex_tan(a.name), a.tan_symbol);
    body << " (symbols without a value are kept symbolic).\n";

    // Pre-pass: name all factors by preparing every expression in order.
    std::ostringstream series_part;
    {
        std::ostringstream& out = series_part;
        for (int j = 0; j <= d.order; ++j) {
            out << "\\subsection{Order " << j << "}\n";
            for (const auto& name : d.series_names) {
                const auto& orders = d.series.at(name);
                if (j >= static_cast<int>(orders.size())) continue;
                const HarmonicList& hl = orders[j];
                std::vector<std::string> lines;
                std::string expansion;
                for (const Harmonic& h : hl) {
                    if (h.k == 0) {
                        if (h.cos.is_zero()) continue;
                        std::string lhs = coefficient_name(name, j, 0, true);
                        if (m.velocity() && name == *m.velocity() && notation.mean_velocity_names.count(j))
                            lhs = notation.mean_velocity_names.at(j) + " = " + lhs;
                        expansion += (expansion.empty() ? "" : " + ") + coefficient_name(name, j, 0, true);
                        lines.push_back(P.equation(lhs, h.cos));
                        continue;
                    }
                    for (int cs = 0; cs < 2; ++cs) {
                        const ex& c = cs == 0 ? h.cos : h.sin;
                        if (c.is_zero()) continue;
                        const std::string cn = coefficient_name(name, j, h.k, cs == 0);
                        expansion += (expansion.empty() ? "" : " + ") + cn + trig(h.k, cs == 0);
                        lines.push_back(P.equation(cn, c));
                    }
                }
                out << "$" << tex_name(name) << "_{" << j << "}(\\tau) = " << (expansion.empty() ? "0" : expansion)
                    << "$";
                if (lines.empty()) {
                    out << ".\n\n";
                    continue;
                }
                // One align* per coefficient: TeX keeps a whole align* in memory, and
                // one block of all coefficients exceeds its capacity at K = 6.
                out << ", with\n";
                for (const auto& line : lines) out << "\\begin{align*}\n" << line << "\n\\end{align*}\n";
            }
            if (m.velocity() && j < static_cast<int>(d.mean_velocity.size()) && !d.mean_velocity[j].is_zero()) {
                out << "Mean velocity term: $\\langle " << tex_name(*m.velocity()) << "_{" << j
                    << "}\\rangle = " << coefficient_name(*m.velocity(), j, 0, true) << "$"
                    << (notation.mean_velocity_remarks.count(j) ? " (" + notation.mean_velocity_remarks.at(j) + ")"
                                                                : "")
                    << ".\n\n";
            }
        }
    }
    std::ostringstream derived;
    {
        std::ostringstream& out = derived;
        if (!d.tuning_response.empty()) {
            out << "\\section{Tuning matrices}\n";
            out << "For a tuned harmonic $k$, $" << notation.tuning_matrix
                << "_k$ is the $2\\times 2$ response of the first unknown's "
                   "$(\\cos k\\tau, \\sin k\\tau)$ coefficients to the tuned ansatz coefficients"
                << notation.tuning_remark << ".\n";
            for (const auto& [k, M] : d.tuning_response) {
                std::vector<std::string> lines;
                for (unsigned r = 0; r < M.rows(); ++r)
                    for (unsigned c = 0; c < M.cols(); ++c)
                        lines.push_back(P.equation("(" + notation.tuning_matrix + "_{" + std::to_string(k) + "})_{" +
                                                       std::to_string(r + 1) + std::to_string(c + 1) + "}",
                                                   M(r, c)));
                for (const auto& line : lines) out << "\\begin{align*}\n" << line << "\n\\end{align*}\n";
            }
        }
        if (m.forcing() && !d.rho.is_zero()) {
            const std::string sub = "_{" + notation.forcing_subscript + "}";
            const std::string rho = "\\rho" + sub, phi = "\\phi" + sub;
            out << "\\section{Driving force}\n";
            out << "At first order $" << tex_name(*m.forcing()) << "_{1} = " << P.tex(P.renamed(m.forcing_scale()))
                << rho << "\\sin(\\tau - " << phi << ")$ with\n\\begin{align*}\n";
            out << P.equation(rho, d.rho);
            if (is_a<function>(d.phi) && d.phi.nops() == 2) {
                out << "\\\\\n"
                    << phi << " &= \\operatorname{atan2}(\\phi^{s}" << sub << ", \\phi^{c}" << sub << ")\\\\\n";
                out << P.equation("\\phi^{s}" + sub, d.phi.op(0)) << "\\\\\n";
                out << P.equation("\\phi^{c}" + sub, d.phi.op(1)) << "\n";
            } else {
                out << "\\\\\n" << P.equation(phi, d.phi) << "\n";
            }
            out << "\\end{align*}\n";
            out << "The first-harmonic amplitude of $" << tex_name(*m.forcing()) << "$ is $"
                << P.tex(P.renamed(m.forcing_scale())) << " r_0$, $r_0 = \\sum_j r_j " << eta << "^{j}$:\n";
            std::vector<std::string> lines;
            for (std::size_t j = 0; j < d.forcing_amplitude.size(); ++j)
                if (!d.forcing_amplitude[j].is_zero())
                    lines.push_back(P.equation("r_{" + std::to_string(j) + "}", d.forcing_amplitude[j]));
            for (const auto& line : lines) out << "\\begin{align*}\n" << line << "\n\\end{align*}\n";
            lines.clear();
            for (std::size_t j = 0; j < d.eta_of_r0.size(); ++j)
                if (!d.eta_of_r0[j].is_zero())
                    lines.push_back(P.equation("a_{" + std::to_string(j) + "}", d.eta_of_r0[j]));
            if (!lines.empty()) {
                out << "Reversion: $" << eta << " = \\sum_j a_j r_0^{j}$ with\n";
                for (const auto& line : lines) out << "\\begin{align*}\n" << line << "\n\\end{align*}\n";
            }
        }
        if (m.reversal() && !d.omega_inv.empty()) {
            const std::string p = tex_name(m.reversal()->parameter);
            out << "\\section{Reversal}\n";
            out << "The mean velocity changes sign at $" << p << "_{\\mathrm{inv}} = \\sum_p " << eta
                << "^{p}\\delta_{p}$ (with $" << tex_name(m.reversal()->eliminated) << " = "
                << P.tex(P.renamed(m.reversal()->elimination)) << "$)" << (d.omega_inv_exact ? "" : " (not exact)")
                << ":\n";
            std::vector<std::string> lines;
            for (std::size_t q = 0; q < d.omega_inv.size(); ++q)
                if (!d.omega_inv[q].is_zero())
                    lines.push_back(P.equation("\\delta_{" + std::to_string(q) + "}", d.omega_inv[q]));
            out << "\\begin{align*}\n";
            for (std::size_t i = 0; i < lines.size(); ++i) out << lines[i] << (i + 1 < lines.size() ? "\\\\\n" : "\n");
            out << "\\end{align*}\n";
        }
        // A resonant model's unknown constants, c = sum_j eta^j c_j, fixed by
        // the solvability conditions (only there: other documents unchanged).
        if (!m.constants().empty()) {
            out << "\\section{Constants}\n";
            out << "The unknown constants, fixed by the solvability conditions of the resonant harmonics, are $c = "
                   "\\sum_j "
                << eta << "^{j} c_{j}$:\n";
            for (const auto& c : m.constants()) {
                const std::string name = tex_name(c.name);
                std::vector<std::string> lines;
                const auto& values = d.constants.at(c.name);
                for (std::size_t j = 0; j < values.size(); ++j)
                    if (!values[j].is_zero()) lines.push_back(P.equation(name + "_{" + std::to_string(j) + "}", values[j]));
                out << "\\begin{align*}\n";
                if (lines.empty()) out << name << " &= 0\n";
                for (std::size_t i = 0; i < lines.size(); ++i)
                    out << lines[i] << (i + 1 < lines.size() ? "\\\\\n" : "\n");
                out << "\\end{align*}\n";
            }
        }
        if (annotations.errata_section && annotations.errata.empty()) {
            out << "\\section{Errata}\n";
            out << "No discrepancies with the printed formulas were recorded.\n";
        } else if (annotations.errata_section) {
            out << "\\section{Errata}\n";
            out << "\\begin{enumerate}\n";
            for (const Erratum& e : annotations.errata) {
                out << "\\item \\textbf{" << escape_text(e.what) << ".} Printed:\n\\[ " << e.printed_latex
                    << " \\]\nEngine:\n\\[ " << e.engine_latex << " \\]\n";
                if (!e.note.empty()) out << escape_text(e.note) << "\n";
            }
            out << "\\end{enumerate}\n";
        }
    }

    // Factor table (after every expression was prepared).
    std::ostringstream table;
    if (!P.factors().empty()) {
        table << "\\section{Named factors}\nRecurring polynomial factors of denominators and "
                 "radicands:\n\\begin{align*}\n";
        const auto& fs = P.factors();
        for (std::size_t i = 0; i < fs.size(); ++i) {
            // Print each factor as an expanded sum (without further naming).
            Printer plain(d);
            const ex poly = fs[i].second;
            std::vector<std::string> tokens;
            if (is_a<add>(poly)) {
                // Sort terms by total degree for readability.
                exvector terms = canonical_operands(poly);
                std::stable_sort(terms.begin(), terms.end(),
                                 [](const ex& a, const ex& b) { return a.nops() < b.nops(); });
                for (std::size_t t = 0; t < terms.size(); ++t) {
                    std::string s = plain.tex(terms[t]);
                    while (!s.empty() && s[0] == ' ') s.erase(0, 1);
                    tokens.push_back((t == 0 || s[0] == '-') ? s : "+" + s);
                }
            } else {
                tokens.push_back(plain.tex(poly));
            }
            table << plain.layout(P.tex(fs[i].first), tokens) << (i + 1 < fs.size() ? "\\\\\n" : "\n");
        }
        table << "\\end{align*}\n";
    }

    std::ostringstream doc;
    doc << "\\documentclass[10pt]{article}\n"
           "\\usepackage[a4paper,margin=2cm]{geometry}\n"
           "\\usepackage{amsmath,amssymb,mathtools}\n"
           "\\allowdisplaybreaks\n"
           "\\setlength{\\parindent}{0pt}\n"
           "\\title{"
        << latex_text(m.title().empty() ? m.name() : m.title()) << "\\\\\\large perturbation series to order " << d.order
        << "}\n\\author{generated by bristlebot}\n\\date{}\n"
           "\\begin{document}\n\\maketitle\n"
        << body.str() << table.str() << "\\section{Series}\n"
        << series_part.str() << derived.str() << "\\end{document}\n";
    return doc.str();
}

}  // namespace bristlebot
