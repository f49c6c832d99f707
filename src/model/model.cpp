#include "model/model.h"

#include "base/input_file.h"

#include "base/errors.h"
#include "model/canonical_print.h"
#include "model/expression_reader.h"
#include "model/parameter_point.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

namespace bristlebot {

using namespace GiNaC;

namespace {

bool identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string trim(const std::string& s) {
    std::size_t b = 0, e = s.size();
    while (b < e && space(s[b])) ++b;
    while (e > b && space(s[e - 1])) --e;
    return s.substr(b, e - b);
}

// A piece of user text fit for a one-line message: printable, at most 60 characters.
std::string quote(const std::string& text) {
    std::string out;
    for (char c : text) {
        const unsigned char u = static_cast<unsigned char>(c);
        if (u >= 32 && u < 127)
            out += c;
        else
            out += '?';
        if (out.size() >= 60) return "'" + out + "...'";
    }
    return "'" + out + "'";
}

struct Statement {
    int line = 0;
    std::string keyword, rest;  // the first word, the rest (trimmed)
};

// Joins continuation lines and strips comments; keeps the first line of
// each statement for messages. A plain scan: no regular expressions on user text.
std::vector<Statement> split_statements(const std::string& text, const std::string& file) {
    std::vector<Statement> out;
    std::string pending;
    int number = 0, start = 0;
    std::size_t pos = 0;
    auto flush = [&] {
        const std::string s = trim(pending);
        pending.clear();
        if (s.empty()) return;
        Statement st;
        st.line = start;
        std::size_t i = 0;
        while (i < s.size() && !space(s[i])) ++i;
        st.keyword = s.substr(0, i);
        st.rest = trim(s.substr(i));
        out.push_back(std::move(st));
    };
    while (pos <= text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(pos, end - pos);
        pos = end + 1;
        ++number;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.resize(hash);
        line = trim(line);
        if (pending.empty()) start = number;
        const bool continued = !line.empty() && line.back() == '\\';
        if (continued) line.pop_back();
        pending += line;
        pending += ' ';
        if (pending.size() > ModelLimits::max_statement)
            throw ModelError(file + ":" + std::to_string(start) + ": statement longer than " +
                             std::to_string(ModelLimits::max_statement) + " characters");
        if (!continued) flush();
        if (end == text.size()) break;
    }
    flush();
    return out;
}

}  // namespace

// Reads a model in three passes, so that statements may come in any order:
// declarations (names), then the derivative symbols every expression needs
// (created once), then expressions and the statements that refer to names.
class ModelReader {
public:
    ModelReader(Model& m, const std::string& file) : m_(m), file_(file) { m_.source_ = file; }

    void read(const std::string& text) {
        const std::vector<Statement> all = split_statements(text, file_);
        for (const Statement& s : all) declare(s);
        if (m_.name_.empty()) fail(0, "missing 'model NAME' statement");
        if (!small_line_) fail(0, "missing 'small NAME' statement (the expansion parameter)");
        create_derivative_symbols(all);
        for (const Statement& s : all) define(s);
        check_model(all);
    }

private:
    [[noreturn]] void fail(int line, const std::string& what) const {
        throw ModelError(line > 0 ? file_ + ":" + std::to_string(line) + ": " + what : file_ + ": " + what);
    }

    // --- the statement grammar: a cursor over one statement ---
    struct Cursor {
        const ModelReader& r;
        const Statement& s;
        std::size_t i = 0;
        void skip() {
            while (i < s.rest.size() && space(s.rest[i])) ++i;
        }
        bool done() {
            skip();
            return i >= s.rest.size();
        }
        std::string name(const char* what) {
            skip();
            const std::size_t b = i;
            if (i < s.rest.size() && identifier_start(s.rest[i]))
                while (i < s.rest.size() && identifier_char(s.rest[i])) ++i;
            if (i == b)
                r.fail(s.line,
                       s.keyword + ": expected " + what + (done() ? " at the end" : " at " + quote(s.rest.substr(i))));
            return s.rest.substr(b, i - b);
        }
        bool accept(const std::string& literal) {
            skip();
            if (s.rest.compare(i, literal.size(), literal) != 0) return false;
            // A word must end at a word boundary.
            if (identifier_char(literal.back()) && i + literal.size() < s.rest.size() &&
                identifier_char(s.rest[i + literal.size()]))
                return false;
            i += literal.size();
            return true;
        }
        void expect(const std::string& literal) {
            if (!accept(literal))
                r.fail(s.line, s.keyword + ": expected '" + literal + "'" +
                                   (done() ? " at the end" : " at " + quote(s.rest.substr(i))));
        }
        long integer() {
            skip();
            const std::size_t b = i;
            while (i < s.rest.size() && std::isdigit(static_cast<unsigned char>(s.rest[i]))) ++i;
            if (i == b || i - b > 6) r.fail(s.line, s.keyword + ": expected a (small) non-negative integer");
            return std::stol(s.rest.substr(b, i - b));
        }
        // The rest up to the word `stop` (or the end), trimmed.
        std::string until(const std::string& stop) {
            skip();
            std::size_t j = i;
            while (j < s.rest.size()) {
                if ((j == 0 || !identifier_char(s.rest[j - 1])) && s.rest.compare(j, stop.size(), stop) == 0 &&
                    (j + stop.size() >= s.rest.size() || !identifier_char(s.rest[j + stop.size()])))
                    break;
                ++j;
            }
            const std::string out = trim(s.rest.substr(i, j - i));
            i = j;
            if (out.empty()) r.fail(s.line, s.keyword + ": expected an expression");
            return out;
        }
        std::string rest() { return until("\x01"); }
        void end() {
            if (!done()) r.fail(s.line, s.keyword + ": unexpected text " + quote(s.rest.substr(i)));
        }
    };

    void declare_name(const std::string& name, int line, const std::string& kind) {
        if (reserved_names().count(name))
            fail(line, "'" + name + "' is a reserved name (" +
                           (name == "tau" ? std::string("the time variable")
                            : std::find(language_functions().begin(), language_functions().end(), name) !=
                                    language_functions().end()
                                ? "a function of the language"
                                : "a constant") +
                           "): choose another name for this " + kind);
        if (name.find("__") != std::string::npos || name.back() == '_')
            fail(line, "'" + name + "': names may not contain '__' or end in '_' (reserved for internal symbols)");
        auto it = declared_.find(name);
        if (it != declared_.end())
            fail(line, "'" + name + "' is already declared (line " + std::to_string(it->second) + ")");
        declared_[name] = line;
    }

    // Pass 1: names and the statements without expressions.
    void declare(const Statement& s) {
        Cursor c{*this, s};
        const std::string& k = s.keyword;
        if (k == "model") {
            if (!m_.name_.empty()) fail(s.line, "model: a second 'model' statement");
            m_.name_ = c.name("a model name");
            if (!c.done()) {
                c.expect("\"");
                const std::size_t close = s.rest.find('"', c.i);
                if (close == std::string::npos) fail(s.line, "model: the title has no closing '\"'");
                m_.title_ = s.rest.substr(c.i, close - c.i);
                c.i = close + 1;
            }
            c.end();
        } else if (k == "small") {
            if (small_line_)
                fail(s.line, "small: a second 'small' statement (line " + std::to_string(small_line_) + ")");
            const std::string n = c.name("the name of the small parameter");
            c.end();
            declare_name(n, s.line, "small parameter");
            m_.small_ = realsymbol(n);
            m_.table_[n] = m_.small_;
            small_line_ = s.line;
        } else if (k == "parameter") {
            const std::string n = c.name("a parameter name");
            bool positive = false;
            if (c.accept(">")) {
                c.expect("0");
                positive = true;
            } else if (!c.accept("real")) {
                fail(s.line, "parameter " + n + ": expected '> 0' or 'real'");
            }
            c.end();
            declare_name(n, s.line, "parameter");
            m_.parameters_.push_back(Parameter{n, realsymbol(n), positive});
            m_.table_[n] = m_.parameters_.back().symbol;
        } else if (k == "angle") {
            const std::string n = c.name("an angle name");
            for (const char* lit : {"in", "(", "0", ",", "pi", "/", "2", ")", ":", "sin"}) c.expect(lit);
            const std::string sn = c.name("the name of its sine");
            c.expect(",");
            c.expect("cos");
            const std::string cn = c.name("the name of its cosine");
            c.expect(",");
            c.expect("tan");
            const std::string tn = c.name("the name of its tangent");
            c.end();
            for (const std::string& x : {n, sn, cn, tn}) declare_name(x, s.line, "angle");
            m_.angles_.push_back(AngleParameter{n, realsymbol(n), realsymbol(sn), realsymbol(cn), realsymbol(tn)});
            const AngleParameter& a = m_.angles_.back();
            m_.table_[n] = a.symbol;
            m_.table_[sn] = a.sin_symbol;
            m_.table_[cn] = a.cos_symbol;
            m_.table_[tn] = a.tan_symbol;
        } else if (k == "let" || k == "unknown" || k == "ansatz" || k == "output") {
            const std::string n = c.name("a name");
            c.expect("=");
            const std::string text = c.rest();
            declare_name(n, s.line, k == "let" ? "abbreviation" : k == "output" ? "output" : "function");
            if (k == "let") lets_[n] = Let{s.line, text, 0, ex()};
            if (k == "unknown" || k == "ansatz") {
                FunctionDecl f;
                f.name = n;
                f.unknown = k == "unknown";
                m_.functions_.push_back(f);
            }
            if (k == "output") m_.outputs_.push_back(Output{n, 0});
        } else if (k == "equation") {
            c.rest();
        } else if (k == "constant") {
            const std::string n = c.name("a constant name");
            ConstantDecl d;
            d.name = n;
            d.symbol = realsymbol(n);
            d.zero_order_given = c.accept("=");
            if (d.zero_order_given) c.rest();
            c.end();
            declare_name(n, s.line, "constant");
            m_.constants_.push_back(d);
            m_.table_[n] = d.symbol;
            constant_lines_.push_back(s.line);
        } else if (k == "normalize") {
            Normalization nz;
            nz.function = c.name("an unknown's name");
            if (c.accept("sin"))
                nz.sine = true;
            else if (c.accept("cos"))
                nz.sine = false;
            else
                fail(s.line, "normalize " + nz.function + ": expected 'sin' or 'cos' (the component fixed)");
            const long h = c.integer();
            if (h > ModelLimits::max_harmonic)
                fail(s.line, "normalize: the harmonic is larger than " + std::to_string(ModelLimits::max_harmonic));
            nz.harmonic = static_cast<int>(h);
            if (nz.harmonic == 0 && nz.sine)
                fail(s.line, "normalize " + nz.function + ": harmonic 0 has no sine component (write 'cos 0')");
            c.expect("=");
            c.rest();
            m_.normalizations_.push_back(nz);
            normalization_lines_.push_back(s.line);
        } else if (k == "tune") {
            Tuning t;
            t.function = c.name("an ansatz name");
            c.expect("harmonics");
            c.expect(">=");
            const long k1 = c.integer();
            for (const char* lit : {"so", "that"}) c.expect(lit);
            t.output = c.name("an output name");
            c.expect("harmonics");
            c.expect(">=");
            const long k2 = c.integer();
            c.expect("vanish");
            c.end();
            if (k1 != k2)
                fail(s.line, "tune: both harmonic bounds must agree (" + std::to_string(k1) + " and " +
                                 std::to_string(k2) + ")");
            if (k1 < 1) fail(s.line, "tune: the harmonic bound must be >= 1");
            if (k1 > ModelLimits::max_harmonic)
                fail(s.line, "tune: the harmonic bound is larger than " + std::to_string(ModelLimits::max_harmonic));
            t.min_harmonic = static_cast<int>(k1);
            m_.tunings_.push_back(t);
            tuning_lines_.push_back(s.line);
        } else if (k == "velocity") {
            if (m_.velocity_) fail(s.line, "velocity: a second 'velocity' statement");
            m_.velocity_ = c.name("a function name");
            c.end();
            velocity_line_ = s.line;
        } else if (k == "forcing") {
            if (m_.forcing_) fail(s.line, "forcing: a second 'forcing' statement");
            m_.forcing_ = c.name("an output or function name");
            c.expect("scale");
            c.rest();
            forcing_line_ = s.line;
        } else if (k == "reversal") {
            if (m_.reversal_) fail(s.line, "reversal: a second 'reversal' statement");
            Reversal r;
            r.parameter = c.name("a parameter name");
            c.expect("at");
            c.until("with");
            c.expect("with");
            r.eliminated = c.name("a parameter name");
            c.expect("=");
            r.elimination_text = c.rest();
            m_.reversal_ = r;
            reversal_line_ = s.line;
        } else if (k == "errata") {
            // Not interpreted here: the applications (src/app/) check the name.
            m_.errata_.push_back(c.name("an application name"));
            c.end();
        } else if (k == "example") {
            if (example_line_) fail(s.line, "example: a second 'example' statement");
            std::string point;
            for (char ch : s.rest)
                if (!space(ch)) point += ch;
            if (point.empty()) fail(s.line, "example: expected NAME=VALUE,...");
            m_.example_point_ = point;
            example_line_ = s.line;
        } else {
            fail(s.line, "unknown statement " + quote(k) +
                             " (statements: model, small, parameter, angle, let, unknown, ansatz, equation, output, "
                             "constant, normalize, tune, velocity, forcing, reversal, errata, example)");
        }
    }

    // Pass 2: every f', f'', ... written anywhere, so that each function's
    // derivative symbols exist before any expression is parsed.
    void create_derivative_symbols(const std::vector<Statement>& all) {
        std::map<std::string, int> highest;
        for (const auto& f : m_.functions_) highest[f.name] = 2;
        for (const Statement& s : all) {
            const std::string& t = s.rest;
            for (std::size_t i = 0; i < t.size();) {
                if (!identifier_start(t[i]) || (i > 0 && identifier_char(t[i - 1]))) {
                    ++i;
                    continue;
                }
                std::size_t j = i;
                while (j < t.size() && identifier_char(t[j])) ++j;
                std::size_t p = j;
                while (p < t.size() && t[p] == '\'') ++p;
                if (p > j && s.keyword != "model") {
                    const std::string n = t.substr(i, j - i);
                    if (!highest.count(n))
                        fail(s.line, quote(n + std::string(p - j, '\'')) + ": " + n +
                                         " is not a function of tau (declare it with 'unknown' or 'ansatz')");
                    const int m = static_cast<int>(p - j);
                    if (m > ModelLimits::max_derivative)
                        fail(s.line, "derivative of order " + std::to_string(m) + " of " + n + " (at most " +
                                         std::to_string(ModelLimits::max_derivative) + ")");
                    highest[n] = std::max(highest[n], m);
                }
                i = p;
            }
        }
        for (const auto& f : m_.functions_) {
            auto& syms = m_.derivatives_[f.name];
            for (int m = 0; m <= highest[f.name]; ++m) {
                const std::string printed = m == 0 ? f.name : f.name + std::string(static_cast<std::size_t>(m), '\'');
                syms.emplace_back(m == 0 ? f.name : f.name + "__d" + std::to_string(m), printed);
            }
            m_.table_[f.name] = syms[0];
        }
    }

    // Pass 3: expressions, and the statements that refer to other names.
    void define(const Statement& s) {
        Cursor c{*this, s};
        const std::string& k = s.keyword;
        if (k == "unknown" || k == "ansatz") {
            const std::string n = c.name("");
            c.expect("=");
            const std::string text = c.rest();
            const ex e = parse(text, s.line);
            FunctionDecl& f = m_.functions_[static_cast<std::size_t>(m_.function_index(n))];
            if (f.unknown) {
                if (depends_on_functions(e) || e.has(m_.small_) || has_constant(e))
                    fail(s.line, "unknown " + n +
                                     ": the zero-order value must be a trigonometric polynomial in tau with parameters "
                                     "and numbers as coefficients");
                if (!m_.trigonometric_polynomial(e))
                    fail(s.line, "unknown " + n +
                                     ": the zero-order value must be a sum of terms c, c*cos(k*tau) and c*sin(k*tau) "
                                     "(c: parameters and numbers), found " +
                                     quote(canonical_string(e)));
                f.zero_order = e;
            } else {
                if (depends_on_functions(e))
                    fail(s.line, "ansatz " + n + ": the ansatz may not depend on functions of tau");
                if (e.subs(m_.small_ == 0).has(m_.tau_))
                    fail(s.line, "ansatz " + n + ": must be constant at order 0 (tau may appear only multiplied by " +
                                     m_.small_.get_name() + ")");
                f.fixed_part = e;
            }
        } else if (k == "constant") {
            const std::string n = c.name("");
            if (c.accept("=")) {
                const ex e = parse(c.rest(), s.line);
                if (depends_on_functions(e) || e.has(m_.small_) || e.has(m_.tau_) || has_constant(e))
                    fail(s.line, "constant " + n + ": the zero-order value must be parameters and numbers only");
                m_.constants_[static_cast<std::size_t>(m_.constant_index(n))].zero_order = e;
            }
        } else if (k == "normalize") {
            c.name("");
            if (!c.accept("sin")) c.accept("cos");
            c.integer();
            c.expect("=");
            const ex e = parse(c.rest(), s.line);
            if (depends_on_functions(e) || e.has(m_.small_) || e.has(m_.tau_) || has_constant(e))
                fail(s.line, "normalize: the value must be parameters and numbers only");
            m_.normalizations_[normalization_index_++].zero_order_value = e;
        } else if (k == "equation") {
            m_.equations_.push_back(parse(c.rest(), s.line));
            m_.equation_lines_.push_back(s.line);
        } else if (k == "output") {
            const std::string n = c.name("");
            c.expect("=");
            const ex e = parse(c.rest(), s.line);
            for (auto& o : m_.outputs_)
                if (o.name == n) o.expression = e;
        } else if (k == "let") {
            resolve_let(c.name(""));
        } else if (k == "forcing") {
            c.name("");
            c.expect("scale");
            m_.forcing_scale_ = parse(c.rest(), s.line);
        } else if (k == "reversal") {
            Reversal& r = *m_.reversal_;
            for (const std::string& n : {r.parameter, r.eliminated})
                if (!m_.parameter_symbol(n)) fail(s.line, "reversal: '" + n + "' is not a parameter");
            c.name("");
            c.expect("at");
            r.at = parse(c.until("with"), s.line);
            r.elimination = parse(r.elimination_text, s.line);
        }
    }

    void check_model(const std::vector<Statement>&) {
        if (m_.equations_.empty()) fail(0, "no 'equation' statement");
        std::size_t unknowns = 0;
        for (const auto& f : m_.functions_) unknowns += f.unknown ? 1 : 0;
        if (m_.equations_.size() != unknowns)
            fail(0, std::to_string(m_.equations_.size()) + " equation" + (m_.equations_.size() == 1 ? "" : "s") +
                        " for " + std::to_string(unknowns) + " unknown function" + (unknowns == 1 ? "" : "s") +
                        " (the model needs one equation per unknown)");
        for (std::size_t i = 0; i < m_.tunings_.size(); ++i) {
            const Tuning& t = m_.tunings_[i];
            const int line = tuning_lines_[i];
            const FunctionDecl* f = m_.function(t.function);
            if (!f || f->unknown) fail(line, "tune: '" + t.function + "' is not an ansatz");
            const Output* o = m_.output(t.output);
            if (!o) fail(line, "tune: '" + t.output + "' is not an output");
            if (!reaches(t.function, o->expression))
                fail(line, "tune: output " + t.output + " does not depend on ansatz " + t.function +
                               " (directly or through the equations), so tuning " + t.function + " cannot fix it");
        }
        check_resonance_statements();
        if (m_.velocity_ && !m_.function(*m_.velocity_))
            fail(velocity_line_, "velocity: '" + *m_.velocity_ + "' is not a function (unknown or ansatz)");
        if (m_.forcing_ && !m_.output(*m_.forcing_) && !m_.function(*m_.forcing_))
            fail(forcing_line_, "forcing: '" + *m_.forcing_ + "' is not an output or a function");
        if (m_.reversal_) {
            const Reversal& r = *m_.reversal_;
            if (!m_.parameter_symbol(r.parameter))
                fail(reversal_line_, "reversal: '" + r.parameter + "' is not a parameter");
            if (!m_.parameter_symbol(r.eliminated))
                fail(reversal_line_, "reversal: '" + r.eliminated + "' is not a parameter");
            if (r.parameter == r.eliminated)
                fail(reversal_line_, "reversal: the parameter and the eliminated parameter must differ");
            if (!m_.velocity_)
                fail(reversal_line_, "reversal: needs a 'velocity' statement (the sign change of its mean)");
            if (r.elimination.has(*m_.parameter_symbol(r.eliminated)))
                fail(reversal_line_,
                     "reversal: the expression for " + r.eliminated + " may not contain " + r.eliminated);
            // The reversal is a point of the model: at its leading value both
            // parameters lie in their declared ranges (a derived nu = -1 for
            // "parameter nu > 0" would be a series about no admissible robot).
            const ex p = r.at.evalf();
            const ex x = r.elimination.subs(ex(*m_.parameter_symbol(r.parameter)) == r.at).evalf();
            for (const auto& q : m_.parameters_) {
                const bool is_p = q.name == r.parameter, is_x = q.name == r.eliminated;
                if ((!is_p && !is_x) || !q.positive) continue;
                const ex v = is_p ? p : x;
                if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real() || ex_to<numeric>(v).is_positive()) continue;
                fail(reversal_line_,
                     is_p ? "reversal: the leading value " + r.parameter + " = " + canonical_string(r.at) +
                                " is outside its declared range " + r.parameter + " > 0"
                          : "reversal: at " + r.parameter + " = " + canonical_string(r.at) + ", " + r.eliminated +
                                " = " + r.elimination_text + " is " + canonical_string(r.elimination.subs(
                                    ex(*m_.parameter_symbol(r.parameter)) == r.at)) +
                                ", outside its declared range " + r.eliminated + " > 0");
            }
        }
        if (example_line_) {
            try {
                ParameterPoint::parse(m_.example_point_, m_);
            } catch (const Error& e) {
                fail(example_line_, std::string("example: ") + e.what());
            }
        }
    }

    // Normalizations name unknowns, each component at most once, and agree
    // with the unknown's zero-order value; constants appear in the equations.
    void check_resonance_statements() const {
        for (std::size_t i = 0; i < m_.normalizations_.size(); ++i) {
            const Normalization& n = m_.normalizations_[i];
            const int line = normalization_lines_[i];
            const FunctionDecl* f = m_.function(n.function);
            if (!f || !f->unknown) fail(line, "normalize: '" + n.function + "' is not an unknown");
            const std::string component = std::string(n.sine ? "sin" : "cos") + " " + std::to_string(n.harmonic);
            for (std::size_t e = 0; e < i; ++e) {
                const Normalization& o = m_.normalizations_[e];
                if (o.function == n.function && o.harmonic == n.harmonic && o.sine == n.sine)
                    fail(line, "normalize: " + n.function + " " + component + " is already normalized (line " +
                                   std::to_string(normalization_lines_[e]) + ")");
            }
            const auto h = m_.harmonics_of(f->zero_order);
            const auto it = h.find(n.harmonic);
            const ex written = it == h.end() ? ex(0) : n.sine ? it->second.second : it->second.first;
            if (!normal(written - n.zero_order_value).is_zero())
                fail(line, "normalize: the " + component + " component of " + n.function + " at order 0 is " +
                               quote(canonical_string(written)) + " in its 'unknown' statement, not " +
                               quote(canonical_string(n.zero_order_value)));
        }
        for (std::size_t i = 0; i < m_.constants_.size(); ++i) {
            bool used = false;
            for (const ex& e : m_.equations_) used = used || e.has(m_.constants_[i].symbol);
            if (!used)
                fail(constant_lines_[i], "constant " + m_.constants_[i].name +
                                             " does not appear in any equation, so no condition can fix it");
        }
    }

    bool has_constant(const ex& e) const {
        for (const auto& c : m_.constants_)
            if (e.has(c.symbol)) return true;
        return false;
    }

    // Whether `e` depends on function f, directly or through an unknown whose
    // equation couples it to f.
    bool reaches(const std::string& f, const ex& e) const {
        std::set<std::string> seen;
        std::vector<ex> todo{e};
        while (!todo.empty()) {
            const ex x = todo.back();
            todo.pop_back();
            for (const auto& g : m_.functions_) {
                if (seen.count(g.name) || !uses(x, g.name)) continue;
                seen.insert(g.name);
                if (g.name == f) return true;
                if (g.unknown)
                    for (const ex& eq : m_.equations_)
                        if (uses(eq, g.name)) todo.push_back(eq);
            }
        }
        return false;
    }
    bool uses(const ex& e, const std::string& f) const {
        for (const auto& sym : m_.derivatives_.at(f))
            if (e.has(sym)) return true;
        return false;
    }
    bool depends_on_functions(const ex& e) const {
        for (const auto& f : m_.functions_)
            if (uses(e, f.name)) return true;
        return false;
    }

    const ex& resolve_let(const std::string& name) {
        Let& l = lets_.at(name);
        if (l.state == 2) return l.value;
        if (l.state == 1) fail(l.line, "let " + name + " refers to itself (through the abbreviations it uses)");
        l.state = 1;
        l.value = parse(l.text, l.line);
        l.state = 2;
        m_.table_[name] = l.value;
        return l.value;
    }

    // One expression, read by the language's own grammar (expression_reader.h).
    ex parse(const std::string& text, int line) {
        const std::string where = " in " + quote(text);
        ExpressionContext c;
        c.tau = m_.tau_;
        c.max_harmonic = &m_.max_harmonic_;
        c.real_conditions = &m_.real_conditions_;
        c.fail = [&](const std::string& what) { fail(line, what + where); };
        c.positive = [&](const ex& s) {
            for (const auto& p : m_.parameters_)
                if (p.positive && s.is_equal(p.symbol)) return true;
            return false;
        };
        c.variable = [&](const ex& s) {
            if (s.is_equal(m_.small_) || s.is_equal(m_.tau_)) return true;
            for (const auto& f : m_.functions_)
                for (const auto& sym : m_.derivatives_.at(f.name))
                    if (s.is_equal(sym)) return true;
            return false;
        };
        c.name = [&](const std::string& n, std::size_t primes) -> ex {
            if (primes > 0) {  // a derivative f', f'', ... (pass 2 made its symbol)
                auto it = m_.derivatives_.find(n);
                if (it == m_.derivatives_.end() || primes >= it->second.size())
                    fail(line, quote(n + std::string(primes, '\'')) + ": " + n + " is not a function of tau" + where);
                return it->second[primes];
            }
            if (n == "Pi") return Pi;
            if (lets_.count(n)) return resolve_let(n);
            if (m_.table_.count(n)) return m_.table_.at(n);
            const auto& fs = language_functions();
            if (std::find(fs.begin(), fs.end(), n) != fs.end())
                fail(line, "function '" + n + "' without an argument" + where);
            if (reserved_names().count(n))
                fail(line, "'" + n + "' is a reserved name, not a number of the language (its constants: Pi)" + where);
            fail(line, "unknown name '" + n + "'" + where);
        };
        return read_expression(text, c);
    }

    struct Let {
        int line = 0;
        std::string text;
        int state = 0;  // 0 unread, 1 being read, 2 read
        ex value;
    };

    Model& m_;
    std::string file_;
    std::map<std::string, int> declared_;  // name -> line
    std::map<std::string, Let> lets_;
    std::vector<int> tuning_lines_, constant_lines_, normalization_lines_;
    std::size_t normalization_index_ = 0;
    int small_line_ = 0, velocity_line_ = 0, forcing_line_ = 0, reversal_line_ = 0, example_line_ = 0;
};

Model Model::from_text(const std::string& text, const std::string& source_name) {
    Model m;
    ModelReader(m, source_name).read(text);
    return m;
}

Model Model::from_file(const std::string& path) {
    // Opened without blocking on a FIFO, refused if a directory or socket (base/input_file.h).
    return from_text(read_input_file<ModelError>(path, "model file", std::size_t(64) << 20), path);
}

const realsymbol& Model::derivative_symbol(const std::string& name, int m) const {
    auto it = derivatives_.find(name);
    if (it == derivatives_.end() || m < 0 || m >= static_cast<int>(it->second.size()))
        throw InternalError("no derivative symbol " + name + "^(" + std::to_string(m) + ")");
    return it->second[static_cast<std::size_t>(m)];
}

int Model::max_derivative(const std::string& name) const {
    auto it = derivatives_.find(name);
    return it == derivatives_.end() ? 0 : static_cast<int>(it->second.size()) - 1;
}

const FunctionDecl* Model::function(const std::string& name) const {
    for (const auto& f : functions_)
        if (f.name == name) return &f;
    return nullptr;
}

int Model::function_index(const std::string& name) const {
    for (std::size_t i = 0; i < functions_.size(); ++i)
        if (functions_[i].name == name) return static_cast<int>(i);
    return -1;
}

int Model::constant_index(const std::string& name) const {
    for (std::size_t i = 0; i < constants_.size(); ++i)
        if (constants_[i].name == name) return static_cast<int>(i);
    return -1;
}

bool Model::trigonometric_polynomial(const ex& e) const {
    const ex x = expand(e);
    for (const ex& term : is_a<add>(x) ? x : ex(lst{x})) {
        int trig = 0;
        for (const ex& f : is_a<mul>(term) ? term : ex(lst{term})) {
            if (!f.has(tau_)) continue;
            if (!(is_ex_the_function(f, sin) || is_ex_the_function(f, cos))) return false;
            ++trig;
        }
        if (trig > 1) return false;
    }
    return true;
}

std::map<int, std::pair<ex, ex>> Model::harmonics_of(const ex& e) const {
    std::map<int, std::pair<ex, ex>> out;
    const ex x = expand(e);
    for (const ex& term : is_a<add>(x) ? x : ex(lst{x})) {
        ex coefficient = 1;
        int k = 0;
        bool sine = false;
        for (const ex& f : is_a<mul>(term) ? term : ex(lst{term})) {
            if (!f.has(tau_)) {
                coefficient *= f;
                continue;
            }
            // sin/cos(k tau), k an integer (the language's rule); sin(-k tau) = -sin(k tau).
            const numeric n = ex_to<numeric>(expand(f.op(0)).coeff(tau_, 1));
            k = static_cast<int>(abs(n).to_long());
            sine = is_ex_the_function(f, sin);
            if (sine && n.is_negative()) coefficient = -coefficient;
        }
        auto& h = out[k];
        if (h.first.is_zero() && h.second.is_zero()) h = {0, 0};
        if (sine)
            h.second += coefficient;
        else
            h.first += coefficient;
    }
    for (auto it = out.begin(); it != out.end();) {
        it->second = {normal(it->second.first), normal(it->second.second)};
        if (it->second.first.is_zero() && it->second.second.is_zero())
            it = out.erase(it);
        else
            ++it;
    }
    return out;
}

const Output* Model::output(const std::string& name) const {
    for (const auto& o : outputs_)
        if (o.name == name) return &o;
    return nullptr;
}

const realsymbol* Model::parameter_symbol(const std::string& name) const {
    for (const auto& p : parameters_)
        if (p.name == name) return &p.symbol;
    for (const auto& a : angles_)
        if (a.tan_symbol.get_name() == name) return &a.tan_symbol;
    return nullptr;
}

std::string Model::user_string(const ex& e) const {
    exmap names;
    for (const auto& [name, syms] : derivatives_)
        for (std::size_t m = 1; m < syms.size(); ++m) names[syms[m]] = symbol(name + std::string(m, '\''));
    std::string s = canonical_string(e.subs(names));
    if (s.size() > 80) s = s.substr(0, 77) + "...";
    return "'" + s + "'";
}

ex Model::angles_to_tangent(const ex& e) const {
    ex r = e;
    for (const auto& a : angles_) {
        const ex s = a.sin_symbol, c = a.cos_symbol, t = a.tan_symbol;
        // sin/cos(angle + x) by the addition theorems.
        exmap rules;
        rules[sin(a.symbol + wild(0))] = s * cos(wild(0)) + c * sin(wild(0));
        rules[cos(a.symbol + wild(0))] = c * cos(wild(0)) - s * sin(wild(0));
        rules[sin(a.symbol)] = s;
        rules[cos(a.symbol)] = c;
        r = r.subs(rules, subs_options::algebraic);
        r = r.subs(s == t * c);
        if (!normal(r - r.subs(c == 1)).is_zero())
            throw ModelError(source_ + ": the model depends on angle " + a.name + " other than through its tangent " +
                             a.tan_symbol.get_name());
        r = r.subs(c == 1);
        if (r.has(a.symbol))
            throw ModelError(source_ + ": angle " + a.name + " appears outside sin/cos(" + a.name + " + ...)");
    }
    return r;
}

}  // namespace bristlebot
